// The architecture knobs and the named configurations of spec/knobs.def as C++: famc::knobs::Values
// (one int per knob, the standard configuration by default), kKnobs (each knob's range) and kPresets
// (the named configurations, the standard one first). The RTL's copy, in rtl_sim/famc_pkg.sv, is
// generated from the same file (spec/README.md).
//
// Numbers only: the HLS model takes its architecture from here.
#pragma once

namespace famc::knobs {

// One value per knob; the standard configuration (the HLS model's architecture) by default.
struct Values {
#define FAMC_KNOB(name, rtl_name, min, max, power_of_two, standard, meaning) int name = standard;
#include "spec/knobs.def"
#undef FAMC_KNOB
};

struct Knob {
  const char* name;
  int Values::*member;
  int min, max;
  bool power_of_two;
};
inline constexpr Knob kKnobs[] = {
#define FAMC_KNOB(name, rtl_name, min, max, power_of_two, standard, meaning) {#name, &Values::name, min, max, power_of_two},
#include "spec/knobs.def"
#undef FAMC_KNOB
};
constexpr int kNumKnobs = static_cast<int>(sizeof kKnobs / sizeof kKnobs[0]);

// In a FAMC_PRESET row: the knob's standard value.
inline constexpr int standard = -1;

// v with every `standard` replaced by the standard configuration's value.
constexpr Values resolve(Values v) {
  const Values s{};
  for (const Knob& k : kKnobs)
    if (v.*k.member == standard) v.*k.member = s.*k.member;
  return v;
}

struct Preset {
  const char* name;
  Values values;
};
inline constexpr Preset kPresets[] = {
    {"standard", Values{}},
#define FAMC_PRESET(name, bypass_per_cycle, idct_lanes, depth_bytes, depth_parse, depth_levels, depth_samples, \
                    depth_out, meaning)                                                                        \
  {#name, resolve(Values{bypass_per_cycle, idct_lanes, depth_bytes, depth_parse, depth_levels, depth_samples, depth_out})},
#include "spec/knobs.def"
#undef FAMC_PRESET
};
constexpr int kNumPresets = static_cast<int>(sizeof kPresets / sizeof kPresets[0]);

// Every preset within the knobs' ranges.
constexpr bool presets_valid() {
  for (const Preset& p : kPresets)
    for (const Knob& k : kKnobs) {
      const int v = p.values.*k.member;
      if (v < k.min || v > k.max || (k.power_of_two && (v & (v - 1)) != 0)) return false;
    }
  return true;
}
static_assert(presets_valid(), "spec/knobs.def: a preset or the standard configuration is outside a knob's range");

}  // namespace famc::knobs
