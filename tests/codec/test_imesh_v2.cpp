// The version 2 I mesh (docs/bitstream.md, "Version 2: I mesh section"): the writer against the golden
// decoder on crafted meshes (non-manifold edges and vertices, holes, several components, isolated and
// repeated vertices, flipped neighbours, duplicate triangles) and seeded random triangle soups; whole
// version 2 streams of the chicken excerpt; every truncated prefix and every bit flip of a stream; the
// frozen version 2 streams (tests/codec/frozen_v2). Each mesh is compared with its decode field by
// field: the positions in the user's order, the triangles as sets with windings (canonical_triangles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "codec_util.h"
#include "common/imesh_v2_coding.h"
#include "enc/imesh_writer_v2.h"
#include "io/mesh_io.h"
#include "md5.h"
#include "test_seed.h"

namespace famc {
namespace {

struct Mesh {
  uint32_t V = 0;
  std::vector<std::array<uint16_t, 3>> positions;  // user order
  std::vector<Triangle> triangles;                 // user indices
};

StreamHeader v2_header(const Mesh& m, uint8_t grid_bits = 16) {
  StreamHeader h;
  h.version = 2;
  h.grid_bits = grid_bits;
  h.num_vertices = m.V;
  h.num_triangles = static_cast<uint32_t>(m.triangles.size());
  return h;
}

// The mesh in the traversal's order, as the encoder hands it to the writer.
ImeshSyntax coded_syntax(const Mesh& m) {
  ImeshSyntax s;
  s.coded_to_original = imesh_v2_vertex_order(m.V, m.triangles);
  std::vector<uint32_t> coded_of(m.V);
  for (uint32_t c = 0; c < m.V; ++c) coded_of[s.coded_to_original[c]] = c;
  s.vertex_order_present = true;
  for (uint32_t c = 0; c < m.V; ++c) s.positions.push_back(m.positions[s.coded_to_original[c]]);
  for (const Triangle& t : m.triangles) s.triangles.push_back({coded_of[t[0]], coded_of[t[1]], coded_of[t[2]]});
  return s;
}

SectionBytes section_of(const std::vector<uint8_t>& bytes) {
  SectionBytes b;
  b.declared = static_cast<uint32_t>(bytes.size());
  b.data = bytes;
  return b;
}

// Empty when the decode of `out` is `m` (positions in the user's order, triangles as sets with windings).
std::string difference(const Mesh& m, const ImeshOutput& out) {
  std::ostringstream o;
  if (out.positions.size() != m.V || out.coded_to_original.size() != m.V) {
    o << "decoded " << out.positions.size() << " positions, " << out.coded_to_original.size() << " order entries for V "
      << m.V;
    return o.str();
  }
  for (uint32_t c = 0; c < m.V; ++c) {
    const uint32_t u = out.coded_to_original[c];
    if (out.positions[c] != m.positions[u]) {
      o << "vertex " << u << " (coded " << c << "): decoded (" << out.positions[c][0] << " " << out.positions[c][1] << " "
        << out.positions[c][2] << "), coded (" << m.positions[u][0] << " " << m.positions[u][1] << " " << m.positions[u][2]
        << ")";
      return o.str();
    }
  }
  std::vector<Triangle> got;
  for (const auto& t : out.triangles)
    got.push_back({out.coded_to_original[t[0]], out.coded_to_original[t[1]], out.coded_to_original[t[2]]});
  const std::vector<Triangle> a = canonical_triangles(got), b = canonical_triangles(m.triangles);
  if (a.size() != b.size()) {
    o << got.size() << " triangles decoded, " << m.triangles.size() << " coded";
    return o.str();
  }
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) {
      o << "canonical triangle " << i << ": decoded (" << a[i][0] << " " << a[i][1] << " " << a[i][2] << "), coded ("
        << b[i][0] << " " << b[i][1] << " " << b[i][2] << ")";
      return o.str();
    }
  return {};
}

// Writes and decodes m; returns the section bytes.
std::vector<uint8_t> round_trip(const Mesh& m, const std::string& what, uint8_t grid_bits = 16) {
  const StreamHeader h = v2_header(m, grid_bits);
  SectionBits bits;
  const std::vector<uint8_t> bytes = write_imesh_section_v2(h, coded_syntax(m), bits);
  ImeshOutput out;
  const Status st = decode_imesh_section(section_of(bytes), h, out);
  EXPECT_TRUE(st.ok()) << what << ": " << st.message;
  if (st.ok()) EXPECT_EQ(difference(m, out), "") << what;
  return bytes;
}

Mesh with_positions(uint32_t V, std::vector<Triangle> triangles, uint64_t seed, uint8_t grid_bits = 16) {
  Mesh m;
  m.V = V;
  m.triangles = std::move(triangles);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<uint32_t> q(0, (1u << grid_bits) - 1);
  for (uint32_t v = 0; v < V; ++v) m.positions.push_back({uint16_t(q(rng)), uint16_t(q(rng)), uint16_t(q(rng))});
  return m;
}

// An nx x ny grid of vertices, two triangles per cell, the cells in `skip` left out (holes).
std::vector<Triangle> grid(uint32_t nx, uint32_t ny, uint32_t first = 0, std::vector<uint32_t> skip = {}) {
  std::vector<Triangle> t;
  for (uint32_t y = 0; y + 1 < ny; ++y)
    for (uint32_t x = 0; x + 1 < nx; ++x) {
      if (std::find(skip.begin(), skip.end(), y * (nx - 1) + x) != skip.end()) continue;
      const uint32_t v = first + y * nx + x;
      t.push_back({v, v + 1, v + nx});
      t.push_back({v + 1, v + nx + 1, v + nx});
    }
  return t;
}

// A closed octahedron: every vertex of valence 4, every edge shared by two triangles.
std::vector<Triangle> octahedron(uint32_t f = 0) {
  return {{f + 0, f + 2, f + 4}, {f + 2, f + 1, f + 4}, {f + 1, f + 3, f + 4}, {f + 3, f + 0, f + 4},
          {f + 2, f + 0, f + 5}, {f + 1, f + 2, f + 5}, {f + 3, f + 1, f + 5}, {f + 0, f + 3, f + 5}};
}

TEST(ImeshV2, CraftedMeshesRoundTrip) {
  const uint64_t seed = test::test_seed();
  struct Case {
    const char* what;
    uint32_t V;
    std::vector<Triangle> triangles;
  };
  std::vector<Case> cases = {
      {"one vertex, no triangle", 1, {}},
      {"isolated vertices only", 5, {}},
      {"one triangle", 3, {{0, 1, 2}}},
      {"closed octahedron", 6, octahedron()},
      {"open grid", 30, grid(6, 5)},
      {"grid with holes", 36, grid(6, 6, 0, {0, 7, 12, 13, 24})},
      {"three components and isolated vertices", 6 + 20 + 3 + 4, [] {
         std::vector<Triangle> t = octahedron();
         for (const Triangle& x : grid(5, 4, 6)) t.push_back(x);
         t.push_back({26, 27, 28});
         return t;
       }()},
      {"non-manifold edge: three triangles on edge 0-1", 5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}},
      {"non-manifold vertex: two fans touching at 0", 7, {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}}},
      {"flipped neighbour", 4, {{0, 1, 2}, {0, 1, 3}}},
      {"degenerate triangles", 4, {{0, 0, 1}, {1, 2, 3}, {2, 2, 2}, {3, 2, 1}}},
      {"duplicate triangles", 4, {{0, 1, 2}, {0, 1, 2}, {2, 1, 3}, {1, 2, 0}}},
      {"vertices in reverse order", 30, [] {
         std::vector<Triangle> t = grid(6, 5);
         for (Triangle& x : t)
           for (uint32_t& v : x) v = 29 - v;
         return t;
       }()},
  };
  for (size_t i = 0; i < cases.size(); ++i)
    round_trip(with_positions(cases[i].V, cases[i].triangles, seed + i), cases[i].what);
  // The coarsest grid: every residual of few classes.
  round_trip(with_positions(36, grid(6, 6), seed, 4), "grid G 4", 4);
}

