#include "vectors/boundaries.h"

#include <array>
#include <cstdlib>
#include <stdexcept>

#include "common/binarization.h"
#include "common/cabac_encoder.h"
#include "common/idct.h"
#include "common/profile.h"
#include "common/skinning_prediction.h"
#include "enc/section_writer.h"
#include "vectors/crafted_sections.h"

namespace famc::vectors {

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
#define FAMC_TARGET(name, check, kind, at, past) {#name, #check, #kind, at, past},
#include "spec/checks.def"
#undef FAMC_TARGET
  };
  return t;
}

std::vector<std::string> target_sides(const Target& t) {
  const std::string k = t.kind;
  if (k == "value") return {"past"};
  if (k == "rounding") return {"tie+", "tie-"};
  return {"at", "past"};
}

namespace {

// --- a small complete stream, written by the encoder's section writers --------------------------

struct Scene {
  StreamHeader h;
  ImeshSyntax im;
  SkinningSyntax sk;
  std::vector<SegmentSyntax> segs;
};

// V vertices at (1 + v, 1 + v, 1 + v), one cluster centred on vertex 0, F frames in segments of S,
// every row empty, steps 1.
Scene scene(uint32_t V, uint32_t F, uint8_t S, uint8_t G = 8, uint8_t Qw = 4) {
  Scene c;
  c.h.grid_bits = G, c.h.weight_bits = Qw, c.h.f_shift = 0, c.h.segment_frames = S;
  c.h.num_vertices = V, c.h.num_triangles = 0, c.h.num_p_frames = F;
  c.h.grid_step_bits = 0x3f800000u;
  for (uint32_t v = 0; v < V; ++v) {
    const uint16_t x = static_cast<uint16_t>(1 + v);
    c.im.positions.push_back({x, x, x});
  }
  c.sk.cluster_of_vertex.assign(V, 0);
  c.sk.centres = {{1, 1, 1}};
  c.sk.neighbours = {{}};
  c.sk.eta.assign(V, 0);
  c.sk.weights.assign(V, {});
  for (uint32_t first = 0; first < F; first += S) {
    SegmentSyntax s;
    s.num_frames = std::min<uint32_t>(S, F - first);
    while ((1u << s.log2_dct_length) < s.num_frames) ++s.log2_dct_length;
    c.segs.push_back(s);
  }
  return c;
}

// Sizes every segment's rows for the scene's K and V (call after setting them).
void size_rows(Scene& c) {
  for (SegmentSyntax& s : c.segs) {
    s.motion_rows.resize(12 * size_t{c.sk.num_clusters});
    for (auto& a : s.axis_rows) a.resize(c.h.num_vertices);
  }
}

std::vector<uint8_t> build(Scene c) {
  size_rows(c);
  SectionBits bits;
  std::vector<uint8_t> s = header_bytes(c.h);
  append_section(write_imesh_section(c.h, c.im, bits), s);
  append_section(write_skinning_section(c.h, c.sk, bits), s);
  for (const SegmentSyntax& seg : c.segs) append_section(write_segment_section(c.h, seg, bits), s);
  return s;
}

// The byte offset and size of each section's payload (after its byte count), in stream order.
std::vector<std::pair<size_t, size_t>> sections(const std::vector<uint8_t>& s) {
  std::vector<std::pair<size_t, size_t>> v;
  for (size_t at = kStreamHeaderBytes; at + 4 <= s.size();) {
    const size_t n = uint32_t{s[at]} | uint32_t{s[at + 1]} << 8 | uint32_t{s[at + 2]} << 16 | uint32_t{s[at + 3]} << 24;
    v.push_back({at + 4, n});
    at += 4 + n;
  }
  return v;
}

void put_u32(std::vector<uint8_t>& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}

// --- sections written bin by bin, for the values no writer writes (crafted_sections.h) ------------

// An I mesh of V vertices at (1, 1, 1) apart from `first`, the first vertex's x.
void imesh_payload(BinEncoder& w, uint32_t V, int64_t first = 1) {
  ImeshContexts c;
  c.init();
  w.encode_bypass(0);
  for (uint32_t v = 0; v < V; ++v)
    for (int a = 0; a < 3; ++a)
      encode_uegk(w, {c.position_prefix[a], 2}, {kPositionK, 16, true}, v == 0 && a == 0 ? first : v == 0 ? 1 : 0);
}

StreamHeader small_header(uint32_t V, uint32_t T, uint32_t F, uint8_t S = 4) {
  StreamHeader h = scene(V, F, S).h;
  h.num_triangles = T;
  return h;
}

// A stream of one vertex whose skinning section has K clusters (every vertex in cluster 0) and the
// neighbour lists `lists` writes.
template <class Lists>
std::vector<uint8_t> skinning_stream(uint32_t K, Lists&& lists) {
  std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
  raw_section(s, [](BinEncoder& w) { imesh_payload(w, 1); });
  raw_section(s, [&](BinEncoder& w) { skinning_payload(w, K, 1, lists); });
  return s;
}

// A stream of one vertex and one P frame whose segment header is n - 1 and log2 (no rows).
std::vector<uint8_t> segment_header_stream(uint32_t F, uint8_t S, uint32_t n, uint32_t log2n) {
  Scene c = scene(1, 0, S);
  c.h.num_p_frames = F;
  std::vector<uint8_t> s = build(c);
  raw_section(s, [&](BinEncoder& w) {
    encode_fl(w, BinContexts::bypass(), n - 1, 6);
    encode_fl(w, BinContexts::bypass(), log2n, 3);
  });
  return s;
}

// --- N = 1 inverse DCT outputs ----------------------------------------------------------------------

// The N = 1 inverse DCT of coefficient X (docs/fixed_point.md): (X * T[0][0] + 2^13) >> 14, unclipped.
int64_t idct1(int64_t x) { return (x * IdctBasis(0).t[0][0] + (int64_t{1} << 13)) >> 14; }

struct LevelStep {
  int32_t level;
  uint32_t step;
};

// A level and a step whose product X gives the N = 1 output y exactly; false when no such product
// exists (|level| < 2^17, 1 <= step < 2^24).
bool level_step_for(int64_t y, LevelStep& out) {
  const int64_t t = IdctBasis(0).t[0][0];
  const int64_t x0 = ((y << 14) - (int64_t{1} << 13)) / t - 3;
  for (int64_t x = x0; x < x0 + 8; ++x) {
    if (idct1(x) != y) continue;
    const int64_t a = std::llabs(x);
    for (int64_t l = std::max<int64_t>(1, (a + profile::kMaxStep - 1) / profile::kMaxStep); l <= profile::kMaxAbsLevel; ++l)
      if (a % l == 0) {
        out = {static_cast<int32_t>(x < 0 ? -l : l), static_cast<uint32_t>(a / l)};
        return true;
      }
  }
  return false;
}

// The first output at or beyond y (away from zero) that a level * step reaches.
LevelStep first_reachable(int64_t y, int64_t& reached) {
  LevelStep ls{};
  for (reached = y; !level_step_for(reached, ls); reached += y < 0 ? -1 : 1) {}
  return ls;
}

// The smallest coefficient X whose N = 1 output is y (the level of a step-1 row).
int32_t level_for(int64_t y) {
  for (int32_t x = -profile::kMaxAbsLevel; x <= profile::kMaxAbsLevel; ++x)
    if (idct1(x) == y) return x;
  throw std::logic_error("no level gives the output");
}

struct Builder {
  std::vector<BoundaryVector> v;
  void add(const std::string& name, const std::string& description, std::vector<std::string> t,
           std::vector<uint8_t> stream) {
    v.push_back({"bound_" + name, description, std::move(t), std::move(stream)});
  }
};

void header_vectors(Builder& b) {
  Scene lo = scene(1, 1, 1, 4, 1);
  b.add("header_min", "G = 4, Qw = 1, S = 1, V = 1: every header minimum; complete sections",
        {"grid_bits_min:at", "weight_bits_min:at", "segment_frames_min:at", "num_vertices_min:at", "version:at",
         "reserved_bits:at", "header_length:at", "magic_length:at", "imesh_bytes:at", "skinning_bytes:at",
         "segment_bytes:at", "byte_count:at", "trailing_bytes:at", "segment_n:at", "step_zero:at"},
        build(lo));
  Scene hi = scene(1, 1, 64, 16, 12);
  hi.h.f_shift = 5;
  hi.h.entropy_coder = EntropyCoder::coder3;
  hi.segs[0].log2_dct_length = 6;
  b.add("header_max", "G = 16, Qw = 12, b = 5, S = 64, entropy_coder 3; the segment's DCT of length 64",
        {"grid_bits_max:at", "weight_bits_max:at", "f_shift_max:at", "segment_frames_max:at", "entropy_coder:at",
         "segment_log2_max:at"},
        build(hi));

  const std::vector<uint8_t> base = build(lo);
  struct Field {
    const char* name;
    size_t at, width;
    uint32_t value;
    const char* target;
  };
  const Field fields[] = {
      {"version_3", 4, 1, kBitstreamVersionMax + 1, "version:past"},  // the first version no tier decodes
      {"version_0", 4, 1, 0, "version:past"},
      {"entropy_coder_4", 5, 1, 4, "entropy_coder:past"},
      {"grid_bits_3", 6, 1, 3, "grid_bits_min:past"},
      {"grid_bits_17", 6, 1, 17, "grid_bits_max:past"},
      {"weight_bits_0", 7, 1, 0, "weight_bits_min:past"},
      {"weight_bits_13", 7, 1, 13, "weight_bits_max:past"},
      {"f_shift_6", 8, 1, 6, "f_shift_max:past"},
      {"segment_frames_0", 9, 1, 0, "segment_frames_min:past"},
      {"segment_frames_65", 9, 1, 65, "segment_frames_max:past"},
      {"reserved_1", 10, 1, 1, "reserved_bits:past"},
      {"num_vertices_0", 12, 4, 0, "num_vertices_min:past"},
      {"num_vertices_2_20_plus_1", 12, 4, profile::kMaxVertices + 1, "num_vertices_max:past"},
      {"num_vertices_2_20", 12, 4, profile::kMaxVertices, "num_vertices_max:at"},
      {"num_triangles_2_21_plus_1", 16, 4, profile::kMaxTriangles + 1, "num_triangles_max:past"},
      {"num_triangles_2_21", 16, 4, profile::kMaxTriangles, "num_triangles_max:at"},
      {"num_p_frames_2_20_plus_1", 20, 4, profile::kMaxFrames + 1, "num_p_frames_max:past"},
      {"num_p_frames_2_20", 20, 4, profile::kMaxFrames, "num_p_frames_max:at"},
  };
  for (const Field& f : fields) {
    std::vector<uint8_t> s = base;
    for (size_t i = 0; i < f.width; ++i) s[f.at + i] = static_cast<uint8_t>(f.value >> (8 * i));
    b.add(f.name, std::string("bound_header_min with ") + f.name, {f.target}, s);
  }
  b.add("header_40_bytes", "the header of bound_header_min and nothing after it", {"header_length:at"},
        {base.begin(), base.begin() + kStreamHeaderBytes});
  b.add("header_39_bytes", "its first 39 bytes", {"header_length:past"}, {base.begin(), base.begin() + kStreamHeaderBytes - 1});
  b.add("magic_4_bytes", "'FAMC' and nothing after it", {"magic_length:at"}, {base.begin(), base.begin() + 4});
  b.add("magic_3_bytes", "'FAM'", {"magic_length:past"}, {base.begin(), base.begin() + 3});
  {
    std::vector<uint8_t> s = base;
    s[3] = 'D';
    b.add("magic_famd", "bound_header_min with the magic 'FAMD'", {"magic:past"}, s);
  }
}

void framing_vectors(Builder& b) {
  const std::vector<uint8_t> base = build(scene(1, 1, 1, 4, 1));
  const auto sec = sections(base);  // I mesh, skinning, segment
  const char* const names[] = {"imesh", "skinning", "segment"};
  for (size_t i = 0; i < 3; ++i) {
    const size_t end = sec[i].first + sec[i].second;
    b.add(std::string(names[i]) + "_last_byte_missing", std::string("bound_header_min cut before the last byte of its ") + names[i] + " section",
          {std::string(names[i]) + "_bytes:past"}, {base.begin(), base.begin() + static_cast<std::ptrdiff_t>(end - 1)});
  }
  {  // one declared byte more than the engine consumes: the I mesh section with a zero byte appended
    std::vector<uint8_t> s(base.begin(), base.begin() + static_cast<std::ptrdiff_t>(sec[0].first + sec[0].second));
    put_u32(s, sec[0].first - 4, static_cast<uint32_t>(sec[0].second + 1));
    s.push_back(0);
    s.insert(s.end(), base.begin() + static_cast<std::ptrdiff_t>(sec[0].first + sec[0].second), base.end());
    b.add("imesh_one_byte_more", "bound_header_min with its I mesh byte count one larger (and a zero byte)", {"byte_count:past"}, s);
  }
  {
    std::vector<uint8_t> s = base;
    s.push_back(0);
    b.add("one_trailing_byte", "bound_header_min and one zero byte", {"trailing_bytes:past"}, s);
  }
  // a non-zero alignment bit: the lowest bit of the last byte of the first section that has one
  for (size_t i = 0; i < 3; ++i) {
    std::vector<uint8_t> s = base;
    const size_t last = sec[i].first + sec[i].second - 1;
    if (s[last] & 1) continue;
    s[last] |= 1;
    b.add("alignment_bit", std::string("bound_header_min with the last alignment bit of its ") + names[i] + " section set",
          {"alignment:past"}, s);
    break;
  }
  {  // end_of_section coded 0, then the flush
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      imesh_payload(w, 1);
      w.encode_terminate(0);
    });
    b.add("terminate_0", "an I mesh section whose end_of_section bin is 0", {"terminate:past"}, s);
  }
  for (uint32_t first9 : {509u, 510u}) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    const uint8_t payload[4] = {2, 0, 0, 0};
    s.insert(s.end(), payload, payload + 4);
    s.push_back(static_cast<uint8_t>(first9 >> 1));
    s.push_back(static_cast<uint8_t>((first9 & 1) << 7));
    b.add("init_offset_" + std::to_string(first9), "an I mesh section of 2 bytes whose first 9 bits are " + std::to_string(first9),
          {first9 == 509 ? "init_offset:at" : "init_offset:past"}, s);
  }
}

