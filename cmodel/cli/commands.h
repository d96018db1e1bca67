// famc's subcommands. Each add_*_command adds one to `app`; when it is the one given on the command
// line, its callback runs it and stores the process exit code (errors.h) in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace famc::cli {

void add_encode_command(CLI::App& app, int& exit_code);
void add_decode_command(CLI::App& app, int& exit_code);
void add_info_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_vectors_command(CLI::App& app, int& exit_code);
void add_trace_command(CLI::App& app, int& exit_code);
void add_verify_command(CLI::App& app, int& exit_code);
void add_efficiency_command(CLI::App& app, int& exit_code);
void add_dump_command(CLI::App& app, int& exit_code);
void add_cycles_command(CLI::App& app, int& exit_code);

// The options several commands share, with one wording: --json (json_report.h), --quiet (progress.h)
// and --force (outputs.h, check_folder_output).
inline void add_json_flag(CLI::App* cmd, bool& json) {
  cmd->add_flag("--json", json, "Print one JSON document on stdout instead of the report (docs/cli.md, \"JSON output\")");
}
inline void add_quiet_flag(CLI::App* cmd, bool& quiet) {
  cmd->add_flag("-q,--quiet", quiet, "No progress on stderr");
}
inline void add_force_flag(CLI::App* cmd, bool& force) {
  cmd->add_flag("--force", force,
                "Replace a non-empty output folder as a whole, once the new output is complete (a folder with "
                "subfolders is never replaced)");
}

}  // namespace famc::cli
