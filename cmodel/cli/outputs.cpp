#include "outputs.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "errors.h"
#include "io/file_output.h"

namespace fs = std::filesystem;

namespace famc::cli {

bool is_stdout(const std::string& path) { return path == "-"; }

void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs) {
  if (is_stdout(output)) return;
  std::error_code ec;
  if (!fs::exists(output, ec)) return;  // a new name cannot be an input
  const bool folder = fs::is_directory(output, ec);
  const fs::path out_canonical = fs::weakly_canonical(output, ec);
  for (const std::string& input : inputs) {
    if (input.empty() || !fs::exists(input, ec)) continue;
    if (fs::equivalent(output, input, ec))
      throw UsageError("the output " + output + " is the input " + input +
                       (input == output ? "" : " (the same file)") + "; famc never writes over an input");
    if (!folder) continue;
    // An input inside the output folder would be removed when the folder is replaced.
    const fs::path in = fs::weakly_canonical(input, ec);
    const auto [end, at] = std::mismatch(out_canonical.begin(), out_canonical.end(), in.begin(), in.end());
    if (end == out_canonical.end())
      throw UsageError("the output folder " + output + " contains the input " + input +
                       "; famc never replaces a folder that holds an input");
  }
}

void check_folder_output(const std::string& dir, bool force) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw UsageError("the output " + dir + " exists and is not a folder");
  size_t files = 0;
  std::string example, subfolder;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) {
      if (subfolder.empty()) subfolder = it->path().filename().string();
    } else {
      if (example.empty()) example = it->path().filename().string();
      ++files;
    }
  }
  if (ec) throw IoError(dir + ": cannot list the folder: " + ec.message());
  if (!subfolder.empty())
    throw UsageError("the output folder " + dir + " holds a subfolder ('" + subfolder +
                     "'); famc replaces only a folder of files (its own outputs), not this one, even with --force");
  if (files == 0 || force) return;
  throw UsageError("the output folder " + dir + " is not empty (" + std::to_string(files) +
                   (files == 1 ? " file: '" : " files, e.g. '") + example +
                   "'); give a new or empty folder, or --force to replace it as a whole once the new output is "
                   "complete");
}

void write_output_file(const std::string& path, std::string_view data, bool binary) {
  if (!is_stdout(path)) {
    try {
      write_file_atomically(path, data);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
    return;
  }
  if (binary && ::isatty(STDOUT_FILENO))
    throw UsageError("-o - would write binary data to a terminal; redirect standard output to a file or a pipe");
  if (std::fwrite(data.data(), 1, data.size(), stdout) != data.size() || std::fflush(stdout) != 0)
    throw IoError("standard output: write error");
}

}  // namespace famc::cli
