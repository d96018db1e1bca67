// `famc efficiency`: the M coder's coded bits against the ideal adaptive code length of its context
// models, per syntax part, for one or more coder1/2/3 streams (summed); vectors/efficiency.h.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "json_report.h"
#include "vectors/efficiency.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct EfficiencyOptions {
  std::vector<std::string> streams;
  bool json = false;
};

Json tally_json(const vectors::PartTally& t) {
  return {{"regular_bins", t.regular_bins},
          {"bypass_bins", t.bypass_bins},
          {"ideal_bits", t.ideal_bits},
          {"coded_bits", t.coded_bits}};
}

Json efficiency_json(const vectors::EfficiencyReport& r) {
  Json parts = Json::array();
  for (int p = 0; p < vectors::kNumEfficiencyParts; ++p) {
    if (r.parts[p].regular_bins + r.parts[p].bypass_bins == 0) continue;
    Json part = {{"part", vectors::efficiency_part_name(p)}};
    part.update(tally_json(r.parts[p]));
    parts.push_back(part);
  }
  return {{"streams", r.streams},
          {"stream_bits", r.stream_bits},
          {"parts", parts},
          {"all_bins", tally_json(r.total())},
          {"cabac_sections", r.cabac_sections},
          {"framing_bits", r.framing_bits},
          {"raw_bits", r.raw_bits}};
}

int run_efficiency(const EfficiencyOptions& o, JsonReport& json) {
  for (const std::string& path : o.streams) check_input(path);
  vectors::EfficiencyReport report_sum;
  for (const std::string& path : o.streams) {
    std::vector<uint8_t> stream;
    try {
      stream = vectors::read_file_bytes(path);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
    const Status st = vectors::measure_coder_efficiency(stream, report_sum);
    if (!st.ok()) throw StreamError(st, path);
  }
  report("%s", vectors::format_efficiency(report_sum).c_str());
  json.body()["inputs"] = o.streams;
  json.body().update(efficiency_json(report_sum));
  return kExitOk;
}

}  // namespace

void add_efficiency_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EfficiencyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "efficiency", "Coded bits against the ideal adaptive code length per syntax part (coder1/2/3 streams)");
  cmd->add_option("STREAMS", o->streams, "famc streams (their tallies are summed)")->required();
  add_json_flag(cmd, o->json);
  cmd->callback([o, &exit_code] {
    JsonReport json("efficiency", o->json);
    exit_code = run_command([&] { return run_efficiency(*o, json); }, &json);
  });
}

}  // namespace famc::cli