void binarization_vectors(Builder& b) {
  for (int ones : {28, 29}) {  // k = 3 + ones: 31 is still allowed, 32 is not
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [&](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_tu(w, {c.position_prefix[0], 2}, 16, 16);
      for (int i = 0; i < ones; ++i) w.encode_bypass(1);
      w.encode_bypass(0);
      for (int i = 0; i < 3 + ones; ++i) w.encode_bypass(0);
      w.encode_bypass(0);
    });
    b.add("eg3_prefix_" + std::to_string(ones), "position_delta with an EG3 prefix of " + std::to_string(ones) + " ones",
          {ones == 28 ? "eg_prefix:at" : "eg_prefix:past"}, s);
  }
  for (uint64_t m : {(uint64_t{1} << 31) - 1, uint64_t{1} << 31}) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [&](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_tu(w, {c.position_prefix[0], 2}, 16, 16);
      encode_egk(w, static_cast<uint32_t>(m - 16), kPositionK);
      w.encode_bypass(0);
    });
    const bool at = m < uint64_t{1} << 31;
    b.add(at ? "position_delta_2_31_minus_1" : "position_delta_2_31", at ? "position_delta of 2^31 - 1" : "position_delta of 2^31",
          {at ? "ueg_magnitude:at" : "ueg_magnitude:past"}, s);
  }
}

