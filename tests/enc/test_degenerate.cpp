// Degenerate and malformed encoder input. Every case must end in exactly one of two ways:
//  * a stream: its header parses (read_stream_info) with finite grid floats and a positive step, the
//    golden decoder decodes it without error to exactly the encoder's reconstruction, the vertex,
//    triangle and frame counts (and the triangles) equal the input's, the I mesh is the input on the
//    grid, the P frames at Q = 16 are within a small number of grid units of the input on the grid,
//    and every decoded float coordinate is within that many grid steps (plus half a step for the
//    grid quantisation) of the input coordinate;
//  * a clear error: std::invalid_argument whose message names the problem.
// Nothing else (another exception type, a crash, NaN/Inf in the header, a lost vertex or frame) is
// acceptable. Where it is cheap every entropy coder (nary, coder1, coder2, coder3) is tried.
//
// Already covered elsewhere and not repeated here: an OBJ face index that is out of range, zero or
// negative, and frames whose vertex counts differ in a folder, at the reader (tests/io/test_mesh_io.cpp,
// BadInput.*); a face index of 99 on 16 vertices, a NaN in frame 1, no frames at all and bad
// configurations at the encoder (test_codec_synthetic.cpp, EncoderRejectsBadInputWithAMessage).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "codec_util.h"
#include "synthetic.h"
#include "test_seed.h"

