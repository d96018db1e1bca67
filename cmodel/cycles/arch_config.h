// The architecture knobs of the famc hardware decoder (docs/rtl.md, "Configurations"; docs/cycles.md):
// what `famc cycles` estimates for and what the RTL decoder (rtl_sim/famc_dec_top's cfg_*_i inputs)
// runs with. The standard configuration is the HLS model's architecture.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "spec/famc_knobs.h"

namespace famc::cycles {

// One value per knob of spec/knobs.def (bypass_per_cycle, idct_lanes, depth_bytes, depth_parse,
// depth_levels, depth_samples, depth_out: what each means is there); the standard configuration by
// default.
struct ArchConfig : famc::knobs::Values {
  bool operator==(const ArchConfig& o) const;
  bool operator!=(const ArchConfig& o) const { return !(*this == o); }
};

// The named configurations (docs/rtl.md; spec/knobs.def): standard (the HLS model's), minimal (every
// FIFO of depth 1), lanes32 (32 IDCT lanes), bypass1 / bypass2 (32 lanes and 1 / 2 bypass bins per
// cycle), fast (32 lanes, 3 bypass bins per cycle).
const std::vector<std::string>& preset_names();
// false when `name` is not a preset.
bool preset(const std::string& name, ArchConfig& out);

// Empty when c is a configuration the model describes (every knob in its range of spec/knobs.def:
// bypass 0 .. 3, lanes a power of two 1 .. 64, depths 1 .. 65536), else what is wrong.
std::string check(const ArchConfig& c);
// Empty when c fits hardware with the maxima `max` (bypass, lanes and every depth at most max's).
std::string check_within(const ArchConfig& c, const ArchConfig& max);

// Reads a configuration file: `key = value` lines (keys as the fields above: bypass_per_cycle,
// idct_lanes, depth_bytes, ...), '#' comments; keys not given keep the standard values. Empty on
// success, else the error (file, line, what).
std::string read_config_file(const std::string& path, ArchConfig& out);
// Applies one `key = value` setting; empty on success, else the error.
std::string set_field(ArchConfig& c, const std::string& key, const std::string& value);
// The settings as a config file's lines, and as one line ("bypass 3, 32 lanes, depths 4 32 64 64 4").
std::string to_config_text(const ArchConfig& c);
std::string describe(const ArchConfig& c);

// The configuration as a JSON object (famc cycles --json, famc_rtl_run --json): "name" (the
// configuration's name, or null), then every knob under its spec/knobs.def name. A template on the
// JSON type (nlohmann::ordered_json in both), so that this library needs no JSON library.
template <class Json>
Json arch_config_json(const ArchConfig& c, Json name) {
  Json j = Json::object();
  j["name"] = std::move(name);
#define FAMC_KNOB(knob, ...) j[#knob] = c.knob;
#include "spec/knobs.def"
#undef FAMC_KNOB
  return j;
}

// A random configuration within `max` (for the exactness tests: bypass 0 .. max, lanes 2^k, depths
// 1 .. max each, small depths more likely). `state` is a splitmix64 state, advanced.
ArchConfig random_config(uint64_t& state, const ArchConfig& max);

}  // namespace famc::cycles