void imesh_vectors(Builder& b) {
  {
    Scene c = scene(3, 0, 4);
    c.h.num_triangles = 2;
    c.im.vertex_order_present = true;
    c.im.coded_to_original = {2, 0, 1};
    c.im.positions = {{0, 0, 0}, {255, 255, 255}, {5, 0, 255}};
    c.im.triangles = {{0, 1, 2}, {2, 2, 0}};
    b.add("imesh", "V = 3: coded_to_original 2 = V - 1, positions 0 and 2^G - 1, triangle corners 0 and V - 1",
          {"vertex_order_range:at", "position_min:at", "position_max:at", "triangle_index_min:at", "triangle_index_max:at"},
          build(c));
  }
  for (uint32_t index : {3u, 1u}) {  // V = 3: an index of V; a repeated index
    std::vector<uint8_t> s = header_bytes(small_header(3, 0, 0));
    raw_section(s, [&](BinEncoder& w) {
      w.encode_bypass(1);
      encode_fl(w, BinContexts::bypass(), 1, 2);
      encode_fl(w, BinContexts::bypass(), index, 2);
    });
    b.add(index == 3 ? "vertex_order_v" : "vertex_order_repeat", index == 3 ? "V = 3, coded_to_original[1] = 3" : "V = 3, coded_to_original = 1, 1",
          {index == 3 ? "vertex_order_range:past" : "vertex_order_repeat:past"}, s);
  }
  for (int64_t first : {int64_t{-1}, int64_t{256}}) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [&](BinEncoder& w) { imesh_payload(w, 1, first); });
    b.add(first < 0 ? "position_minus_1" : "position_2_g", first < 0 ? "first position -1" : "first position 2^G (G = 8)",
          {first < 0 ? "position_min:past" : "position_max:past"}, s);
  }
  for (int64_t corner : {int64_t{-1}, int64_t{2}}) {  // V = 2: corner0 -1; corner1 V
    std::vector<uint8_t> s = header_bytes(small_header(2, 1, 0));
    raw_section(s, [&](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      for (int i = 0; i < 6; ++i) encode_uegk(w, {c.position_prefix[i % 3], 2}, {kPositionK, 16, true}, 1);
      const std::array<int64_t, 3> d = corner < 0 ? std::array<int64_t, 3>{-1, 1, 1} : std::array<int64_t, 3>{0, 2, 1};
      for (int j = 0; j < 3; ++j) encode_uegk(w, {c.triangle_prefix[j], 2}, {kTriangleK, 16, true}, d[static_cast<size_t>(j)]);
    });
    b.add(corner < 0 ? "triangle_corner_minus_1" : "triangle_corner_v", corner < 0 ? "V = 2, corner 0 of -1" : "V = 2, corner 1 of V",
          {corner < 0 ? "triangle_index_min:past" : "triangle_index_max:past"}, s);
  }
}

