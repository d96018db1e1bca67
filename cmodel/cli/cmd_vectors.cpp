// `famc vectors`: generates the conformance suite (docs/conformance.md) deterministically, or checks
// that the golden decoder reproduces a committed suite.
//
//   famc vectors --out vectors/ [--sources DIR] [--data DIR] [--only NAME]
//   famc vectors --check vectors/ [--no-dumps] [--contexts]
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "errors.h"
#include "io/mesh_io.h"
#include "vectors/suite.h"

namespace famc::cli {
namespace {

struct VectorsOptions {
  std::string out, sources, data, only, check;
  bool no_dumps = false, contexts = false;
};

int run_vectors(const VectorsOptions& o) {
  auto log = [](const std::string& s) { std::printf("%s\n", s.c_str()); };
  if (!o.check.empty()) {
    const vectors::CheckResult r = vectors::check_suite(o.check, !o.no_dumps, log);
    if (o.contexts && !o.no_dumps) std::printf("%s", vectors::context_coverage_report(r.contexts, false).c_str());
    else if (!o.no_dumps) std::printf("%s", vectors::context_coverage_report(r.contexts, true).c_str());
    std::printf("checked   %u vectors: %u failures\n", r.vectors, r.failures);
    return r.failures == 0 && r.vectors > 0 ? kExitOk : kExitCheckFailed;
  }
  if (o.out.empty()) throw std::invalid_argument("give --out DIR to generate the suite or --check DIR to check one");
  vectors::SuiteOptions so;
  so.out_dir = o.out;
  so.sources_dir = o.sources;
  so.data_dir = o.data;
  so.only = o.only;
  so.log = log;
  const vectors::SuiteSummary s = vectors::generate_suite(so);
  const auto [both, reachable] = vectors::context_coverage_count(s.contexts);
  std::printf("wrote     %u vectors and %u error vectors, %llu bytes, to %s\n", s.vectors, s.error_vectors,
              static_cast<unsigned long long>(s.total_bytes), o.out.c_str());
  std::printf("contexts  %d of %d reachable contexts coded with both bin values\n", both, reachable);
  return kExitOk;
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
  cmd->add_flag("--no-dumps", o->no_dumps, "With --check: compare the decoded output only");
  cmd->add_flag("--contexts", o->contexts, "With --check: print the coverage of every context");
  cmd->callback([o, &exit_code] {
    exit_code = run_command([&] {
      try {
        return run_vectors(*o);
      } catch (const std::invalid_argument&) {
        throw;
      } catch (const InputError&) {
        throw;
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "famc: %s\n", e.what());
        return static_cast<int>(kExitCheckFailed);
      }
    });
  });
}

}  // namespace famc::cli
