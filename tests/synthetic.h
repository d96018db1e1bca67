// A small synthetic animated mesh for codec tests: a grid of (nx x ny) vertices, two triangles per
// cell, bending and travelling over the frames (a smooth, articulated-looking motion), seeded noise.
#pragma once

#include <cmath>
#include <random>

#include "io/mesh.h"

namespace famc::test {

inline AnimatedMesh synthetic_animation(uint32_t nx, uint32_t ny, uint32_t frames, uint64_t seed = 1) {
  AnimatedMesh m;
  m.num_vertices = nx * ny;
  for (uint32_t y = 0; y + 1 < ny; ++y)
    for (uint32_t x = 0; x + 1 < nx; ++x) {
      const uint32_t v = y * nx + x;
      m.triangles.push_back({v, v + 1, v + nx});
      m.triangles.push_back({v + 1, v + nx + 1, v + nx});
    }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (uint32_t f = 0; f < frames; ++f) {
    std::vector<Position> p(m.num_vertices);
    const double phase = 0.15 * f;
    for (uint32_t y = 0; y < ny; ++y)
      for (uint32_t x = 0; x < nx; ++x) {
        const double u = double(x) / (nx - 1), w = double(y) / (ny - 1);
        const double bend = u > 0.5 ? std::sin(phase) * (u - 0.5) : 0.0;  // the right half bends
        p[y * nx + x] = {u + 0.02 * f + noise(rng), w + 0.3 * bend * w + noise(rng), 0.5 * bend + noise(rng)};
      }
    m.frames.push_back(std::move(p));
  }
  return m;
}

}  // namespace famc::test