void skinning_vectors(Builder& b) {
  {
    Scene c = scene(2, 1, 1);
    c.sk.num_clusters = 3;
    c.sk.cluster_of_vertex = {2, 0};
    c.sk.centres = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
    c.sk.neighbours = {{1, 2}, {}, {0}};
    c.sk.eta = {1, 1};
    c.sk.weights = {{16}, {8, 8}};
    b.add("skinning", "K = 3, Qw = 4: partition symbol K - 1, runs ending at V, K - 1 neighbours, neighbour K - 1, "
          "indices increasing by 1, weight sums 2^Qw",
          {"partition_symbol:at", "partition_run:at", "num_neighbours_below_k:at", "neighbour_index_max:at",
           "neighbour_index_increasing:at", "weight_sum:at"},
          build(c));
    c.sk.weights = {{16}, {9, 8}};
    b.add("weight_sum_17", "bound_skinning with the weights of vertex 1 summing to 2^Qw + 1", {"weight_sum:past"}, build(c));
  }
  {
    Scene c = scene(1, 0, 1);
    c.sk.num_clusters = 9;
    c.sk.centres.assign(9, {1, 1, 1});
    c.sk.neighbours.assign(9, {});
    c.sk.neighbours[0] = {1, 2, 3, 4, 5, 6, 7, 8};
    c.sk.eta = {1};
    c.sk.weights = {{2, 2, 2, 2, 2, 2, 2, 2}};
    b.add("neighbours_8", "K = 9, 8 neighbours", {"num_neighbours_max:at"}, build(c));
  }
  {  // partition: K = 3 and a symbol of 3; K = 2, V = 1 and a first run of 2
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) { imesh_payload(w, 1); });
    std::vector<uint8_t> t = s;
    raw_section(s, [](BinEncoder& w) {
      SkinningContexts c;
      c.init();
      encode_fl(w, BinContexts::bypass(), 2, 6);
      encode_fl(w, BinContexts::one(c.partition_symbol), 3, 2);
      encode_uegk(w, BinContexts::one(c.partition_run), kRunUegParams, 0);
    });
    b.add("partition_symbol_k", "K = 3, partition symbol 3", {"partition_symbol:past"}, s);
    raw_section(t, [](BinEncoder& w) {
      SkinningContexts c;
      c.init();
      encode_fl(w, BinContexts::bypass(), 1, 6);
      encode_fl(w, BinContexts::one(c.partition_symbol), 0, 1);
      encode_uegk(w, BinContexts::one(c.partition_run), kRunUegParams, 1);
    });
    b.add("partition_run_past_v", "V = 1, K = 2, a first run of 2", {"partition_run:past"}, t);
  }
  auto lists = [&](const char* name, const char* what, const char* target, uint32_t K, std::vector<uint32_t> l) {
    b.add(name, what, {target}, skinning_stream(K, [&](BinEncoder& w, SkinningContexts& c) {
            encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, l.size());
            for (uint32_t i : l) encode_fl(w, BinContexts::one(c.neighbour_index), i, index_bits(K));
          }));
  };
  lists("neighbours_9", "K = 12, 9 neighbours", "num_neighbours_max:past", 12, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  lists("neighbours_k", "K = 3, 3 neighbours", "num_neighbours_below_k:past", 3, {1, 2, 0});
  lists("neighbour_k", "K = 3, neighbour 3", "neighbour_index_max:past", 3, {3});
  lists("neighbour_self", "K = 3, cluster 0 lists 0", "neighbour_index_self:past", 3, {0});
  lists("neighbours_equal", "K = 3, neighbours 1, 1", "neighbour_index_increasing:past", 3, {1, 1});
}

