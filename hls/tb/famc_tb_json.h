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
// (famc cycles' per-phase and per-frame figures, add_phases) are the run's DecodeReport::phases: the
// HLS cycle model's (Decoder::count_phases) or the RTL's probes'.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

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

// The stream's phase p of n as famc cycles names it, and for a segment its index and frames (P frames
// F, each segment of segment_frames frames but the last).
struct PhaseName {
  std::string name;
  bool segment = false;
  uint32_t index = 0, first_frame = 0, frames = 0;
};
inline PhaseName phase_name(size_t p, size_t n, uint32_t p_frames, uint32_t segment_frames) {
  static const char* const kFirst[3] = {"header", "imesh", "skinning"};
  if (p < 3) return {kFirst[p]};
  if (p + 1 == n) return {"end"};
  PhaseName s{"segment " + std::to_string(p - 3), true, static_cast<uint32_t>(p - 3)};
  s.first_frame = 1 + s.index * segment_frames;
  s.frames = s.first_frame > p_frames ? 0 : std::min(segment_frames, p_frames - s.first_frame + 1);
  return s;
}

inline double ratio(uint64_t a, uint64_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

// "phases": famc cycles' phase objects, from a run's per-phase figures.
inline Json phases_json(const std::vector<famc_hls::PhaseReport>& phases, uint32_t p_frames, uint32_t segment_frames) {
  static const char* const kProcess[4] = {"parser", "delta", "dequant_idct", "recon"};
  Json list = Json::array();
  uint64_t previous_end = 0;
  for (size_t p = 0; p < phases.size(); ++p) {
    const famc_hls::PhaseReport& ph = phases[p];
    const PhaseName n = phase_name(p, phases.size(), p_frames, segment_frames);
    // famc cycles' busy cycles of a phase: the parser's are its steps
    const uint64_t busy_of[4] = {ph.parser_steps, ph.busy[0], ph.busy[1], ph.busy[2]};
    Json busy = Json::object();
    int bottleneck = 0;
    for (int k = 0; k < 4; ++k) {
      busy[kProcess[k]] = busy_of[k];
      if (busy_of[k] > busy_of[bottleneck]) bottleneck = k;
    }
    const uint64_t cycles = ph.end - previous_end;
    previous_end = ph.end;
    list.push_back({{"name", n.name},
                    {"segment", n.segment ? Json(n.index) : Json(nullptr)},
                    {"first_frame", n.segment ? Json(n.first_frame) : Json(nullptr)},
                    {"frames", n.frames},
                    {"bins", {{"regular", ph.bins_regular}, {"bypass", ph.bins_bypass}, {"terminate", ph.bins_terminate}}},
                    {"parser_steps", ph.parser_steps},
                    {"end_cycle", ph.end},
                    {"cycles", cycles},
                    {"bins_per_cycle", ratio(ph.bins_regular + ph.bins_bypass + ph.bins_terminate, cycles)},
                    {"busy", busy},
                    {"bottleneck", kProcess[bottleneck]}});
  }
  return list;
}

// "frames": famc cycles --per frame's rows: frame 0 (the I mesh) takes the header, I mesh and
// skinning phases; a segment's P frames share its cycles.
inline Json frames_json(const Json& phases) {
  if (phases.is_null()) return nullptr;
  Json list = Json::array();
  uint64_t first = 0;
  for (const Json& ph : phases)
    if (ph["segment"].is_null() && ph["name"] != "end") first += ph["cycles"].get<uint64_t>();
  list.push_back({{"frame", 0}, {"segment", nullptr}, {"cycles", static_cast<double>(first)}});
  for (const Json& ph : phases) {
    if (ph["segment"].is_null()) continue;
    const uint32_t frames = ph["frames"].get<uint32_t>();
    for (uint32_t f = 0; f < frames; ++f)
      list.push_back({{"frame", ph["first_frame"].get<uint32_t>() + f},
                      {"segment", ph["segment"]},
                      {"cycles", ratio(ph["cycles"].get<uint64_t>(), frames)}});
  }
  return list;
}

// A document's "phases", "frames" and "stream"."segments" from a run's per-phase figures: null unless
// the run ended ok, as famc cycles has none for a stream that does not decode (segment_frames: the
// stream header's byte 9).
inline void add_phases(Json& doc, const std::vector<famc_hls::PhaseReport>& phases, bool ok, uint32_t p_frames,
                       uint32_t segment_frames) {
  doc["phases"] = ok ? phases_json(phases, p_frames, segment_frames) : Json(nullptr);
  doc["frames"] = frames_json(doc["phases"]);
  doc["stream"]["segments"] = ok ? Json(phases.size() - 4) : Json(nullptr);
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