// Random triangle soups: any list of indices, any mix of the cases above.
TEST(ImeshV2, RandomTriangleSoupsRoundTrip) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 300; ++i) {
    const uint32_t V = 1 + static_cast<uint32_t>(rng() % 40);
    const uint32_t T = static_cast<uint32_t>(rng() % 60);
    std::vector<Triangle> t(T);
    // Mostly a local band of indices (edges shared), sometimes anything.
    for (Triangle& x : t) {
      const uint32_t base = static_cast<uint32_t>(rng() % V);
      for (uint32_t& v : x) v = rng() % 4 ? (base + static_cast<uint32_t>(rng() % 3)) % V : static_cast<uint32_t>(rng() % V);
    }
    const uint8_t G = static_cast<uint8_t>(4 + rng() % 13);
    round_trip(with_positions(V, t, rng(), G), "soup " + std::to_string(i) + " " + test::seed_note(seed), G);
    if (HasFailure()) break;
  }
}

// The traversal depends on the triangles' order and windings only: relabelled by its own order, a
// mesh traverses to the identity.
TEST(ImeshV2, TraversalOrderOfTheCodedMeshIsTheIdentity) {
  const Mesh m = with_positions(36, grid(6, 6, 0, {3, 9}), 7);
  const ImeshSyntax s = coded_syntax(m);
  const std::vector<uint32_t> again = imesh_v2_vertex_order(m.V, s.triangles);
  for (uint32_t c = 0; c < m.V; ++c) ASSERT_EQ(again[c], c);
  ImeshSyntax wrong = s;  // vertices 1 and 2 swapped: the first triangle meets vertex 2 second
  for (Triangle& t : wrong.triangles)
    for (uint32_t& v : t) v = v == 1 ? 2 : v == 2 ? 1 : v;
  SectionBits bits;
  EXPECT_THROW(write_imesh_section_v2(v2_header(m), wrong, bits), std::invalid_argument);
}