void segment_vectors(Builder& b) {
  b.add("segment_n_plus_1", "F = 2, S = 2: a segment of 3 frames", {"segment_n:past"}, segment_header_stream(2, 2, 3, 2));
  b.add("log2_dct_length_7", "log2_dct_length 7", {"segment_log2_max:past"}, segment_header_stream(1, 1, 1, 7));
  b.add("dct_length_n", "F = 2, S = 2: n = 2 with N = 2", {"segment_length_n:at"}, segment_header_stream(2, 2, 2, 1));
  b.add("dct_length_n_minus_1", "F = 3, S = 3: n = 3 with N = 2", {"segment_length_n:past"}, segment_header_stream(3, 3, 3, 1));
  Scene c = scene(1, 1, 1);
  c.segs[0].step[1] = 0;
  b.add("step_b_0", "step_b 0", {"step_zero:past"}, build(c));
}

// Rows of the motion array (K = 3: 36 rows, N = 4, b = 0, so f_max = 4), one vertex.
Scene row_scene() {
  Scene c = scene(1, 1, 1);
  c.sk.num_clusters = 3;
  c.sk.centres.assign(3, {1, 1, 1});
  c.sk.neighbours.assign(3, {});
  c.segs[0].log2_dct_length = 2;
  size_rows(c);
  return c;
}

