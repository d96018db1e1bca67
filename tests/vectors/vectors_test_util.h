// Helpers of the conformance-suite tests: the suite folder, fresh temporary folders, the manifest,
// and running the famc tool.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_corpus.h"
#include "vectors/suite.h"

namespace famc::test {

inline const std::string kVectorsDir = FAMC_VECTORS_DIR;

// An empty folder famc_test_vectors_<name>_<pid> under the system temp folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("famc_test_vectors_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}


// Runs the famc tool with `args`; returns its exit code, and its stdout (and stderr, unless
// `separate_stderr`) in `output`.
inline int run_famc(const std::string& args, std::string* output = nullptr, bool separate_stderr = false) {
  namespace fs = std::filesystem;
  const std::string out_file = (fs::temp_directory_path() / ("famc_test_vectors_cli_" + std::to_string(::getpid()))).string();
  const std::string redirect = separate_stderr ? " 2>/dev/null" : " 2>&1";
  const int rc = std::system((std::string(FAMC_CLI) + " " + args + " >" + out_file + redirect).c_str());
  if (output) {
    const std::vector<uint8_t> b = read_file(out_file);
    output->assign(b.begin(), b.end());
  }
  fs::remove(out_file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace famc::test
