// The phases of an RTL run in `famc cycles --json`'s form ("phases" and "frames", docs/cli.md): the
// probes' per-phase figures (Report::phases) named as famc cycles names them, so that a script or a
// test compares every phase's end cycle and every frame's cycles with the estimate field by field.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

#include "famc_rtl_decoder.h"
#include "famc_tb_json.h"

namespace famc_rtl {

// The stream's phase p of n: its name, and for a segment its index and frames (P frames F, each
// segment of segment_frames frames but the last).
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

// "phases": famc cycles' phase objects. A run that did not end with ok has no phases (null), as
// famc cycles has none for a stream that does not decode.
inline famc_tb::Json phases_json(const Report& r, uint32_t p_frames, uint32_t segment_frames) {
  if (!r.ok()) return nullptr;
  static const char* const kProcess[4] = {"parser", "delta", "dequant_idct", "recon"};
  famc_tb::Json list = famc_tb::Json::array();
  uint64_t previous_end = 0;
  for (size_t p = 0; p < r.phases.size(); ++p) {
    const Report::Phase& ph = r.phases[p];
    const PhaseName n = phase_name(p, r.phases.size(), p_frames, segment_frames);
    // famc cycles' busy cycles of a phase: the parser's are its steps
    const uint64_t busy_of[4] = {ph.parser_steps, ph.busy[0], ph.busy[1], ph.busy[2]};
    famc_tb::Json busy = famc_tb::Json::object();
    int bottleneck = 0;
    for (int k = 0; k < 4; ++k) {
      busy[kProcess[k]] = busy_of[k];
      if (busy_of[k] > busy_of[bottleneck]) bottleneck = k;
    }
    const uint64_t cycles = ph.end - previous_end;
    previous_end = ph.end;
    list.push_back({{"name", n.name},
                    {"segment", n.segment ? famc_tb::Json(n.index) : famc_tb::Json(nullptr)},
                    {"first_frame", n.segment ? famc_tb::Json(n.first_frame) : famc_tb::Json(nullptr)},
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
inline famc_tb::Json frames_json(const famc_tb::Json& phases) {
  if (phases.is_null()) return nullptr;
  famc_tb::Json list = famc_tb::Json::array();
  uint64_t first = 0;
  for (const famc_tb::Json& ph : phases)
    if (ph["segment"].is_null() && ph["name"] != "end") first += ph["cycles"].get<uint64_t>();
  list.push_back({{"frame", 0}, {"segment", nullptr}, {"cycles", static_cast<double>(first)}});
  for (const famc_tb::Json& ph : phases) {
    if (ph["segment"].is_null()) continue;
    const uint32_t frames = ph["frames"].get<uint32_t>();
    for (uint32_t f = 0; f < frames; ++f)
      list.push_back({{"frame", ph["first_frame"].get<uint32_t>() + f},
                      {"segment", ph["segment"]},
                      {"cycles", ratio(ph["cycles"].get<uint64_t>(), frames)}});
  }
  return list;
}

}  // namespace famc_rtl