void row_vectors(Builder& b) {
  constexpr int32_t kMax = profile::kMaxAbsLevel;  // 2^17 - 1
  Scene c = row_scene();
  auto& m = c.segs[0].motion_rows;
  m[0].residual[0] = -kMax;                                 // level -(2^17 - 1)
  m[1].p = 1, m[1].f = 1, m[1].residual[0] = 2 * kMax;      // dimRes -3 (f_pred 4): 262142 + -131071
  m[2].p = 1, m[2].f = 4;                                   // f_pred 1 + 3 = f_max
  m[5].p = 5, m[5].f = 4;                                   // p = r
  m[33].p = 32, m[33].f = 4;                                // p = 32
  c.segs[0].step[2] = 19026;                                // 112871 * 19026 = 2^31 - 2
  c.segs[0].axis_rows[0][0].residual[0] = 112871;
  c.segs[0].axis_rows[1][0].residual[0] = -112871;
  b.add("rows", "K = 3, N = 4: levels -(2^17 - 1) and 2^17 - 1 (abs_level_minus1 262141), dimRes signs inferred at "
        "f_pred - 1 and f_max, p = r and p = 32, coefficients +-(2^31 - 2)",
        {"level_delta_neg:at", "level_delta_pos:at", "level_residual:at", "dimres_sign_neg:at", "dimres_sign_pos:at",
         "delta_offset_rows:at", "delta_offset_max:at", "coefficient_pos:at", "coefficient_neg:at"},
        build(c));
  auto variant = [&](const char* name, const char* what, std::vector<std::string> t, auto&& change) {
    Scene v = row_scene();
    change(v.segs[0]);
    b.add(name, what, std::move(t), build(v));
  };
  variant("p_r_plus_1", "motion row 5 with p = 6", {"delta_offset_rows:past"}, [](SegmentSyntax& s) { s.motion_rows[5].p = 6; });
  variant("p_33", "motion row 33 with p = 33", {"delta_offset_max:past"}, [](SegmentSyntax& s) { s.motion_rows[33].p = 33; });
  variant("dimres_f_max", "f_pred 4 = f_max, abs_dim_res 4: neither sign admissible",
          {"dimres_range:at", "dimres_sign_neg:past"}, [](SegmentSyntax& s) { s.motion_rows[1].p = 1, s.motion_rows[1].f = 0; });
  variant("dimres_f_max_plus_1", "f_pred 4, abs_dim_res 5 = f_max + 1", {"dimres_range:past"},
          [](SegmentSyntax& s) { s.motion_rows[1].p = 1, s.motion_rows[1].f = 9; });
  variant("dimres_pos_past", "f_pred 1, abs_dim_res 4: f_pred + delta = f_max + 1", {"dimres_sign_pos:past"},
          [](SegmentSyntax& s) { s.motion_rows[1].p = 1, s.motion_rows[1].f = 1, s.motion_rows[2].p = 1, s.motion_rows[2].f = 5; });
  variant("abs_level_minus1_262142", "a residual of 262143", {"level_residual:past"},
          [](SegmentSyntax& s) { s.motion_rows[0].residual[0] = 2 * kMax + 1; });
  for (int sign : {1, -1}) {
    variant(sign > 0 ? "level_2_17" : "level_minus_2_17", sign > 0 ? "level 2^17 after delta prediction" : "level -2^17",
            {sign > 0 ? "level_delta_pos:past" : "level_delta_neg:past"}, [&](SegmentSyntax& s) {
              s.motion_rows[0].residual[0] = sign * kMax;
              s.motion_rows[1].p = 1, s.motion_rows[1].f = 1, s.motion_rows[1].residual[0] = sign;
            });
    variant(sign > 0 ? "coefficient_2_31" : "coefficient_minus_2_31", sign > 0 ? "residual level 256 at step 2^23" : "level -256 at step 2^23",
            {sign > 0 ? "coefficient_pos:past" : "coefficient_neg:past"}, [&](SegmentSyntax& s) {
              s.step[2] = 1u << 23;
              s.axis_rows[0][0].residual[0] = sign * 256;
            });
  }
}

