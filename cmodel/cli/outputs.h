// The rules famc follows before and while it writes an output (docs/cli.md, "Outputs"): an output
// never replaces an input, a folder output replaces an old folder only when asked to, and every
// output appears complete or not at all (io/file_output.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace famc::cli {

// True for "-": the output is standard output.
bool is_stdout(const std::string& path);

// Throws UsageError when `output` resolves to one of `inputs` (empty entries are skipped): the same
// file, also through a symbolic or hard link (same device and inode); or, when `output` is an existing
// folder, when it is or contains an input.
void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs);

// A folder output may be written when `dir` does not exist or is an empty folder. An existing
// non-empty folder is replaced as a whole only with `force`, and even then only when it holds files
// alone (no subfolder: famc's outputs are flat, and a folder with subfolders is more likely a mistake
// than an old output). Throws UsageError otherwise, saying what is there.
void check_folder_output(const std::string& dir, bool force);

// Writes `data` to `path` atomically (write_file_atomically; IoError on failure), or to standard
// output for "-". `binary` data are refused (UsageError) when standard output is a terminal.
void write_output_file(const std::string& path, std::string_view data, bool binary);

}  // namespace famc::cli
