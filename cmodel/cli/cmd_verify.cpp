// `famc verify`: compares a candidate decoder's output, stage dumps or reported error with the golden
// side and reports the first divergence. Exit code 0 only when every compared file matches exactly;
// 1 on a mismatch; 2 when the command line names nothing verify can compare.
//
//   famc verify --golden vectors/NAME --candidate FILE_OR_DIR [--stage FILE]
//   famc verify --golden STREAM.famc --candidate FILE_OR_DIR    (dumped on the fly)
//   famc verify --golden vectors --candidate DIR [--require-all] (DIR mirrors the suite's folders)
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "console.h"
#include "errors.h"
#include "json_report.h"
#include "progress.h"
#include "vectors/verify.h"

namespace famc::cli {
namespace {

struct VerifyOptions {
  std::string golden, candidate, stage;
  bool json = false, quiet = false, require_all = false;
};

Json result_json(const vectors::VerifyResult& r) {
  Json files = Json::array();
  for (const vectors::FileVerdict& f : r.files)
    files.push_back({{"file", f.file},
                     {"candidate", f.candidate},
                     {"match", f.match},
                     {"divergence", f.match ? Json(nullptr) : Json(f.divergence)}});
  const vectors::FileVerdict* first = r.first_divergence();
  return {{"name", r.name},
          {"golden", r.golden},
          {"expected_error", r.expected_error.empty() ? Json(nullptr) : Json(r.expected_error)},
          {"expected_check", r.expected_check.empty() ? Json(nullptr) : Json(r.expected_check)},
          {"match", r.match()},
          {"files", files},
          {"problems", r.problems},
          {"first_divergence", first ? Json({{"file", first->file}, {"divergence", first->divergence}}) : Json(nullptr)}};
}

int run_verify(const VerifyOptions& o, JsonReport& json) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(o.golden, ec)) throw UsageError("no such golden vector, stream or suite: " + o.golden);
  const bool suite = fs::is_directory(o.golden, ec) && fs::exists(o.golden + "/manifest.json", ec);
  json.body()["golden"] = o.golden;
  json.body()["candidate"] = o.candidate;
  json.body()["mode"] = suite ? "suite" : "vector";
  try {
    if (!suite) {
      const vectors::VerifyResult r = vectors::verify_vector(o.golden, o.candidate, o.stage);
      report("%s", vectors::format_verify_result(r).c_str());
      json.body()["vectors"] = Json::array({result_json(r)});
      return r.match() ? kExitOk : kExitCheckFailed;
    }
    if (!o.stage.empty()) throw UsageError("--stage names one file; it does not go with the suite folder");
    Progress progress("famc verify", o.quiet);
    const vectors::SuiteVerifyResult s = vectors::verify_suite(
        o.golden, o.candidate, [&progress](double f, const std::string& stage) { progress.update(f, stage); });
    progress.finish();
    Json list = Json::array();
    for (const vectors::VerifyResult& r : s.supplied) {
      report("%s", vectors::format_verify_result(r).c_str());
      list.push_back(result_json(r));
    }
    const size_t total = s.supplied.size() + s.missing.size();
    report("suite     %zu of %zu vectors supplied: %u passed, %u failed; %zu not supplied%s\n", s.supplied.size(), total,
           s.passed(), s.failed(), s.missing.size(), o.require_all && !s.missing.empty() ? " (--require-all: FAILED)" : "");
    json.body()["vectors"] = list;
    json.body()["summary"] = {{"vectors", total},
                              {"supplied", s.supplied.size()},
                              {"passed", s.passed()},
                              {"failed", s.failed()},
                              {"missing", s.missing.size()}};
    json.body()["missing"] = s.missing;
    const bool ok = s.failed() == 0 && (!o.require_all || s.missing.empty());
    return ok ? kExitOk : kExitCheckFailed;
  } catch (const vectors::VerifyUsageError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

void add_verify_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Compare a decoder's output, stage dumps or error code with a golden vector, stream or the suite");
  cmd->add_option("--golden", o->golden,
                  "A vector folder of the suite (or one written by famc dump), a stream (dumped on the fly), or the "
                  "suite folder")
      ->required()
      ->type_name("GOLDEN");
  cmd->add_option("--candidate", o->candidate,
                  "A dump, output.bin or error.txt file, or a folder of them (for the suite: a folder mirroring it)")
      ->required()
      ->type_name("CANDIDATE");
  cmd->add_option("--stage", o->stage, "Which golden file the candidate file is (e.g. levels.hex), if its name does not say");
  cmd->add_flag("--require-all", o->require_all, "Suite: exit 1 unless the candidate supplies every vector");
  add_json_flag(cmd, o->json);
  add_quiet_flag(cmd, o->quiet);
  cmd->callback([o, &exit_code] {
    JsonReport json("verify", o->json);
    exit_code = run_command([&] { return run_verify(*o, json); }, &json);
  });
}

}  // namespace famc::cli
