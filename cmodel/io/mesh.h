// The in-memory form of an animated mesh with constant connectivity, as read by io/mesh_io.h and
// consumed by the encoder, the metrics and the writers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace famc {

using Position = std::array<double, 3>;    // x, y, z
using Triangle = std::array<uint32_t, 3>;  // 0-based vertex indices

// A sequence of meshes that share one vertex count and one triangle list. frames[0] is the I mesh,
// frames[1..] are the P meshes.
//
// A well-formed mesh (what the readers return and what the writers require) has at least one frame,
// num_vertices > 0, frames[f].size() == num_vertices for every f, and every triangle index below
// num_vertices. A triangle may name the same vertex more than once (a degenerate triangle): that is
// legal, because it carries no geometry that the codec would have to treat specially.
struct AnimatedMesh {
  uint32_t num_vertices = 0;
  std::vector<Triangle> triangles;
  std::vector<std::vector<Position>> frames;  // frames[f][v]
};

// Positions on a codec's integer grid, frames[f][v]; frame 0 is the I mesh.
using GridFrames = std::vector<std::vector<std::array<uint16_t, 3>>>;

}  // namespace famc
