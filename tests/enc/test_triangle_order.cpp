// EncoderConfig::reorder_triangles: the stream carries the same triangles with the same windings in
// the canonical order (each rotated to its smallest vertex, sorted), and the I mesh gets smaller.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "codec/codec.h"
#include "common/byte_source.h"
#include "enc/encoder.h"
#include "synthetic.h"
#include "test_seed.h"

namespace famc {
namespace {

TEST(TriangleOrder, SameTrianglesAndWindingsInCanonicalOrderAndASmallerIMesh) {
  const uint64_t seed = test::test_seed();
  AnimatedMesh m = test::synthetic_animation(20, 15, 6, seed);
  std::mt19937_64 rng(seed);
  std::shuffle(m.triangles.begin(), m.triangles.end(), rng);  // an input in no particular order
  for (bool reorder_vertices : {false, true}) {
    EncoderConfig cfg;
    cfg.reorder_vertices = reorder_vertices;
    cfg.order_by_rate = false;
    const EncodeResult as_given = encode_animation(m, cfg);
    cfg.reorder_triangles = true;
    const EncodeResult sorted = encode_animation(m, cfg);
    DecodedAnimation d;
    MemoryByteSource src(sorted.stream.data(), sorted.stream.size());
    ASSERT_TRUE(decode_animation(src, d).ok());
    EXPECT_EQ(canonical_triangles(d.mesh.triangles), canonical_triangles(m.triangles)) << test::seed_note(seed);
    EXPECT_NE(d.mesh.triangles, m.triangles);
    EXPECT_EQ(d.grid, sorted.reconstruction);
    EXPECT_LT(sorted.stats.imesh_bytes, as_given.stats.imesh_bytes)
        << (reorder_vertices ? "breadth-first order" : "input order");
  }
}

TEST(TriangleOrder, CanonicalFormKeepsWindingAndIgnoresOrderAndRotation) {
  const std::vector<Triangle> a = {{3, 1, 2}, {0, 4, 5}, {7, 6, 8}};
  const std::vector<Triangle> b = {{8, 7, 6}, {1, 2, 3}, {5, 0, 4}};  // rotated and reordered
  EXPECT_EQ(canonical_triangles(a), canonical_triangles(b));
  EXPECT_EQ(canonical_triangles(a), (std::vector<Triangle>{{0, 4, 5}, {1, 2, 3}, {6, 8, 7}}));
  const std::vector<Triangle> flipped = {{3, 2, 1}, {0, 4, 5}, {7, 6, 8}};  // one winding reversed
  EXPECT_NE(canonical_triangles(a), canonical_triangles(flipped));
}

}  // namespace
}  // namespace famc