namespace famc {
namespace {

constexpr EntropyCoder kCoders[] = {EntropyCoder::nary, EntropyCoder::coder1, EntropyCoder::coder2,
                                    EntropyCoder::coder3};

std::string coder_name(EntropyCoder c) {
  switch (c) {
    case EntropyCoder::nary: return "nary";
    case EntropyCoder::coder1: return "coder1";
    case EntropyCoder::coder2: return "coder2";
    case EntropyCoder::coder3: return "coder3";
  }
  return "?";
}

float float_of(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// The configuration of the stream cases: Q = 16 for the residuals and the motion, so that the
// P frames come back (almost) as the input on the grid.
EncoderConfig lossless_enough(EntropyCoder coder, uint32_t clusters = 0) {
  EncoderConfig c;
  c.coder = coder;
  c.quant_bits = 16;
  c.affine_bits = 16;
  c.clusters = clusters;
  return c;
}

// Encodes m and checks everything a valid stream must satisfy (see the top of the file).
// p_frame_tolerance: grid units by which a decoded P-frame position may differ from the input on the
// grid (at Q = 16 the cases here come back exactly or within 1 unit). Returns the encoder's result for
// further checks.
EncodeResult expect_faithful_stream(const AnimatedMesh& m, const EncoderConfig& cfg, const std::string& what,
                                    int p_frame_tolerance = 1) {
  SCOPED_TRACE(what + " (" + coder_name(cfg.coder) + ", K " + std::to_string(cfg.clusters) + ")");
  EncodeResult r;
  try {
    r = encode_animation(m, cfg);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "the encoder rejected valid input: " << e.what();
    return r;
  }

  // The header as a decoder sees it.
  StreamInfo info;
  {
    MemoryByteSource src(r.stream.data(), r.stream.size());
    const Status st = read_stream_info(src, info);
    EXPECT_TRUE(st.ok()) << status_code_name(st.code) << ": " << st.message;
  }
  EXPECT_EQ(info.total_bytes, r.stream.size());
  const StreamHeader& h = info.header;
  EXPECT_EQ(h.num_vertices, m.num_vertices);
  EXPECT_EQ(h.num_triangles, m.triangles.size());
  EXPECT_EQ(h.num_p_frames + 1, m.frames.size());
  EXPECT_EQ(h.entropy_coder, cfg.coder);
  const float step = float_of(h.grid_step_bits);
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(float_of(h.bbox_min_bits[a]))) << "bbox_min[" << a << "]";
  EXPECT_TRUE(std::isfinite(step)) << "grid_step " << step;
  EXPECT_GT(step, 0.0f) << "grid_step";

  // The golden decoder, in coded order collected to user order: exactly the encoder's reconstruction.
  test::GridCollector g;
  const Status st = test::decode_grid(r.stream, g);
  if (!st.ok()) {
    ADD_FAILURE() << "decode_stream: " << status_code_name(st.code) << ": " << st.message;
    return r;
  }
  EXPECT_EQ(g.segments, h.num_segments());
  const std::string diff = test::first_difference(r.reconstruction, g.frames);
  EXPECT_TRUE(diff.empty()) << "decoder vs encoder reconstruction: " << diff;
  EXPECT_EQ(g.frames[0], r.input_on_grid[0]) << "the I mesh is lossless on the grid";

  // The codec layer: counts, triangles and float positions in the user's order.
  DecodedAnimation d;
  {
    MemoryByteSource src(r.stream.data(), r.stream.size());
    const Status dst = decode_animation(src, d);
    if (!dst.ok()) {
      ADD_FAILURE() << "decode_animation: " << status_code_name(dst.code) << ": " << dst.message;
      return r;
    }
  }
  EXPECT_EQ(d.mesh.num_vertices, m.num_vertices) << "vertex count";
  EXPECT_EQ(d.mesh.triangles, m.triangles) << "triangles";
  if (d.mesh.frames.size() != m.frames.size()) {
    ADD_FAILURE() << "frame count " << d.mesh.frames.size() << ", expected " << m.frames.size();
    return r;
  }
  int worst_grid = 0;
  for (size_t f = 0; f < m.frames.size(); ++f) {
    if (d.mesh.frames[f].size() != m.num_vertices || d.grid[f].size() != m.num_vertices) {
      ADD_FAILURE() << "frame " << f << ": " << d.mesh.frames[f].size() << " vertices, expected " << m.num_vertices;
      return r;
    }
    for (uint32_t v = 0; v < m.num_vertices; ++v)
      for (int a = 0; a < 3; ++a) {
        const int err = std::abs(int{d.grid[f][v][a]} - int{r.input_on_grid[f][v][a]});
        worst_grid = std::max(worst_grid, err);
        const double got = d.mesh.frames[f][v][a], want = m.frames[f][v][a];
        // Half a step of grid quantisation, the P-frame tolerance, and the rounding of the double
        // evaluation of origin + q * step (relative to the magnitudes involved).
        const double bound = (0.5 + (f ? p_frame_tolerance : 0)) * double{step} +
                             1e-12 * (std::fabs(want) + std::fabs(double{float_of(h.bbox_min_bits[a])}));
        if (!std::isfinite(got) || !(std::fabs(got - want) <= bound)) {
          ADD_FAILURE() << "frame " << f << ", vertex " << v << ", axis " << "xyz"[a] << ": decoded " << got
                        << ", input " << want << ", error " << std::fabs(got - want) << " > bound " << bound;
          return r;
        }
      }
  }
  EXPECT_LE(worst_grid, p_frame_tolerance) << "largest P-frame error in grid units";
  return r;
}

// Expects the encoder to reject m with std::invalid_argument whose message contains `names` (and
// `where`, when given: the frame and vertex at fault).
void expect_rejected(const AnimatedMesh& m, const EncoderConfig& cfg, const std::string& names,
                     const std::string& what, const std::string& where = "") {
  SCOPED_TRACE(what);
  try {
    encode_animation(m, cfg);
    ADD_FAILURE() << "accepted; expected an error naming \"" << names << "\"";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_FALSE(msg.empty());
    EXPECT_NE(msg.find(names), std::string::npos) << "message \"" << msg << "\" does not name \"" << names << "\"";
    EXPECT_NE(msg.find(where), std::string::npos) << "message \"" << msg << "\" does not say \"" << where << "\"";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type, message: " << e.what();
  }
}

std::string at(size_t frame, size_t vertex) {
  return "(frame " + std::to_string(frame) + ", vertex " + std::to_string(vertex) + ")";
}

// A mesh of V vertices whose frame f is position(f, v).
AnimatedMesh make_mesh(uint32_t V, uint32_t frames, const std::function<Position(uint32_t, uint32_t)>& position,
                       std::vector<Triangle> triangles = {}) {
  AnimatedMesh m;
  m.num_vertices = V;
  m.triangles = std::move(triangles);
  m.frames.resize(frames);
  for (uint32_t f = 0; f < frames; ++f)
    for (uint32_t v = 0; v < V; ++v) m.frames[f].push_back(position(f, v));
  return m;
}

// ----- 1. One vertex ----------------------------------------------------------------------------

TEST(DegenerateInput, OneVertexWithoutFacesRoundTripsMovingOrStatic) {
  const AnimatedMesh moving =
      make_mesh(1, 6, [](uint32_t f, uint32_t) { return Position{0.5 + 0.1 * f, -0.25 * f, 3.0 - 0.01 * f * f}; });
  const AnimatedMesh still = make_mesh(1, 6, [](uint32_t, uint32_t) { return Position{0.5, -0.25, 3.0}; });
  for (EntropyCoder c : kCoders)
    for (uint32_t k : {0u, 1u, 5u}) {  // K = 5 is more than V: the encoder caps it at V
      expect_faithful_stream(moving, lossless_enough(c, k), "one moving vertex");
      const EncodeResult r = expect_faithful_stream(still, lossless_enough(c, k), "one static vertex", 0);
      EXPECT_EQ(r.stats.clusters, 1u);
    }
}

// ----- 2. Point cloud -----------------------------------------------------------------------------

TEST(DegenerateInput, PointCloudWithoutFacesRoundTrips) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Position> base(50);
  for (auto& p : base) p = {u(rng), u(rng), u(rng)};
  // Two rigid groups: one rotating about z, one translating, with no connectivity at all.
  const AnimatedMesh cloud = make_mesh(50, 12, [&](uint32_t f, uint32_t v) {
    const Position& p = base[v];
    if (v % 2) return Position{p[0] + 0.05 * f, p[1] - 0.02 * f, p[2]};
    const double t = 0.1 * f;
    return Position{std::cos(t) * p[0] - std::sin(t) * p[1], std::sin(t) * p[0] + std::cos(t) * p[1], p[2]};
  });
  for (EntropyCoder c : kCoders)
    for (uint32_t k : {0u, 4u}) {
      EncoderConfig cfg = lossless_enough(c, k);
      cfg.reorder_vertices = k == 4;  // breadth-first order with no edges: every vertex its own component
      expect_faithful_stream(cloud, cfg, "point cloud " + test::seed_note(seed), 1);
    }
}

// ----- 3. Duplicate vertices --------------------------------------------------------------------

TEST(DegenerateInput, DuplicateVerticesReferencedByFacesRoundTrip) {
  // A moving sheet whose every vertex has a twin at the same position in every frame (a seam split
  // by normals, say); the faces of the first copy use vertices of the second copy too.
  const AnimatedMesh sheet = test::synthetic_animation(6, 5, 10, test::test_seed());
  const uint32_t n = sheet.num_vertices;
  AnimatedMesh m = sheet;
  m.num_vertices = 2 * n;
  for (auto& frame : m.frames) frame.insert(frame.end(), frame.begin(), frame.end());
  m.triangles.clear();
  for (size_t t = 0; t < sheet.triangles.size(); ++t) {
    Triangle tri = sheet.triangles[t];
    if (t % 2) tri[1] += n;  // half the faces use the twin for one corner
    m.triangles.push_back(tri);
  }
  for (const Triangle& t : sheet.triangles) m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  // And five more vertices that all sit on vertex 7 in every frame, each in a face with it.
  for (uint32_t i = 0; i < 5; ++i) {
    for (auto& frame : m.frames) frame.push_back(frame[7]);
    m.triangles.push_back({7, m.num_vertices, 8});
    ++m.num_vertices;
  }
  for (EntropyCoder c : kCoders)
    for (bool reorder : {false, true}) {
      EncoderConfig cfg = lossless_enough(c, reorder ? 3 : 0);
      cfg.reorder_vertices = reorder;
      const EncodeResult r = expect_faithful_stream(m, cfg, std::string("duplicates, reorder ") + (reorder ? "on" : "off"), 1);
      // Twins stay twins: they are quantised to the same grid point in every frame, and the I mesh
      // (lossless) reproduces that.
      for (uint32_t v = 0; v < n && !r.input_on_grid.empty(); ++v)
        ASSERT_EQ(r.reconstruction[0][v], r.reconstruction[0][v + n]) << "vertex " << v;
    }
}

// ----- 4. Zero-area faces -----------------------------------------------------------------------

TEST(DegenerateInput, ZeroAreaFacesAreAcceptedAndReproduced) {
  // Accepted, by design: docs/bitstream.md ("I mesh section") says "Degenerate triangles (repeated
  // indices) are allowed" and io/mesh.h calls a triangle that names a vertex more than once legal.
  // The triangles are output only (the motion model does not use their area), so a face with
  // collinear corners, a face like "f 1 1 2" and a face naming one vertex three times must come
  // back exactly, in order.
  AnimatedMesh m = make_mesh(6, 8, [](uint32_t f, uint32_t v) {
    // Vertices 0, 1, 2 on one line (in every frame), 3..5 a real triangle.
    if (v < 3) return Position{0.1 * v + 0.01 * f, 0.2 * v, 0.3 * v - 0.02 * f};
    return Position{double(v == 4) + 0.03 * f, double(v == 5), 0.5 * std::sin(0.2 * f)};
  });
  m.triangles = {{0, 1, 2}, {0, 0, 1}, {3, 4, 5}, {2, 2, 2}, {5, 3, 5}, {1, 0, 0}, {4, 4, 3}};
  for (EntropyCoder c : kCoders)
    for (bool reorder : {false, true}) {
      EncoderConfig cfg = lossless_enough(c);
      cfg.reorder_vertices = reorder;
      expect_faithful_stream(m, cfg, std::string("zero-area faces, reorder ") + (reorder ? "on" : "off"), 1);
    }
  // A mesh made only of degenerate faces, over one vertex.
  AnimatedMesh single = make_mesh(1, 3, [](uint32_t f, uint32_t) { return Position{1.0 * f, 0, 0}; });
  single.triangles = {{0, 0, 0}, {0, 0, 0}};
  for (EntropyCoder c : kCoders) expect_faithful_stream(single, lossless_enough(c), "only f 1 1 1 faces");
}

// ----- 5. Zero bounding box ---------------------------------------------------------------------

TEST(DegenerateInput, AllVerticesAtOnePointGiveAFiniteNonZeroGridStep) {
  // A zero extent must not become a step of 0 (division by zero, NaN positions) in the header.
  const AnimatedMesh sheet = test::synthetic_animation(4, 4, 1);
  // (1.5, -2, 3) are exact floats: the extent is exactly 0. (0.1, 0.2, 0.3) and 1e30 are not:
  // the origin is rounded down to float32, which leaves a tiny extent.
  const struct {
    const char* what;
    Position point;
  } points[] = {{"origin", {0, 0, 0}},
                {"(1.5, -2, 3)", {1.5, -2.0, 3.0}},
                {"(0.1, 0.2, 0.3)", {0.1, 0.2, 0.3}},
                {"(1e30, -1e30, 1e30)", {1e30, -1e30, 1e30}},
                {"(-0, -0, -0)", {-0.0, -0.0, -0.0}}};
  for (const auto& pt : points) {
    const Position point = pt.point;
    AnimatedMesh m = make_mesh(16, 5, [&](uint32_t, uint32_t) { return point; }, sheet.triangles);
    for (EntropyCoder c : kCoders) {
      const EncodeResult r = expect_faithful_stream(m, lossless_enough(c), std::string("all at ") + pt.what, 0);
      for (const auto& frame : r.reconstruction)
        for (const auto& q : frame) ASSERT_EQ(q, r.reconstruction[0][0]) << "every vertex on one grid point";
    }
  }
}

// ----- 6. Static sequence over a segment boundary -------------------------------------------------

TEST(DegenerateInput, StaticSequenceOfSeventyFramesCrossesTheSegmentBoundaryLosslessly) {
  AnimatedMesh m = test::synthetic_animation(5, 4, 1, test::test_seed());
  m.frames.resize(70, m.frames[0]);  // 69 P frames: a segment of 64 and one of 5
  for (EntropyCoder c : kCoders)
    for (uint32_t k : {0u, 2u}) {
      const EncodeResult r = expect_faithful_stream(m, lossless_enough(c, k), "static, 70 frames", 0);
      EXPECT_EQ(r.header.num_segments(), 2u);
      EXPECT_EQ(r.reconstruction, r.input_on_grid) << "a static sequence is reproduced exactly";
    }
}

// ----- 7. One and two frames ----------------------------------------------------------------------

TEST(DegenerateInput, OneFrameAndTwoFrameAnimationsRoundTrip) {
  const AnimatedMesh two = test::synthetic_animation(6, 6, 2, test::test_seed());
  AnimatedMesh one = two;
  one.frames.resize(1);
  for (EntropyCoder c : kCoders)
    for (uint32_t k : {0u, 3u}) {
      const EncodeResult r1 = expect_faithful_stream(one, lossless_enough(c, k), "one frame (F = 0)", 0);
      EXPECT_EQ(r1.header.num_segments(), 0u);
      const EncodeResult r2 = expect_faithful_stream(two, lossless_enough(c, k), "two frames (F = 1)", 1);
      EXPECT_EQ(r2.header.num_segments(), 1u);
    }
}

// ----- 8. Huge coordinates ------------------------------------------------------------------------

TEST(DegenerateInput, HugeCoordinatesUpToFloatMaxGiveFiniteHeaders) {
  const AnimatedMesh sheet = test::synthetic_animation(5, 5, 6, test::test_seed());
  // The sheet scaled and shifted: every coordinate x becomes scale * x + shift.
  auto scaled = [&](double scale, double shift) {
    AnimatedMesh m = sheet;
    for (auto& f : m.frames)
      for (auto& p : f)
        for (double& x : p) x = scale * x + shift;
    return m;
  };
  struct Case {
    const char* what;
    AnimatedMesh mesh;
  };
  std::vector<Case> cases = {
      {"around +1e30", scaled(1e26, 1e30)},
      {"around -1e30", scaled(1e26, -1e30)},
      {"spanning -1e30 .. 1e30", scaled(1e30, -0.5e30)},
      {"near 3e38", scaled(1e37, 3e38)},
      {"spanning -3e38 .. 3e38", scaled(2e38, -1e38)},
  };
  // The largest float itself, at both ends.
  AnimatedMesh extremes = sheet;
  extremes.frames[0][0] = {FLT_MAX, -FLT_MAX, FLT_MAX};
  extremes.frames.back()[3] = {-FLT_MAX, FLT_MAX, -FLT_MAX};
  cases.push_back({"+-FLT_MAX", extremes});
  // Mixed scales: one vertex at 1e20, the others around 1e-3 (they all land near grid point 0).
  AnimatedMesh mixed = scaled(1e-3, 0);
  for (auto& f : mixed.frames) f[12] = {1e20, -1e20, 1e20};
  cases.push_back({"one vertex at 1e20, the others at 1e-3", mixed});
  for (const Case& cs : cases)
    for (EntropyCoder c : kCoders) {
      const EncodeResult r = expect_faithful_stream(cs.mesh, lossless_enough(c, 2), cs.what, 1);
      // The grid keeps the vertices apart (no collapse of the frame onto one point).
      if (r.input_on_grid.empty()) continue;
      const auto& f0 = r.input_on_grid[0];
      EXPECT_TRUE(std::any_of(f0.begin(), f0.end(), [&](const auto& q) { return q != f0[0]; })) << cs.what;
    }
}

TEST(DegenerateInput, CoordinatesBeyondTheFloatRangeAreRejected) {
  // Positions are doubles (io/mesh.h) but the header's grid origin and step are float32: a coordinate
  // of magnitude above FLT_MAX would make the origin or the step infinite.
  const AnimatedMesh sheet = test::synthetic_animation(4, 4, 3);
  const double just_above = std::nextafter(double{FLT_MAX}, std::numeric_limits<double>::infinity());
  for (double x : {1e39, -1e39, just_above, -just_above, 1e300, -std::numeric_limits<double>::max()})
    for (size_t frame : {size_t{0}, size_t{2}})
      for (int axis : {0, 2}) {
        AnimatedMesh m = sheet;
        m.frames[frame][5][static_cast<size_t>(axis)] = x;
        expect_rejected(m, lossless_enough(EntropyCoder::coder3), "float32",
                        "coordinate " + std::to_string(x) + " in frame " + std::to_string(frame), at(frame, 5));
      }
  // All coordinates far out (the origin itself would be infinite).
  AnimatedMesh far = sheet;
  for (auto& f : far.frames)
    for (auto& p : f)
      for (double& x : p) x = x * 1e30 + 1e40;
  for (EntropyCoder c : kCoders) expect_rejected(far, lossless_enough(c), "float32", "all around 1e40", at(0, 0));
}

// ----- 9. NaN and infinity ------------------------------------------------------------------------

TEST(DegenerateInput, NanAndInfiniteCoordinatesAreRejectedInAnyFrame) {
  // (A NaN in frame 1 is tested in test_codec_synthetic.cpp; this adds infinities, the I frame and
  // the last frame, every axis.)
  const AnimatedMesh sheet = test::synthetic_animation(4, 4, 4);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double x : bad)
    for (size_t frame : {size_t{0}, size_t{3}})
      for (size_t axis = 0; axis < 3; ++axis) {
        AnimatedMesh m = sheet;
        m.frames[frame][frame == 0 ? 0 : 15][axis] = x;
        expect_rejected(m, lossless_enough(EntropyCoder::coder2), "non-finite",
                        std::to_string(x) + " in frame " + std::to_string(frame) + " axis " + std::to_string(axis),
                        at(frame, frame == 0 ? 0 : 15));
      }
  for (EntropyCoder c : kCoders) {
    AnimatedMesh m = sheet;
    m.frames[2][9] = {bad[0], bad[1], bad[2]};
    expect_rejected(m, lossless_enough(c), "non-finite", "NaN, +Inf, -Inf in one vertex", at(2, 9));
  }
}

