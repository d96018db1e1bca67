// `famc efficiency`: the M coder's coded bits against the ideal adaptive code length of its context
// models, per syntax part, for one or more coder1/2/3 streams (summed); vectors/efficiency.h.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "errors.h"
#include "vectors/efficiency.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

int run_efficiency(const std::vector<std::string>& inputs) {
  vectors::EfficiencyReport report;
  for (const std::string& path : inputs) {
    std::vector<uint8_t> stream;
    try {
      stream = vectors::read_file_bytes(path);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
    const Status st = vectors::measure_coder_efficiency(stream, report);
    if (!st.ok()) throw StreamError(st);
  }
  const std::string table = vectors::format_efficiency(report);
  std::fwrite(table.data(), 1, table.size(), stdout);
  return kExitOk;
}

}  // namespace

void add_efficiency_command(CLI::App& app, int& exit_code) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "efficiency", "Coded bits against the ideal adaptive code length per syntax part (coder1/2/3 streams)");
  cmd->add_option("streams", *inputs, "famc streams (their tallies are summed)")->required()->check(CLI::ExistingFile);
  cmd->callback([inputs, &exit_code] { exit_code = run_command([&] { return run_efficiency(*inputs); }); });
}

}  // namespace famc::cli
