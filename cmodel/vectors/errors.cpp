#include "vectors/errors.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "common/binarization.h"
#include "common/cabac_encoder.h"
#include "enc/section_writer.h"
#include "vectors/crafted_sections.h"
#include "vectors/dumps.h"

namespace famc::vectors {
namespace {

std::string slug(const std::string& message) {
  std::string s;
  for (size_t i = 0; i < message.size(); ++i) {
    const unsigned char u = static_cast<unsigned char>(message[i]);
    const bool minus = u == '-' && i + 1 < message.size() && std::isdigit(static_cast<unsigned char>(message[i + 1]));
    if (minus) s += "minus_";
    else if (std::isalnum(u)) s += static_cast<char>(std::tolower(u));
    else if (!s.empty() && s.back() != '_') s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.size() > 48) s.resize(48);
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

// Where decoding stopped: the section and the last syntax element before the error (so that one
// check reached from different places gives different error vectors).
class SiteObserver final : public DecoderObserver {
 public:
  void on_section(const SectionEvent& e) override { section = e.section, element = -1, array = -1; }
  void on_syntax(const SyntaxEvent& e) override {
    element = static_cast<int>(e.id);
    const bool row = e.id >= SyntaxId::skip_flag && e.id <= SyntaxId::f_minus1;
    array = row ? e.idx[0] : -1;
    if (e.id == SyntaxId::entropy_coder) coder = e.value;
  }
  // The section (a segment of the software-only configurations, whose syntax differs, by its
  // configuration), and for a row element whether it is a motion or a residual row (the two reach the
  // dequantisation check on different paths).
  std::string site() const {
    std::string s = section != SectionKind::segment ? section_label(section, 0)
                    : coder == static_cast<int64_t>(EntropyCoder::nary)   ? std::string("nary_segment")
                    : coder == static_cast<int64_t>(EntropyCoder::coder1) ? std::string("coder1_segment")
                                                                          : std::string("segment");
    if (array >= 0) s += array == kArrayMotion ? "_motion_row" : "_residual_row";
    return s;
  }
  // Where exactly (for the manifest): the last element before the error.
  std::string last_element() const {
    return element < 0 ? std::string("(none)") : std::string(syntax_name(static_cast<SyntaxId>(element)));
  }
  SectionKind section = SectionKind::header;
  int element = -1, array = -1;
  int64_t coder = -1;
};

class NullSink final : public DecoderSink {};

Status decode_at(const std::vector<uint8_t>& s, std::string& site, std::string& last) {
  SiteObserver obs;
  NullSink sink;
  MemoryByteSource src(s.data(), s.size());
  const Status st = decode_stream(src, sink, &obs);
  site = obs.site();
  last = obs.last_element();
  return st;
}

// --- crafted streams: checks that no single-byte change of a valid stream reaches ----------------

StreamHeader small_header(uint32_t V, uint32_t T, uint32_t F, uint8_t S = 4) {
  StreamHeader h;
  h.grid_bits = 8, h.weight_bits = 4, h.f_shift = 0, h.segment_frames = S;
  h.num_vertices = V, h.num_triangles = T, h.num_p_frames = F;
  h.grid_step_bits = 0x3f800000u;
  return h;
}

// The header, I mesh and skinning section of a stream of one vertex at (10, 10, 10) and one cluster:
// what the crafted segment cases start from.
std::vector<uint8_t> one_vertex_prefix(const StreamHeader& h, SectionBits& bits) {
  std::vector<uint8_t> s = header_bytes(h);
  ImeshSyntax im;
  im.positions = {{10, 10, 10}};
  append_section(write_imesh_section(h, im, bits), s);
  SkinningSyntax sk;
  sk.cluster_of_vertex = {0}, sk.centres = {{10, 10, 10}}, sk.neighbours = {{}}, sk.eta = {0}, sk.weights = {{}};
  append_section(write_skinning_section(h, sk, bits), s);
  return s;
}

// An I mesh payload of two vertices (position deltas 1) and one triangle with the corner deltas d.
void two_vertices_one_triangle(BinEncoder& w, const std::array<int64_t, 3>& d) {
  ImeshContexts c;
  c.init();
  w.encode_bypass(0);
  for (int i = 0; i < 6; ++i) encode_uegk(w, {c.position_prefix[i % 3], 2}, {kPositionK, 16, true}, 1);
  for (int j = 0; j < 3; ++j) encode_uegk(w, {c.triangle_prefix[j], 2}, {kTriangleK, 16, true}, d[j]);
}

void imesh_positions(BinEncoder& w, uint32_t V) {
  ImeshContexts c;
  c.init();
  w.encode_bypass(0);
  for (uint32_t v = 0; v < V; ++v)
    for (int a = 0; a < 3; ++a) encode_uegk(w, {c.position_prefix[a], 2}, {kPositionK, 16, true}, 10);
}

void skinning_k1(BinEncoder& w) {
  encode_fl(w, BinContexts::bypass(), 0, 6);
  for (int a = 0; a < 3; ++a) encode_fl(w, BinContexts::bypass(), 10, 8);
}

struct Crafted {
  const char* what;
  std::vector<uint8_t> stream;
};

std::vector<Crafted> crafted_streams() {
  std::vector<Crafted> v;
  {  // a repeated entry in the vertex order
    std::vector<uint8_t> s = header_bytes(small_header(3, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      w.encode_bypass(1);
      for (int i = 0; i < 2; ++i) encode_fl(w, BinContexts::bypass(), 1, 2);
    });
    v.push_back({"vertex order repeats an index", s});
  }
  {  // a position below 0
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_uegk(w, {c.position_prefix[0], 2}, {kPositionK, 16, true}, -1);
    });
    v.push_back({"first position -1", s});
  }
  {  // a triangle index below 0
    std::vector<uint8_t> s = header_bytes(small_header(2, 1, 0));
    raw_section(s, [](BinEncoder& w) {
      two_vertices_one_triangle(w, {-1, 0, 0});
    });
    v.push_back({"first triangle corner -1", s});
  }
  {  // an Exp-Golomb prefix of 29 ones after k = 3 (k reaches 32)
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_tu(w, {c.position_prefix[0], 2}, 16, 16);
      for (int i = 0; i < 29; ++i) w.encode_bypass(1);
    });
    v.push_back({"position delta with an EG3 prefix of 29 ones", s});
  }
  {  // a UEGk magnitude of exactly 2^31
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_tu(w, {c.position_prefix[0], 2}, 16, 16);
      encode_egk(w, (1u << 31) - 16, kPositionK);
    });
    v.push_back({"position delta of magnitude 2^31", s});
  }
  // skinning: K = 12 and K = 3 with broken neighbour lists
  auto skinning_case = [&](const char* what, uint32_t K, auto&& lists) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 1); });
    raw_section(s, [&](BinEncoder& w) { skinning_payload(w, K, 10, lists); });
    v.push_back({what, s});
  };
  skinning_case("9 neighbours with K = 12", 12, [](BinEncoder& w, SkinningContexts& c) {
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 9);
  });
  skinning_case("a cluster listing itself", 3, [](BinEncoder& w, SkinningContexts& c) {
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 1);
    encode_fl(w, BinContexts::one(c.neighbour_index), 0, 2);
  });
  skinning_case("neighbours not increasing", 3, [](BinEncoder& w, SkinningContexts& c) {
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 2);
    encode_fl(w, BinContexts::one(c.neighbour_index), 2, 2);
    encode_fl(w, BinContexts::one(c.neighbour_index), 1, 2);
  });
  // segment headers the header of the stream contradicts
  auto segment_case = [&](const char* what, uint32_t F, uint32_t n, uint32_t log2n) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, F));
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 1); });
    raw_section(s, [](BinEncoder& w) { skinning_k1(w); });
    raw_section(s, [&](BinEncoder& w) {
      encode_fl(w, BinContexts::bypass(), n - 1, 6);
      encode_fl(w, BinContexts::bypass(), log2n, 3);
    });
    v.push_back({what, s});
  };
  segment_case("log2_dct_length 7", 1, 1, 7);
  segment_case("DCT length 2 for a segment of 4 frames", 4, 4, 1);
  {  // a residual coefficient beyond 32 bits: level 128 at step 2^24 - 1 is fine, 129 is not
    const StreamHeader h = small_header(1, 0, 1, 1);
    SectionBits bits;
    std::vector<uint8_t> s = one_vertex_prefix(h, bits);
    SegmentSyntax seg;
    seg.step[2] = profile::kMaxStep;
    seg.motion_rows.resize(12);
    for (auto& a : seg.axis_rows) a.resize(1);
    seg.axis_rows[1][0].residual[0] = 129;
    append_section(write_segment_section(h, seg, bits), s);
    v.push_back({"residual level 129 at step 2^24 - 1", s});
  }
  {  // a position of 2^G, a triangle corner of V
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) {
      ImeshContexts c;
      c.init();
      w.encode_bypass(0);
      encode_uegk(w, {c.position_prefix[0], 2}, {kPositionK, 16, true}, 256);
    });
    v.push_back({"first position 2^G", s});
    std::vector<uint8_t> t = header_bytes(small_header(2, 1, 0));
    raw_section(t, [](BinEncoder& w) {
      two_vertices_one_triangle(w, {0, 2, 0});
    });
    v.push_back({"second triangle corner V", t});
  }
  skinning_case("a neighbour index K", 3, [](BinEncoder& w, SkinningContexts& c) {
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 1);
    encode_fl(w, BinContexts::one(c.neighbour_index), 3, 2);
  });
  segment_case("2 frames in a segment of 1", 1, 2, 1);
  {  // a segment whose data ends inside n_frames_minus1 / log2_dct_length (its byte count says 2)
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 1));
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 1); });
    raw_section(s, [](BinEncoder& w) { skinning_k1(w); });
    const uint8_t two[6] = {2, 0, 0, 0, 0x00, 0x00};
    s.insert(s.end(), two, two + 6);
    v.push_back({"segment of 2 bytes: its header fields cut", s});
  }
  {  // the skinning section cut inside the weight bit planes (its byte count says so)
    StreamHeader h = small_header(8, 0, 0);
    h.weight_bits = 12;
    std::vector<uint8_t> s;
    write_stream_header(h, s);
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 8); });
    std::vector<uint8_t> payload;
    CabacWriter w(payload);
    SkinningContexts c;
    c.init();
    encode_fl(w, BinContexts::bypass(), 1, 6);  // K = 2, every vertex in cluster 0
    const uint32_t zeros[8] = {};
    encode_symbol_runs(w, BinContexts::one(c.partition_symbol), BinContexts::one(c.partition_run), zeros, 8, 1);
    for (int i = 0; i < 6; ++i) encode_fl(w, BinContexts::bypass(), 10, 8);
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 1);
    encode_fl(w, BinContexts::one(c.neighbour_index), 1, 1);
    encode_uegk(w, BinContexts::one(c.neighbour_count), kNeighbourCountParams, 0);
    for (int i = 0; i < 8; ++i) w.encode_decision(c.eta, 1);
    const uint32_t weights[8] = {1000, 2000, 3000, 4000, 4096, 1, 2, 3};
    encode_bitplanes(w, BinContexts::one(c.weight), weights, 8, 13);
    w.encode_terminate(1);
    payload.resize(payload.size() - 4);
    append_section(payload, s);
    v.push_back({"skinning section cut inside the weights", s});
  }
  // levels beyond 17 bits after delta prediction, and coefficients beyond 32 bits, of both signs
  for (int sign : {1, -1}) {
    const StreamHeader h = small_header(1, 0, 1, 1);
    SectionBits bits;
    std::vector<uint8_t> s = one_vertex_prefix(h, bits);
    SegmentSyntax seg;
    seg.motion_rows.resize(12);
    for (auto& a : seg.axis_rows) a.resize(1);
    seg.motion_rows[0].residual[0] = sign * profile::kMaxAbsLevel;
    seg.motion_rows[1].p = 1, seg.motion_rows[1].f = 1, seg.motion_rows[1].residual[0] = sign;
    std::vector<uint8_t> t = s;
    append_section(write_segment_section(h, seg, bits), t);
    v.push_back({sign > 0 ? "level 2^17 after delta prediction" : "level -2^17 after delta prediction", t});
    SegmentSyntax q;
    q.step[0] = profile::kMaxStep;
    q.motion_rows.resize(12);
    for (auto& a : q.axis_rows) a.resize(1);
    q.motion_rows[0].residual[0] = sign * 129;
    append_section(write_segment_section(h, q, bits), s);
    v.push_back({sign > 0 ? "motion level 129 at step 2^24 - 1" : "motion level -129 at step 2^24 - 1", s});
  }
  {  // the I mesh byte count one short (the file goes on) and a section of one byte
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 1); });
    raw_section(s, [](BinEncoder& w) { skinning_k1(w); });
    std::vector<uint8_t> t = s;
    t[40] = static_cast<uint8_t>(t[40] - 1);
    v.push_back({"I mesh byte count one short", t});
    std::vector<uint8_t> u(s.begin(), s.begin() + 40);
    const uint8_t one[5] = {1, 0, 0, 0, 0};
    u.insert(u.end(), one, one + 5);
    v.push_back({"I mesh section of one byte", u});
  }
  // header fields below their range
  for (int field : {6, 7, 9, 12, 11}) {
    std::vector<uint8_t> s = header_bytes(small_header(1, 0, 0));
    s[static_cast<size_t>(field)] = field == 6 ? 3 : field == 11 ? 1 : 0;
    raw_section(s, [](BinEncoder& w) { imesh_positions(w, 1); });
    static const char* const names[] = {"grid_bits 3", "weight_bits 0", "segment_frames 0", "num_vertices 0",
                                        "second reserved byte 1"};
    v.push_back({names[field == 6 ? 0 : field == 7 ? 1 : field == 9 ? 2 : field == 12 ? 3 : 4], s});
  }
  return v;
}

}  // namespace

