// `famc verify`: compares a candidate decoder's output or stage dumps with the golden vector and
// reports the first divergence. Exit code 0 only on an exact match.
//
//   famc verify --golden vectors/NAME --candidate FILE_OR_DIR [--stage FILE]
//   famc verify --golden vectors --candidate DIR        (DIR holds one folder per vector)
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "vectors/verify.h"

namespace famc::cli {
namespace {

struct VerifyOptions {
  std::string golden, candidate, stage;
};

int run_verify(const VerifyOptions& o) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(o.golden)) throw std::invalid_argument("--golden must be a vector folder or the suite folder");
  std::vector<vectors::VerifyResult> results;
  if (fs::exists(o.golden + "/manifest.json")) {
    if (!fs::is_directory(o.candidate))
      throw std::invalid_argument("with the suite folder as --golden, --candidate must be a folder of vector folders");
    results = vectors::verify_suite(o.golden, o.candidate);
  } else {
    results.push_back(vectors::verify_vector(o.golden, o.candidate, o.stage));
  }
  uint32_t matched = 0;
  for (const auto& r : results) {
    std::printf("%s", vectors::format_verify_result(r).c_str());
    matched += r.match();
  }
  if (results.size() > 1) std::printf("suite     %u of %zu vectors match exactly\n", matched, results.size());
  return matched == results.size() ? kExitOk : kExitCheckFailed;
}

}  // namespace

void add_verify_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand("verify", "Compare a decoder's output or stage dumps with a golden vector");
  cmd->add_option("--golden", o->golden, "A vector folder of the suite (or the suite folder)")->required()->type_name("GOLDEN");
  cmd->add_option("--candidate", o->candidate, "A dump or output file, or a folder of them")->required()->type_name("CANDIDATE");
  cmd->add_option("--stage", o->stage, "Which golden file the candidate file is (e.g. levels.hex), if its name does not say");
  cmd->callback([o, &exit_code] { exit_code = run_command([&] { return run_verify(*o); }); });
}

}  // namespace famc::cli