// ----- 10. Tiny coordinates and negative zero ----------------------------------------------------

TEST(DegenerateInput, TinyCoordinatesAndNegativeZeroRoundTrip) {
  const AnimatedMesh sheet = test::synthetic_animation(5, 5, 6, test::test_seed());
  auto scaled = [&](double scale) {
    AnimatedMesh m = sheet;
    for (auto& f : m.frames)
      for (auto& p : f)
        for (double& x : p) x *= scale;
    return m;
  };
  // 1e-30: a normal float32 step (~1.7e-35). 1e-40: the step is a float32 subnormal (2.8e-45).
  // 1e-300: the step would be below the smallest float32 subnormal, so it is rounded up to it
  // (1.4e-45) and every position lands on the one grid point nearest 0, within half a step.
  for (double scale : {1e-30, 1e-40})
    for (EntropyCoder c : kCoders)
      expect_faithful_stream(scaled(scale), lossless_enough(c, 2), scale == 1e-30 ? "spread 1e-30" : "spread 1e-40", 1);
  for (EntropyCoder c : kCoders) expect_faithful_stream(scaled(1e-300), lossless_enough(c, 2), "spread 1e-300", 0);

  // Negative zero: every third vertex of the sheet has z = -0.0 and +0.0 in alternate frames (the
  // same number, a different bit pattern), vertex 0 is (-0.0, -0.0, -0.0) in every frame, and a
  // sheet of only -0.0.
  AnimatedMesh zeros = sheet;
  for (size_t f = 0; f < zeros.frames.size(); ++f) {
    for (size_t v = 0; v < zeros.num_vertices; v += 3) zeros.frames[f][v][2] = (f + v) % 2 ? -0.0 : 0.0;
    zeros.frames[f][0] = {-0.0, -0.0, -0.0};
  }
  AnimatedMesh negative = sheet;
  for (auto& f : negative.frames)
    for (auto& p : f) p = {-0.0, -0.0, -0.0};
  for (EntropyCoder c : kCoders) {
    expect_faithful_stream(zeros, lossless_enough(c, 2), "-0.0 mixed in", 1);
    const EncodeResult r = expect_faithful_stream(negative, lossless_enough(c), "all -0.0", 0);
    DecodedAnimation d;
    MemoryByteSource src(r.stream.data(), r.stream.size());
    ASSERT_TRUE(decode_animation(src, d).ok());
    for (const auto& f : d.mesh.frames)
      for (const auto& p : f)
        for (double x : p) ASSERT_EQ(x, 0.0);  // -0.0 == 0.0: a zero comes back as a zero
  }
}

