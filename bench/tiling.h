// Larger animations from a real one, for the benchmarks that scale the vertex count: `copies` offset
// copies of the mesh side by side on a near-square grid in the x-z plane (10 % apart), each moving as
// the original, over its first `frames` frames.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "io/mesh.h"

namespace famc {

inline AnimatedMesh tiled(const AnimatedMesh& base, uint32_t copies, uint32_t frames) {
  frames = std::min<uint32_t>(frames, static_cast<uint32_t>(base.frames.size()));
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (uint32_t f = 0; f < frames; ++f)
    for (const Position& p : base.frames[f])
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  const uint32_t cols = static_cast<uint32_t>(std::ceil(std::sqrt(double(copies))));
  const double dx = 1.1 * (hi[0] - lo[0]), dz = 1.1 * (hi[2] - lo[2]);
  const uint32_t V = base.num_vertices;
  AnimatedMesh m;
  m.num_vertices = V * copies;
  m.triangles.reserve(base.triangles.size() * copies);
  for (uint32_t j = 0; j < copies; ++j)
    for (const Triangle& t : base.triangles) m.triangles.push_back({t[0] + j * V, t[1] + j * V, t[2] + j * V});
  m.frames.assign(frames, std::vector<Position>(m.num_vertices));
  for (uint32_t f = 0; f < frames; ++f)
    for (uint32_t j = 0; j < copies; ++j) {
      const double ox = (j % cols) * dx, oz = (j / cols) * dz;
      for (uint32_t v = 0; v < V; ++v) {
        const Position& p = base.frames[f][v];
        m.frames[f][j * V + v] = {p[0] + ox, p[1], p[2] + oz};
      }
    }
  return m;
}

}  // namespace famc