void rounding_vectors(Builder& b) {
  {  // inverse DCT ties of both signs, which the reconstruction turns into visible ties (r = 128 mod 256)
    Scene c = scene(2, 1, 1, 16);
    c.im.positions = {{1000, 1000, 1000}, {20000, 20000, 20000}};
    c.sk.centres = {{0, 0, 0}};
    size_rows(c);
    c.segs[0].step[2] = 8192;
    int32_t level[2] = {0, 0};
    for (int i = 0; i < 2; ++i)
      for (int32_t j = 1; !level[i]; j += 2) {
        const int32_t l = i == 0 ? j : -j;
        const int64_t x = int64_t{l} * 8192;
        if ((x * IdctBasis(0).t[0][0]) % 16384 == (i == 0 ? 8192 : -8192) && (idct1(x) % 256 + 256) % 256 == 128) level[i] = l;
      }
    c.segs[0].axis_rows[0][0].residual[0] = level[0];
    c.segs[0].axis_rows[0][1].residual[0] = level[1];
    b.add("round_idct", "N = 1 residual rows of X = 8192 * " + std::to_string(level[0]) + " and 8192 * " +
          std::to_string(level[1]) + ": inverse DCT sums at 2^13 mod 2^14 of both signs, outputs 128 mod 256",
          {"idct_round:tie+", "idct_round:tie-", "reconstruction_round:tie+"}, build(c));
  }
  {  // Qw = 1: two clusters of weight 1; D[0][0] = 4097 of clusters 1 and 2 (X = 5794), x0 - c = +-4095:
     // sum of w q = 2 * 4095 * 2^24 + 2^24 - 1 (vertex 0) and -(2^24 - 1) (vertex 1), both odd
    Scene c = scene(2, 1, 1, 16, 1);
    c.im.positions = {{4095, 0, 0}, {0, 0, 0}};
    c.sk.num_clusters = 3;
    c.sk.cluster_of_vertex = {0, 1};
    c.sk.centres = {{0, 0, 0}, {0, 0, 0}, {4095, 0, 0}};
    c.sk.neighbours = {{1}, {2}, {}};
    c.sk.eta = {1, 1};
    c.sk.weights = {{1}, {1}};
    size_rows(c);
    const int32_t x = level_for(4097);
    c.segs[0].motion_rows[1].residual[0] = x;  // row param 0 * K + cluster 1
    c.segs[0].motion_rows[2].residual[0] = x;
    b.add("round_prediction", "Qw = 1: skinned predictions at a tie of both signs (D = 4097, x0 - c = +-4095)",
          {"prediction_round:tie+", "prediction_round:tie-", "reconstruction_round:tie+"}, build(c));
  }
  {  // reconstruction at 0 and 2^G - 1 and one past each (x0 0 and 255, r -128, -129, 127, 128)
    Scene c = scene(4, 1, 1);
    c.im.positions = {{0, 0, 0}, {0, 0, 0}, {255, 255, 255}, {255, 255, 255}};
    c.sk.centres = {{0, 0, 0}};
    size_rows(c);
    const int64_t r[4] = {-128, -129, 127, 128};
    for (int v = 0; v < 4; ++v) c.segs[0].axis_rows[0][static_cast<size_t>(v)].residual[0] = level_for(r[v]);
    b.add("reconstruction_clip", "G = 8: x0 + r / 256 of -0.5, -0.50390625, 255.49609375 and 255.5: clipped at 0 and 2^G - 1 "
          "at and past the bound, and the negative tie",
          {"reconstruction_clip_low:at", "reconstruction_clip_low:past", "reconstruction_clip_high:at",
           "reconstruction_clip_high:past", "reconstruction_round:tie-"},
          build(c));
  }
  {  // inverse DCT clips: one segment per side (its steps are the segment's): D, b and r at +bound,
     // past +bound, at -bound, past -bound
    Scene c = scene(1, 4, 1, 16);
    c.im.positions = {{20000, 20000, 20000}};
    c.sk.centres = {{20000, 20000, 20000}};
    size_rows(c);
    const int64_t bound[3] = {kMaxAbsD, kMaxAbsB, kMaxAbsResidualQ8};
    std::string what;
    for (int seg = 0; seg < 4; ++seg) {
      SegmentSyntax& s = c.segs[static_cast<size_t>(seg)];
      const int64_t sign = seg < 2 ? 1 : -1;
      const bool past = seg & 1;
      for (int kind = 0; kind < 3; ++kind) {
        int64_t reached = 0;
        const LevelStep ls = first_reachable(sign * (bound[kind] + (past ? 1 : 0)), reached);
        if (!past && reached != sign * bound[kind]) throw std::logic_error("an inverse DCT clip bound no level * step reaches");
        s.step[kind] = ls.step;
        (kind == 0 ? s.motion_rows[0] : kind == 1 ? s.motion_rows[9] : s.axis_rows[0][0]).residual[0] = ls.level;
        what += (what.empty() ? "" : ", ") + std::to_string(reached);
      }
    }
    b.add("idct_clip", "N = 1, four segments: D, b, r at +bound, just past it, at -bound, just past it (" + what + ")",
          {"idct_clip_d_pos:at", "idct_clip_d_pos:past", "idct_clip_d_neg:at", "idct_clip_d_neg:past",
           "idct_clip_b_pos:at", "idct_clip_b_pos:past", "idct_clip_b_neg:at", "idct_clip_b_neg:past",
           "idct_clip_r_pos:at", "idct_clip_r_pos:past", "idct_clip_r_neg:at", "idct_clip_r_neg:past"},
          build(c));
  }
}