// ----- 11. Face indices out of range --------------------------------------------------------------

TEST(DegenerateInput, FaceIndexEqualToTheVertexCountOrNegativeIsRejected) {
  // The reader's out-of-range, zero and negative OBJ indices are tested in tests/io/test_mesh_io.cpp
  // (BadInput.FaceIndexOutOfRangeNamesFileAndLine) and an index of 99 at the encoder in
  // test_codec_synthetic.cpp; this adds the boundary index V, a negative index as it arrives in the
  // unsigned Triangle (-1 -> 2^32 - 1), the last triangle and a mesh without other faces.
  const AnimatedMesh sheet = test::synthetic_animation(4, 4, 3);
  const uint32_t V = sheet.num_vertices;
  for (uint32_t bad : {V, V + 1, static_cast<uint32_t>(-1), static_cast<uint32_t>(-2), 1u << 20})
    for (size_t corner = 0; corner < 3; ++corner) {
      AnimatedMesh m = sheet;
      m.triangles.back()[corner] = bad;
      expect_rejected(m, lossless_enough(EntropyCoder::coder3), "vertex that does not exist",
                      "index " + std::to_string(bad) + " at corner " + std::to_string(corner));
    }
  AnimatedMesh point = make_mesh(1, 2, [](uint32_t f, uint32_t) { return Position{0.0, 1.0 * f, 0.0}; });
  point.triangles = {{0, 0, 1}};
  for (EntropyCoder c : kCoders) expect_rejected(point, lossless_enough(c), "vertex that does not exist", "f 1 1 2 on one vertex");
  // The boundary itself is accepted: index V - 1.
  AnimatedMesh ok = sheet;
  ok.triangles.back() = {V - 1, V - 1, 0};
  expect_faithful_stream(ok, lossless_enough(EntropyCoder::coder3), "index V - 1", 1);
}