std::vector<ErrorVector> find_error_vectors(const std::vector<NamedStream>& bases) {
  std::map<std::string, ErrorVector> found;  // by check and site
  auto try_stream = [&](const std::string& base, std::vector<uint8_t> s, const std::string& mutation, bool crafted) {
    std::string site, last;
    const Status st = decode_at(s, site, last);
    if (st.ok()) return;
    // truncation is one check wherever it happens; a crafted stream is kept whatever it hits
    // (a truncation is kept once per element it interrupts: the loops that stop on it differ)
    const bool trunc = st.code == StatusCode::truncated;
    const std::string key = crafted ? "crafted: " + mutation : std::string(st.message) + "|" + site + (trunc ? "|" + last : "");
    if (found.count(key)) return;
    ErrorVector e;
    e.base = base, e.mutation = mutation, e.stream = std::move(s), e.code = st.code, e.message = st.message;
    e.name = crafted ? "crafted_" + slug(mutation) : trunc ? site + "_after_" + last : site;
    e.last_element = last;
    found.emplace(key, std::move(e));
  };
  char buf[96];
  for (const NamedStream& b : bases) {
    const size_t L = b.stream.size();
    // truncations: inside the header, inside the first byte count, at and after each section start
    std::vector<size_t> cuts = {0, 3, 39, 42, L - 1, L - 2};
    for (size_t at = 40; at + 4 <= L;) {
      cuts.push_back(at);
      cuts.push_back(at + 4);
      cuts.push_back(at + 5);
      at += 4 + (uint32_t{b.stream[at]} | uint32_t{b.stream[at + 1]} << 8 | uint32_t{b.stream[at + 2]} << 16 |
                 uint32_t{b.stream[at + 3]} << 24);
    }
    for (size_t len : cuts) {
      if (len >= L) continue;
      std::snprintf(buf, sizeof buf, "truncate to %zu bytes", len);
      try_stream(b.name, std::vector<uint8_t>(b.stream.begin(), b.stream.begin() + static_cast<std::ptrdiff_t>(len)), buf, false);
    }
    {
      std::vector<uint8_t> s = b.stream;
      s.push_back(0);
      try_stream(b.name, s, "append one zero byte", false);
    }
    static const uint8_t kXor[] = {0x80, 0x01, 0xff, 0x40, 0x10, 0x04, 0x20, 0x08, 0x02};
    for (uint8_t x : kXor)
      for (size_t pos = 0; pos < L; ++pos) {
        std::vector<uint8_t> s = b.stream;
        s[pos] ^= x;
        std::snprintf(buf, sizeof buf, "xor byte %zu with 0x%02x", pos, x);
        try_stream(b.name, std::move(s), buf, false);
      }
  }
  for (Crafted& c : crafted_streams()) try_stream("crafted", std::move(c.stream), c.what, true);
  std::vector<ErrorVector> v;
  for (auto& [key, e] : found) v.push_back(std::move(e));
  std::sort(v.begin(), v.end(), [](const ErrorVector& a, const ErrorVector& b) {
    return a.code != b.code ? a.code < b.code : a.message != b.message ? a.message < b.message : a.name < b.name;
  });
  std::map<std::string, int> used;
  for (ErrorVector& e : v) {
    e.name = std::string("err_") + status_code_name(e.code) + "_" + slug(e.message) + (e.name.empty() ? "" : "__" + slug(e.name));
    if (used[e.name]++) e.name += "_" + std::to_string(used[e.name]);  // unique folder names
  }
  return v;
}

}  // namespace famc::vectors
