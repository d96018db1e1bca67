// `famc vectors`: generates the conformance suite (docs/conformance.md) deterministically, or checks
// that the golden decoder reproduces a committed suite.
//
//   famc vectors --out vectors/ [--sources DIR] [--data DIR] [--only NAME]
//   famc vectors --check vectors/ [--no-dumps] [--contexts] [--json]
//   famc vectors --coverage-table vectors/   (the boundary coverage table of docs/conformance.md)
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "json_report.h"
#include "progress.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct VectorsOptions {
  std::string out, sources, data, only, check, coverage;
  bool no_dumps = false, contexts = false, json = false, quiet = false;
};

int run_check(const VectorsOptions& o, JsonReport& json) {
  Progress progress("famc vectors --check", o.quiet);
  const vectors::CheckResult r = vectors::check_suite(
      o.check, !o.no_dumps, [](const std::string& s) { report("%s\n", s.c_str()); },
      [&progress](double f, const std::string& stage) { progress.update(f, stage); });
  progress.finish();
  if (!o.no_dumps) report("%s", vectors::context_coverage_report(r.contexts, !o.contexts).c_str());
  report("checked   %u vectors: %u failures\n", r.vectors, r.failures);
  json.body()["suite"] = o.check;
  json.body()["dumps_checked"] = !o.no_dumps;
  json.body()["vectors_checked"] = r.vectors;
  json.body()["failures"] = r.failures;
  json.body()["failure_messages"] = r.messages;
  if (!o.no_dumps) {
    const auto [both, reachable] = vectors::context_coverage_count(r.contexts);
    json.body()["contexts"] = {{"reachable", reachable}, {"coded_with_both_values", both}};
  }
  return r.failures == 0 && r.vectors > 0 ? kExitOk : kExitCheckFailed;
}

int run_generate(const VectorsOptions& o) {
  Progress progress("famc vectors", o.quiet);
  vectors::SuiteOptions so;
  so.out_dir = o.out;
  so.sources_dir = o.sources;
  so.data_dir = o.data;
  so.only = o.only;
  so.log = [](const std::string& s) { report("%s\n", s.c_str()); };
  so.progress = [&progress](double f, const std::string& stage) { progress.update(f, stage); };
  vectors::SuiteSummary s;
  try {
    s = vectors::generate_suite(so);
  } catch (const vectors::GenerationError& e) {
    progress.finish();
    std::fprintf(stderr, "famc: %s\n", e.what());
    return kExitCheckFailed;
  }
  progress.finish();
  const auto [both, reachable] = vectors::context_coverage_count(s.contexts);
  report("wrote     %u vectors and %u error vectors, %llu bytes, to %s\n", s.vectors, s.error_vectors,
         static_cast<unsigned long long>(s.total_bytes), o.out.c_str());
  report("contexts  %d of %d reachable contexts coded with both bin values\n", both, reachable);
  return kExitOk;
}

// Prints the table; exit 1 when a target lacks a side.
int run_coverage(const VectorsOptions& o) {
  const std::vector<uint8_t> m = vectors::read_file_bytes(o.coverage + "/manifest.json");
  std::vector<std::string> missing;
  report("%s", vectors::boundary_coverage_table(nlohmann::json::parse(m.begin(), m.end()), &missing).c_str());
  for (const std::string& t : missing) std::fprintf(stderr, "famc: no vector for %s\n", t.c_str());
  return missing.empty() ? kExitOk : kExitCheckFailed;
}

int run_vectors(const VectorsOptions& o, JsonReport& json) {
  if (!o.coverage.empty()) {
    try {
      return run_coverage(o);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
  }
  if (!o.check.empty() && !o.out.empty()) throw UsageError("give either --out DIR (generate) or --check DIR, not both");
  if (!o.check.empty()) {
    try {
      return run_check(o, json);
    } catch (const std::runtime_error& e) {  // a suite folder without a readable manifest
      throw IoError(e.what());
    }
  }
  if (o.out.empty()) throw UsageError("give --out DIR to generate the suite or --check DIR to check one");
  if (o.json) throw UsageError("--json goes with --check");
  return run_generate(o);
}

}  // namespace

void add_vectors_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VectorsOptions>();
  CLI::App* cmd = app.add_subcommand("vectors", "Generate the conformance suite, or check one with the golden decoder");
  cmd->add_option("--out", o->out, "Write the suite into this folder (vectors/)");
  cmd->add_option("--sources", o->sources, "Read the real-content cuts from this folder (default: OUT/sources)");
  cmd->add_option("--data", o->data,
                  "Cut the sources anew from the unpacked sequences in this folder (e.g. build/data)");
  cmd->add_option("--only", o->only, "Only the vectors whose name contains this (the manifest lists only them)");
  cmd->add_option("--check", o->check, "Check the suite in this folder: every vector decodes to its md5 and dumps");
  cmd->add_option("--coverage-table", o->coverage,
                  "Print the boundary coverage table of the suite in this folder (exit 1 when a target has no vector)");
  cmd->add_flag("--no-dumps", o->no_dumps, "With --check: compare the decoded output only");
  cmd->add_flag("--contexts", o->contexts, "With --check: print the coverage of every context");
  add_json_flag(cmd, o->json);
  add_quiet_flag(cmd, o->quiet);
  cmd->callback([o, &exit_code] {
    JsonReport json("vectors", o->json);
    exit_code = run_command([&] { return run_vectors(*o, json); }, &json);
  });
}

}  // namespace famc::cli