// ----- 12. Frames with different vertex counts ----------------------------------------------------

TEST(DegenerateInput, FramesWithDifferentVertexCountsAreRejected) {
  // (The reader's check on a folder of frames is tested in tests/io, BadInput.VertexCountDiffersAcrossFrames.)
  const AnimatedMesh sheet = test::synthetic_animation(4, 4, 4);
  for (EntropyCoder c : kCoders) {
    AnimatedMesh shorter = sheet;
    shorter.frames[2].pop_back();
    expect_rejected(shorter, lossless_enough(c), "different vertex count", "a P frame with one vertex fewer");
    AnimatedMesh longer = sheet;
    longer.frames[3].push_back({0, 0, 0});
    expect_rejected(longer, lossless_enough(c), "different vertex count", "the last frame with one vertex more");
    AnimatedMesh first = sheet;
    first.frames[0].pop_back();
    expect_rejected(first, lossless_enough(c), "different vertex count", "the I frame shorter than num_vertices");
    AnimatedMesh empty_frame = sheet;
    empty_frame.frames[1].clear();
    expect_rejected(empty_frame, lossless_enough(c), "different vertex count", "an empty P frame");
    AnimatedMesh declared = sheet;
    declared.num_vertices = 17;  // the frames hold 16
    expect_rejected(declared, lossless_enough(c), "different vertex count", "num_vertices above the frames' count");
    AnimatedMesh none = sheet;
    none.num_vertices = 0;
    none.triangles.clear();
    for (auto& f : none.frames) f.clear();
    expect_rejected(none, lossless_enough(c), "vertex count", "no vertices in any frame");
  }
}

}  // namespace
}  // namespace famc
