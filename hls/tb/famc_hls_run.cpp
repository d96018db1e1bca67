// famc_hls_run: decodes famc streams with the plain C++ model of the HLS decoder (cycle by cycle) and
// prints the status, the cycle count and the per-process counters; --dump writes the decoded output
// (one stream), --table prints one markdown row of operation counts per stream (docs/hls.md), --json
// one JSON document instead of the report, with the fields of `famc cycles --json` (famc_tb_json.h),
// its phases and frames included (the cycle model's: Decoder::count_phases).
//
//   famc_hls_run [--depths standard|minimal|deep] [--dump OUT.hlsdump] [--json] STREAM.famc
//   famc_hls_run --table [--depths ...] STREAM.famc [STREAM.famc ...]
//
// Options, inputs and the --dump file's folder are checked before the first cycle. Exit codes, the
// famc CLI's (hls/README.md): 0 every stream decoded; 1 the model misbehaved (a deadlock); 2 bad
// usage; 3 a stream did not decode (another status than ok); 4 a file could not be read or written.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "famc_hls_output.h"
#include "famc_hls_report.h"
#include "famc_tb_cli.h"
#include "famc_tb_json.h"

using namespace famc_hls;
using famc_tb::IoError;
using famc_tb::UsageError;

namespace {

int run(int argc, char** argv, bool& json) {
  std::vector<std::string> inputs;
  std::string dump;
  bool table = false;
  Depths depths = Depths::standard;
  famc_tb::Args args(argc, argv);
  while (args.more()) {
    const std::string a = args.next();
    if (a == "--dump") {
      dump = args.value(a);
    } else if (a == "--table") {
      table = true;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--depths") {
      const std::string d = args.value(a);
      if (d == "standard") depths = Depths::standard;
      else if (d == "minimal") depths = Depths::minimal;
      else if (d == "deep") depths = Depths::deep;
      else throw UsageError("--depths " + d + ": standard, minimal or deep");
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: famc_hls_run [--depths standard|minimal|deep] [--dump OUT] [--json] STREAM.famc\n"
                  "       famc_hls_run --table [--depths ...] STREAM.famc...\n"
                  "Exit codes: 0 every stream decoded; 1 a deadlock; 2 bad usage; 3 a stream did not decode;\n"
                  "4 a file could not be read or written.\n");
      return famc_tb::kExitOk;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) throw UsageError("no stream given");
  if (!dump.empty() && inputs.size() != 1) throw UsageError("--dump takes one stream");
  if (json && (table || inputs.size() != 1)) throw UsageError("--json takes one stream, without --table");
  std::vector<std::vector<uint8_t>> streams;
  for (const std::string& in : inputs) streams.push_back(famc_tb::read_stream_input(in));
  if (!dump.empty()) famc_tb::check_output_file(dump, "dump");

  auto dec = std::make_unique<Decoder>();
  dec->count_phases(json);
  if (table) print_table_header();
  famc_tb::Outcome outcome;
  famc_tb::Json doc;  // --json: the stream's
  for (size_t k = 0; k < inputs.size(); ++k) {
    const std::string& in = inputs[k];
    const std::vector<uint8_t>& bytes = streams[k];
    Decoded out;
    Collector sink(out);
    const DecodeReport r = dec->decode(bytes.data(), bytes.size(), sink, depths);
    out.cycles = r.cycles;
    std::string why = std::string(status_code_name(r.status.code)) + " (" + error_message(r.status.error) + ", from " +
                      process_name(r.status.process) + ")";
    if (!out.protocol_error.empty()) why += ", output protocol error: " + out.protocol_error;
    outcome.add(in, r.deadlock || r.watchdog || !out.protocol_error.empty(), r.ok(), why);
    if (json) {
      doc = famc_tb::report_json("famc_hls_run", in, bytes.size(), out, r, true);
      // the phases and frames as famc cycles lists them (the stream header's segment_frames: byte 9)
      famc_tb::add_phases(doc, r.phases, r.ok(), out.F, bytes.size() > 9 ? bytes[9] : 0);
      // the HLS model's architecture is the standard one; --depths sets its FIFO depths
      doc["config"] = {{"name", depths == Depths::deep ? famc_tb::Json(nullptr) : famc_tb::Json(depths_name(depths))},
                       {"depths", depths_name(depths)},
                       {"depth_bytes", r.fifo_in.depth},
                       {"depth_parse", r.fifo_parse.depth},
                       {"depth_levels", r.fifo_levels.depth},
                       {"depth_samples", r.fifo_samples.depth},
                       {"depth_out", r.fifo_out.depth}};
      doc["types"] = kTypeBuild;
      doc["deadlock"] = r.deadlock;
      doc["protocol_error"] = out.protocol_error.empty() ? famc_tb::Json(nullptr) : famc_tb::Json(out.protocol_error);
    } else if (table) {
      print_table_row(short_name(in), out.V, out.F, r);
    } else {
      print_report(in, r, std::string("types ") + kTypeBuild + ", FIFO depths " + depths_name(depths));
      if (!out.protocol_error.empty()) std::printf("  output protocol error: %s\n", out.protocol_error.c_str());
      if (r.ok()) std::printf("  output md5 %s (positions, frame-major, coded vertex order, u16 little-endian)\n",
                              out.position_md5().c_str());
    }
    if (!dump.empty() && !write_dump(dump, out)) throw IoError("cannot write " + dump);
  }
  if (json) famc_tb::emit_json(doc, outcome.code(), outcome.message());
  return famc_tb::finish("famc_hls_run", outcome);
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  return famc_tb::run(
      "famc_hls_run", [&] { return run(argc, argv, json); },
      [&](int code, const std::string& message) {
        if (json) famc_tb::emit_json({{"tool", "famc_hls_run"}, {"schema_version", 1}}, code, message);
      });
}
