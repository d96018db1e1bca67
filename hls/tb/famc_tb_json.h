// The --json document of famc_hls_run and famc_rtl_run: the fields of `famc cycles --json`
// (docs/cli.md) that a cycle-level decoder run has, under the same names, so that a script compares
// the estimate with a run field by field:
//
//   {"tool": "famc_rtl_run", "schema_version": 1,
//    "stream": {"path", "bytes", "vertices", "p_frames", "segments"}, "config": {...} | null,
//    "status": {"code", "error", "process"}, "cycles", "bins": {"regular", "bypass", "terminate", "per_cycle"},
//    "processes": [{"name", "busy", "stall_in", "stall_out"}], "fifos": [{"name", "depth", "words", "peak"}],
//    "phases": [...] | null, "frames": [...] | null, "output_md5": "..." | null, ...the tool's own fields...,
//    "exit_code", "exit_status", "error": null | {"message"}}
//
// A process's busy cycles are famc cycles' "busy" (cycle-exact with the RTL); the stall counts are the
// HLS model's own (null from the RTL, whose probes count busy cycles only). The phases and frames
// (famc cycles' per-phase and per-frame figures) are the RTL's (rtl_sim/tb/famc_rtl_phases.h): null
// here, and from the HLS model, whose cycle model keeps no phases.
#pragma once

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "famc_hls_report.h"
#include "famc_tb_cli.h"

namespace famc_tb {

using Json = nlohmann::ordered_json;

inline Json report_json(const char* tool, const std::string& path, size_t bytes, const famc_hls::Decoded& out,
                        const famc_hls::DecodeReport& r, bool with_stalls) {
  const famc_hls::ParserStats& p = r.parser;
  const uint64_t bins = p.bins_regular + p.bins_bypass + p.bins_terminate;
  Json processes = Json::array();
  auto process = [&](const char* name, const famc_hls::ProcessStats& s) {
    processes.push_back({{"name", name},
                         {"busy", famc_hls::busy(s.steps, s.stall_in, s.stall_out)},
                         {"stall_in", with_stalls ? Json(s.stall_in) : Json(nullptr)},
                         {"stall_out", with_stalls ? Json(s.stall_out) : Json(nullptr)}});
  };
  process("parser", r.parser);
  process("delta", r.delta);
  process("dequant_idct", r.dequant_idct);
  process("recon", r.recon);
  Json fifos = Json::array();
  auto fifo = [&](const char* name, const famc_hls::FifoReport& f) {
    fifos.push_back({{"name", name}, {"depth", f.depth}, {"words", f.words}, {"peak", f.peak}});
  };
  fifo("parse", r.fifo_parse);
  fifo("levels", r.fifo_levels);
  fifo("samples", r.fifo_samples);
  fifo("out", r.fifo_out);
  return {{"tool", tool},
          {"schema_version", 1},
          {"stream", {{"path", path}, {"bytes", bytes}, {"vertices", out.V}, {"p_frames", out.F}, {"segments", nullptr}}},
          {"config", nullptr},
          {"status",
           {{"code", famc_hls::status_code_name(r.status.code)},
            {"error", famc_hls::error_message(r.status.error)},
            {"process", famc_hls::process_name(r.status.process)}}},
          {"cycles", r.cycles},
          {"bins",
           {{"regular", p.bins_regular},
            {"bypass", p.bins_bypass},
            {"terminate", p.bins_terminate},
            {"per_cycle", r.cycles == 0 ? 0.0 : static_cast<double>(bins) / static_cast<double>(r.cycles)}}},
          {"processes", processes},
          {"fifos", fifos},
          {"phases", nullptr},
          {"frames", nullptr},
          {"output_md5", r.ok() ? Json(out.position_md5()) : Json(nullptr)}};
}

// Ends a document with the exit code and the error (empty: none) and prints it on stdout.
inline void emit_json(Json doc, int code, const std::string& error) {
  doc["exit_code"] = code;
  doc["exit_status"] = exit_code_name(code);
  doc["error"] = error.empty() ? Json(nullptr) : Json({{"message", error}});
  const std::string text = doc.dump(2) + "\n";
  std::fwrite(text.data(), 1, text.size(), stdout);
}

}  // namespace famc_tb
