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

}  // namespace famc::cli