// order_delta against a direct count: the untaken indices met walking the cycle from the first index
// above prev to o, symmetrised; order_index inverts it and refuses a delta outside the range.
TEST(ImeshV2, OrderDeltaCountsOnlyTheUntakenIndices) {
  const uint64_t seed = test::test_seed();
  std::mt19937 rng(static_cast<uint32_t>(seed));
  for (int trial = 0; trial < 300; ++trial) {
    const uint32_t V = 1 + rng() % 80;
    std::vector<uint32_t> perm(V);
    for (uint32_t i = 0; i < V; ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    ImeshV2Unseen unseen(V);
    std::vector<uint8_t> taken(V, 0);
    int64_t prev = -1;
    for (uint32_t o : perm) {
      int32_t n = 0, steps = 0;
      for (uint32_t i = 0; i < V; ++i) n += !taken[i];
      for (uint32_t i = static_cast<uint32_t>((prev + 1) % V); i != o; i = (i + 1) % V) steps += !taken[i];
      const int32_t want = steps <= (n - 1) / 2 ? steps : steps - n;
      ASSERT_EQ(unseen.size(), static_cast<uint32_t>(n));
      ASSERT_EQ(order_delta(unseen, prev, o), want) << "seed " << seed << ", V " << V << ", index " << o;
      ASSERT_EQ(order_index(unseen, prev, want), o) << "seed " << seed << ", V " << V;
      EXPECT_EQ(order_index(unseen, prev, (n - 1) / 2 + 1), UINT32_MAX);
      EXPECT_EQ(order_index(unseen, prev, -(n / 2) - 1), UINT32_MAX);
      unseen.take(o), taken[o] = 1, prev = o;
    }
  }
}

AnimatedMesh excerpt(uint32_t frames) {
  AnimatedMesh m = read_animation(FAMC_EXCERPT_FRAMES);
  m.frames.resize(frames);
  return m;
}

EncoderConfig v2_config() {
  EncoderConfig c;
  c.bitstream_version = 2;
  c.rate_distortion = false;
  c.clusters = 4;
  return c;
}

// A whole version 2 stream: the decode equals the encoder's reconstruction, the triangles are the
// input's, and the I mesh is smaller than version 1's.
TEST(ImeshV2, ChickenExcerptStreamRoundTrips) {
  const AnimatedMesh m = excerpt(5);
  const EncodeResult r = encode_animation(m, v2_config());
  ASSERT_EQ(r.stream[4], 2);
  test::GridCollector g;
  const Status st = test::decode_grid(r.stream, g);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(test::first_difference(r.reconstruction, g.frames), "");
  EXPECT_EQ(canonical_triangles(g.triangles), canonical_triangles(m.triangles));
  EncoderConfig v1 = v2_config();
  v1.bitstream_version = 1;
  const EncodeResult r1 = encode_animation(m, v1);
  const double bpv2 = 8.0 * double(r.stats.imesh_bytes) / m.num_vertices;
  const double bpv1 = 8.0 * double(r1.stats.imesh_bytes) / m.num_vertices;
  std::cout << "chicken excerpt I mesh, G 16: v1 " << bpv1 << " bits per vertex, v2 " << bpv2 << "\n";
  EXPECT_LT(bpv2, bpv1);
}

Mesh small_stream_mesh() { return with_positions(16, grid(4, 4, 0, {4}), 99); }

std::vector<uint8_t> small_stream() {
  const Mesh m = small_stream_mesh();
  std::vector<uint8_t> s;
  write_stream_header(v2_header(m), s);
  SectionBits bits;
  append_section(write_imesh_section_v2(v2_header(m), coded_syntax(m), bits), s);
  SkinningSyntax sk;  // one cluster
  sk.cluster_of_vertex.assign(m.V, 0);
  sk.centres = {{0, 0, 0}};
  sk.neighbours.resize(1);
  sk.eta.assign(m.V, 0);
  sk.weights.resize(m.V);
  append_section(write_skinning_section(v2_header(m), sk, bits), s);
  return s;
}

TEST(ImeshV2, EveryTruncatedPrefixIsRejected) {
  const std::vector<uint8_t> s = small_stream();
  test::GridCollector whole;
  ASSERT_TRUE(test::decode_grid(s, whole).ok());
  for (size_t n = 0; n < s.size(); ++n) {
    const std::vector<uint8_t> prefix(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
    test::GridCollector g;
    const Status st = test::decode_grid(prefix, g);
    EXPECT_EQ(st.code, StatusCode::truncated) << "prefix of " << n << " of " << s.size() << " bytes: " << st.message;
  }
}

// Every single bit flip of the header and the I mesh section is rejected or changes the output, but
// for at most one: the section's stop bit (the terminating bin is 1 whatever its value, and the framing
// does not check it, docs/bitstream.md "CABAC segment framing"). None crashes (fuzz/fuzz_imesh_v2 runs
// the parser under ASan and UBSan).
TEST(ImeshV2, EveryBitFlipIsRejectedOrChangesTheOutput) {
  const std::vector<uint8_t> s = small_stream();
  test::GridCollector whole;
  ASSERT_TRUE(test::decode_grid(s, whole).ok());
  // The skinning section's output is not compared here: its bits are left alone.
  const size_t imesh_end = kStreamHeaderBytes + 4 + (s[40] | s[41] << 8 | s[42] << 16 | size_t{s[43]} << 24);
  int rejected = 0, changed = 0;
  std::vector<size_t> unchanged;
  for (size_t bit = 0; bit < 8 * imesh_end; ++bit) {
    std::vector<uint8_t> f = s;
    f[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    test::GridCollector g;
    const Status st = test::decode_grid(f, g);
    if (!st.ok()) {
      ++rejected;
      continue;
    }
    const bool same = g.frames == whole.frames && g.triangles == whole.triangles && g.order == whole.order &&
                      std::memcmp(&g.header, &whole.header, sizeof g.header) == 0;
    if (same) unchanged.push_back(bit);
    else ++changed;
  }
  std::cout << 8 * imesh_end << " bit flips: " << rejected << " rejected, " << changed << " decode to another mesh, "
            << unchanged.size() << " to the same\n";
  ASSERT_LE(unchanged.size(), 1u);
  // The stop bit: the last 1 of the section, followed by the zero alignment bits.
  const uint8_t last = s[imesh_end - 1];
  ASSERT_NE(last, 0);
  size_t stop = 8 * (imesh_end - 1);
  while (!(last >> (stop % 8) & 1)) ++stop;
  if (!unchanged.empty()) EXPECT_EQ(unchanged[0], stop) << "only the stop bit";
  EXPECT_GT(rejected, changed);
}

// ---- frozen version 2 streams (tests/codec/frozen_v2: "name output_md5 stream_md5" per line) -------

struct FrozenV2 {
  const char* name;
  uint32_t frames;
  EncoderConfig cfg;
};
std::vector<FrozenV2> frozen_v2_cases() {
  EncoderConfig a = v2_config();
  EncoderConfig b = v2_config();
  b.grid_bits = 12, b.clusters = 1, b.segment_frames = 4;
  return {{"chicken4_v2_k4", 4, a}, {"chicken6_v2_k1_seg4_g12", 6, b}};
}

std::string frozen_path(const std::string& name) { return std::string(FAMC_FROZEN_V2_DIR) + "/" + name + ".famc"; }

// md5 of the decoded output: the positions of every frame (coded order), the I mesh's triangles and
// its vertex order, each value little-endian.
std::string output_md5(const test::GridCollector& g) {
  std::vector<uint8_t> bytes = test::output_bytes(g.coded);
  auto u32 = [&](uint32_t x) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(x >> (8 * i)));
  };
  for (const auto& t : g.triangles)
    for (uint32_t v : t) u32(v);
  for (uint32_t o : g.order) u32(o);
  return test::md5_hex(bytes);
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(ImeshV2, FrozenStreamsDecodeToTheirMd5AndTheEncoderRewritesThem) {
  std::ifstream list(std::string(FAMC_FROZEN_V2_DIR) + "/md5.txt");
  std::string name, out_md5, stream_md5;
  size_t n = 0;
  const std::vector<FrozenV2> cases = frozen_v2_cases();
  while (list >> name >> out_md5 >> stream_md5) {
    const std::vector<uint8_t> s = read_bytes(frozen_path(name));
    ASSERT_FALSE(s.empty()) << name;
    EXPECT_EQ(test::md5_hex(s), stream_md5) << name << ": the frozen file itself changed";
    test::GridCollector g;
    const Status st = test::decode_grid(s, g);
    ASSERT_TRUE(st.ok()) << name << ": " << st.message;
    EXPECT_EQ(output_md5(g), out_md5) << name;
    ASSERT_LT(n, cases.size());
    EXPECT_EQ(name, cases[n].name);
    const EncodeResult r = encode_animation(excerpt(cases[n].frames), cases[n].cfg);
    EXPECT_EQ(test::md5_hex(r.stream), stream_md5) << name << ": the encoder writes another stream";
    ++n;
  }
  EXPECT_EQ(n, cases.size());
}

TEST(ImeshV2, DISABLED_RegenerateFrozen) {
  std::ofstream list(std::string(FAMC_FROZEN_V2_DIR) + "/md5.txt");
  for (const FrozenV2& c : frozen_v2_cases()) {
    const EncodeResult r = encode_animation(excerpt(c.frames), c.cfg);
    std::ofstream(frozen_path(c.name), std::ios::binary)
        .write(reinterpret_cast<const char*>(r.stream.data()), static_cast<std::streamsize>(r.stream.size()));
    test::GridCollector g;
    ASSERT_TRUE(test::decode_grid(r.stream, g).ok());
    ASSERT_EQ(test::first_difference(r.reconstruction, g.frames), "");
    list << c.name << " " << output_md5(g) << " " << test::md5_hex(r.stream) << "\n";
  }
}

// ---- the shared sequences (slow tier): bits per vertex of the I mesh at G 16 -------------------------

class ImeshV2Real : public ::testing::TestWithParam<const char*> {};

// The I mesh of the sequence's stream at G 16, on the grid of the whole sequence: encoded as the first
// frame followed by two frames at the corners of the sequence's bounding box (the same grid, two cheap
// P frames). Issue 27's target is 30 bits per vertex, not met on every sequence yet (docs/results.md
// has the figures); this checks the decode and that version 2 is the smaller.
TEST_P(ImeshV2Real, BitsPerVertexAtGrid16) {
  const std::string dir = GetParam();
  if (dir.empty()) GTEST_SKIP() << "shared sequence absent";
  AnimatedMesh m = read_animation(dir);
  Position lo = m.frames[0][0], hi = lo;
  for (const auto& f : m.frames)
    for (const Position& p : f)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  m.frames.resize(1);
  m.frames.push_back(std::vector<Position>(m.num_vertices, lo));
  m.frames.push_back(std::vector<Position>(m.num_vertices, hi));
  EncoderConfig c = v2_config();
  c.clusters = 1;
  const EncodeResult r = encode_animation(m, c);
  test::GridCollector g;
  const Status st = test::decode_grid(r.stream, g);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(test::first_difference(r.reconstruction, g.frames), "");
  EXPECT_EQ(g.frames[0], r.input_on_grid[0]) << "the I mesh is lossless";
  EXPECT_EQ(canonical_triangles(g.triangles), canonical_triangles(m.triangles));
  c.bitstream_version = 1;
  const EncodeResult r1 = encode_animation(m, c);
  const double bpv2 = 8.0 * double(r.stats.imesh_bytes) / m.num_vertices;
  const double bpv1 = 8.0 * double(r1.stats.imesh_bytes) / m.num_vertices;
  std::cout << dir << ": V " << m.num_vertices << ", T " << m.triangles.size() << ", I mesh v1 " << bpv1
            << " bits per vertex, v2 " << bpv2 << "\n";
  EXPECT_LT(bpv2, bpv1);
}

INSTANTIATE_TEST_SUITE_P(Shared, ImeshV2Real,
                         ::testing::Values(FAMC_CHICKEN_FRAMES, FAMC_COW_FRAMES, FAMC_DANCE_FRAMES, FAMC_GALLOP_FRAMES,
                                           FAMC_COLLAPSE_FRAMES));

}  // namespace
}  // namespace famc