// nary segments (C model only; the hardware tiers refuse entropy_coder 0 at the header): the range
// decoder consumes exactly the declared bytes too. No valid nary vector joins the suite's valid ones,
// which every tier decodes: the at side is a stream whose one nary segment passes the check and that
// then fails the next one, an extra byte after it.
void nary_vectors(Builder& b) {
  Scene c = scene(2, 2, 2, 8, 4);
  c.h.entropy_coder = EntropyCoder::nary;
  size_rows(c);
  c.segs[0].axis_rows[0][0].residual[0] = 5;  // a few symbols, escapes and repeats, in both model sets
  c.segs[0].axis_rows[1][1].residual[1] = -5;
  c.segs[0].motion_rows[9].residual[0] = 3;
  c.segs[0].motion_rows[10].p = 1, c.segs[0].motion_rows[10].f = 2, c.segs[0].motion_rows[10].residual[1] = 3;
  const std::vector<uint8_t> base = build(c);
  const auto seg = sections(base).at(2);
  std::vector<uint8_t> at = base;
  at.push_back(0);
  b.add("nary_segment_exact", "entropy_coder 0 (nary): the segment's declared bytes all consumed, then one zero byte after "
        "the last segment", {"byte_count:at", "trailing_bytes:past"}, at);
  std::vector<uint8_t> past = base;
  put_u32(past, seg.first - 4, static_cast<uint32_t>(seg.second + 1));
  past.push_back(0);
  b.add("nary_segment_one_byte_more", "entropy_coder 0 (nary): the segment's byte count one larger (and a zero byte)",
        {"byte_count:past"}, past);
}

}  // namespace

std::vector<BoundaryVector> boundary_vectors() {
  Builder b;
  header_vectors(b);
  framing_vectors(b);
  binarization_vectors(b);
  imesh_vectors(b);
  skinning_vectors(b);
  segment_vectors(b);
  row_vectors(b);
  rounding_vectors(b);
  nary_vectors(b);
  return b.v;
}

}  // namespace famc::vectors
