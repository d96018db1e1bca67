// The profile and the hardware levels of spec/profile.def as C++: famc::profile::k<Name> for every
// limit of the v1 bitstream profile, famc::profile::level(n) for the limits of a hardware level,
// famc::profile::decoder_level::hls / rtl for the level each hardware decoder is built for. The
// RTL's copy, in rtl_sim/famc_pkg.sv, is generated from the same file (spec/README.md).
//
// Numbers only: this header is part of the synthesizable HLS model and of the fixed-point decoder.
#pragma once

#include <cstdint>

namespace famc::profile {

#define FAMC_LIMIT(type, name, value, meaning) constexpr type k##name = value;
#include "spec/profile.def"
#undef FAMC_LIMIT

// Where a level keeps the per-vertex state: in the decoder's RAMs, or in a memory outside it.
enum class VertexMemory : uint8_t { on_chip, external };

struct Level {
  int level;
  uint32_t max_vertices, max_triangles, max_weights;
  VertexMemory vertex_memory;
};
inline constexpr Level kLevels[] = {
#define FAMC_LEVEL(level, max_vertices, max_triangles, max_weights, vertex_memory, meaning) \
  {level, max_vertices, max_triangles, max_weights, VertexMemory::vertex_memory},
#include "spec/profile.def"
#undef FAMC_LEVEL
};
constexpr int kNumLevels = static_cast<int>(sizeof kLevels / sizeof kLevels[0]);

// Levels are numbered 1, 2, ... in their order in the table; each lies inside the v1 profile.
constexpr bool levels_valid() {
  for (int i = 0; i < kNumLevels; ++i) {
    const Level& l = kLevels[i];
    if (l.level != i + 1 || l.max_vertices > kMaxVertices || l.max_triangles > kMaxTriangles ||
        l.max_weights > uint64_t{kMaxClusterNeighbours} * l.max_vertices)
      return false;
  }
  return true;
}
static_assert(levels_valid(), "spec/profile.def: levels must be numbered 1, 2, ... and lie inside the v1 profile");

// The limits of hardware level n (1 <= n <= kNumLevels).
constexpr const Level& level(int n) { return kLevels[n - 1]; }

// The level each hardware decoder is built for: level(decoder_level::rtl), ...
namespace decoder_level {
#define FAMC_DECODER_LEVEL(decoder, n) constexpr int decoder = n;
#include "spec/profile.def"
#undef FAMC_DECODER_LEVEL
}  // namespace decoder_level
#define FAMC_DECODER_LEVEL(decoder, n) \
  static_assert(n >= 1 && n <= kNumLevels, "spec/profile.def: " #decoder " is built for a level that is not in the table");
#include "spec/profile.def"
#undef FAMC_DECODER_LEVEL

}  // namespace famc::profile
