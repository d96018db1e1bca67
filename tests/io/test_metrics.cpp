// The distortion and rate metrics on hand-computed cases, with the arithmetic in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/metrics.h"

namespace famc {
namespace {

AnimatedMesh make_mesh(const std::vector<std::vector<Position>>& frames) {
  AnimatedMesh mesh;
  mesh.num_vertices = static_cast<uint32_t>(frames.front().size());
  mesh.frames = frames;
  return mesh;
}

// A deterministic, irregular animation: every vertex moves on its own smooth path.
AnimatedMesh wobbling_mesh(uint32_t vertices, std::size_t frames) {
  std::vector<std::vector<Position>> positions(frames, std::vector<Position>(vertices));
  for (std::size_t f = 0; f < frames; ++f) {
    for (uint32_t v = 0; v < vertices; ++v) {
      const double t = 0.1 * static_cast<double>(f);
      const double s = static_cast<double>(v);
      positions[f][v] = {std::sin(s) + t, std::cos(1.7 * s) * (1.0 + t), 0.3 * s - std::sin(t + s)};
    }
  }
  return make_mesh(positions);
}

AnimatedMesh translated(AnimatedMesh mesh, const Position& offset) {
  for (std::vector<Position>& frame : mesh.frames) {
    for (Position& position : frame) {
      for (std::size_t axis = 0; axis < 3; ++axis) position[axis] += offset[axis];
    }
  }
  return mesh;
}

TEST(Metrics, IdenticalMeshesHaveZeroError) {
  const AnimatedMesh mesh = wobbling_mesh(50, 10);
  EXPECT_EQ(kg_error_percent(mesh, mesh), 0.0);
  EXPECT_EQ(rmse(mesh, mesh), 0.0);
  EXPECT_EQ(max_abs_error(mesh, mesh), 0.0);
}

TEST(Metrics, HandComputedTwoVerticesOneFrame) {
  // Original: v0 = (0,0,0), v1 = (2,0,0). Centroid (1,0,0), so ||A - E(A)||^2 = 1^2 + 1^2 = 2.
  // Decoded: v1 moved to (2,1,0), so ||A - A'||^2 = 1.
  // KG = 100 * sqrt(1 / 2) = 70.7106781...; RMSE = sqrt(1 / 6) over the 6 coordinates; max = 1.
  const AnimatedMesh original = make_mesh({{{0, 0, 0}, {2, 0, 0}}});
  const AnimatedMesh decoded = make_mesh({{{0, 0, 0}, {2, 1, 0}}});
  EXPECT_NEAR(kg_error_percent(original, decoded), 100.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(rmse(original, decoded), std::sqrt(1.0 / 6.0), 1e-15);
  EXPECT_EQ(max_abs_error(original, decoded), 1.0);
}

TEST(Metrics, KarniGotsmanUsesPerFrameCentroids) {
  // Frame 0: (0,0,0), (2,0,0), centroid (1,0,0); frame 1 is frame 0 moved by (10,0,0), centroid
  // (11,0,0). Per-frame spread: 1 + 1 in each frame, 4 in total. The decoded frame 1 has v1 off by
  // 2 in y: error 4. KG = 100 * sqrt(4 / 4) = 100. (A single centroid (6,0,0) over both frames
  // would give a spread of 36 + 16 + 16 + 36 = 104 and KG = 19.6.)
  const AnimatedMesh original = make_mesh({{{0, 0, 0}, {2, 0, 0}}, {{10, 0, 0}, {12, 0, 0}}});
  const AnimatedMesh decoded = make_mesh({{{0, 0, 0}, {2, 0, 0}}, {{10, 0, 0}, {12, 2, 0}}});
  EXPECT_NEAR(kg_error_percent(original, decoded), 100.0, 1e-12);
}

TEST(Metrics, KnownOffset) {
  // Every coordinate is off by (0.25, -0.5, 1): mean square (0.0625 + 0.25 + 1) / 3 = 0.4375.
  const AnimatedMesh original = wobbling_mesh(40, 6);
  const AnimatedMesh decoded = translated(original, {0.25, -0.5, 1.0});
  EXPECT_NEAR(rmse(original, decoded), std::sqrt(0.4375), 1e-12);
  EXPECT_NEAR(max_abs_error(original, decoded), 1.0, 1e-12);
}

TEST(Metrics, KarniGotsmanIsInvariantToAGlobalTranslation) {
  const AnimatedMesh original = wobbling_mesh(60, 12);
  AnimatedMesh decoded = original;
  for (std::size_t f = 0; f < decoded.frames.size(); ++f) {
    for (uint32_t v = 0; v < decoded.num_vertices; ++v) {
      decoded.frames[f][v][v % 3] += 0.01 * std::sin(static_cast<double>(7 * v + f));
    }
  }
  const double reference = kg_error_percent(original, decoded);
  ASSERT_GT(reference, 0.0);
  const Position offset = {1000.0, -50.0, 7.5};
  EXPECT_NEAR(kg_error_percent(translated(original, offset), translated(decoded, offset)),
              reference, 1e-9 * reference);
}

TEST(Metrics, OriginalWithoutSpread) {
  const AnimatedMesh point = make_mesh({{{1, 2, 3}, {1, 2, 3}}});
  const AnimatedMesh moved = make_mesh({{{1, 2, 3}, {1, 2, 4}}});
  EXPECT_EQ(kg_error_percent(point, point), 0.0);
  EXPECT_EQ(kg_error_percent(point, moved), std::numeric_limits<double>::infinity());
}

TEST(Metrics, MismatchedShapesAreRejected) {
  const AnimatedMesh mesh = wobbling_mesh(10, 4);
  const AnimatedMesh fewer_vertices = wobbling_mesh(9, 4);
  const AnimatedMesh fewer_frames = wobbling_mesh(10, 3);
  const AnimatedMesh short_frame = [&] {
    AnimatedMesh copy = mesh;
    copy.frames[2].pop_back();
    return copy;
  }();
  const AnimatedMesh empty;
  for (const AnimatedMesh* other : {&fewer_vertices, &fewer_frames, &short_frame}) {
    EXPECT_THROW(kg_error_percent(mesh, *other), std::invalid_argument);
    EXPECT_THROW(rmse(*other, mesh), std::invalid_argument);
    EXPECT_THROW(max_abs_error(mesh, *other), std::invalid_argument);
  }
  EXPECT_THROW(rmse(empty, empty), std::invalid_argument);
}

TEST(Metrics, BitsPerVertexPerFrame) {
  EXPECT_EQ(bits_per_vertex_per_frame(uint64_t{2904} * 204 * 3, 2904, 204), 3.0);
  EXPECT_EQ(bits_per_vertex_per_frame(0, 1, 1), 0.0);
  EXPECT_THROW(bits_per_vertex_per_frame(100, 0, 1), std::invalid_argument);
  EXPECT_THROW(bits_per_vertex_per_frame(100, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace famc
