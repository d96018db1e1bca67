#include "dec/decoder.h"

#include <memory>

#include "common/binarization.h"
#include "common/cabac_decoder.h"
#include "common/idct.h"
#include "common/quantisation.h"
#include "dec/dct_array_decoder.h"

namespace famc {
namespace {

// Serves at most `limit` bytes of the underlying source: one section.
class SectionSource final : public ByteSource {
 public:
  SectionSource(ByteSource& src, uint32_t limit) : src_(src), limit_(limit) {}
  bool next_byte(uint8_t& b) override {
    if (pos_ >= limit_ || !src_.next_byte(b)) return false;
    ++pos_;
    return true;
  }
  uint64_t position() const override { return pos_; }
  uint32_t limit() const { return limit_; }

 private:
  ByteSource& src_;
  uint32_t limit_;
  uint32_t pos_ = 0;
};

// Opens a section: its byte count, then a CABAC engine on exactly those bytes.
struct Section {
  explicit Section(ByteSource& src, uint32_t size) : bytes(src, size), cabac(bytes) {}
  SectionSource bytes;
  CabacDecoder cabac;
};

// Ends a section: the terminating bin, zero alignment bits, and every byte of it consumed.
Status close_section(Section& s, const char* what_truncated) {
  CabacDecoder& dec = s.cabac;
  if (dec.ok() && dec.decode_terminate() != 1) dec.fail(StatusCode::corrupt, "section does not end where its terminating bin should be");
  if (dec.ok()) dec.finish_segment();
  if (dec.ok() && s.bytes.position() != s.bytes.limit())
    dec.fail(StatusCode::corrupt, "section byte count does not match its coded data");
  if (dec.status().code == StatusCode::truncated) return {StatusCode::truncated, what_truncated};
  return dec.status();
}

Status open_section(ByteSource& src, std::unique_ptr<Section>& s, const char* what) {
  uint32_t size = 0;
  if (!read_u32le(src, size)) return {StatusCode::truncated, what};
  s = std::make_unique<Section>(src, size);
  return s->cabac.status().code == StatusCode::truncated ? Status{StatusCode::truncated, what} : s->cabac.status();
}

int64_t decode_signed_uegk(CabacDecoder& dec, ContextModel* prefix, unsigned k) {
  return decode_uegk(dec, {prefix, 2}, {k, 16, true});
}

Status decode_imesh(ByteSource& src, const StreamHeader& h, ImeshOutput& out) {
  std::unique_ptr<Section> s;
  Status st = open_section(src, s, "I mesh section truncated");
  if (!st.ok()) return st;
  CabacDecoder& dec = s->cabac;
  ImeshContexts ctx;
  ctx.init();
  const uint32_t V = h.num_vertices;

  out.coded_to_original.resize(V);
  if (dec.decode_bypass()) {
    std::vector<uint8_t> seen(V, 0);
    const unsigned bits = index_bits(V);
    for (uint32_t c = 0; c < V && dec.ok(); ++c) {
      const uint32_t o = decode_fl(dec, BinContexts::bypass(), bits);
      if (o >= V || seen[o]) {
        dec.fail(StatusCode::corrupt, "vertex order is not a permutation");
        break;
      }
      seen[o] = 1;
      out.coded_to_original[c] = o;
    }
  } else {
    for (uint32_t c = 0; c < V; ++c) out.coded_to_original[c] = c;
  }

  out.positions.assign(V, {0, 0, 0});
  const int64_t grid_max = (int64_t{1} << h.grid_bits) - 1;
  int64_t prev[3] = {0, 0, 0};
  for (uint32_t c = 0; c < V && dec.ok(); ++c) {
    for (int a = 0; a < 3; ++a) {
      const int64_t v = prev[a] + decode_signed_uegk(dec, ctx.position_prefix[a], kPositionK);
      if (v < 0 || v > grid_max) {
        dec.fail(StatusCode::corrupt, "I mesh position outside the grid");
        break;
      }
      out.positions[c][a] = static_cast<uint16_t>(v);
      prev[a] = v;
    }
  }

  out.triangles.assign(h.num_triangles, {0, 0, 0});
  int64_t prev_first = 0;
  for (uint32_t t = 0; t < h.num_triangles && dec.ok(); ++t) {
    int64_t idx[3];
    idx[0] = prev_first + decode_signed_uegk(dec, ctx.triangle_prefix[0], kTriangleK);
    idx[1] = idx[0] + decode_signed_uegk(dec, ctx.triangle_prefix[1], kTriangleK);
    idx[2] = idx[0] + decode_signed_uegk(dec, ctx.triangle_prefix[2], kTriangleK);
    for (int j = 0; j < 3; ++j) {
      if (idx[j] < 0 || idx[j] >= V) {
        dec.fail(StatusCode::corrupt, "triangle references a vertex that does not exist");
        break;
      }
      out.triangles[t][j] = static_cast<uint32_t>(idx[j]);
    }
    prev_first = idx[0];
  }
  return close_section(*s, "I mesh section truncated");
}

Status decode_skinning(ByteSource& src, const StreamHeader& h, SkinningOutput& out) {
  std::unique_ptr<Section> s;
  Status st = open_section(src, s, "skinning section truncated");
  if (!st.ok()) return st;
  CabacDecoder& dec = s->cabac;
  SkinningContexts ctx;
  ctx.init();
  const uint32_t V = h.num_vertices;

  const uint32_t K = decode_fl(dec, BinContexts::bypass(), 6) + 1;
  out.num_clusters = K;
  const unsigned kbits = index_bits(K);
  std::vector<uint32_t> part(V, 0);
  if (K > 1)
    decode_symbol_runs(dec, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run),
                       part.data(), V, kbits, K - 1);
  out.cluster_of_vertex.assign(part.begin(), part.end());

  out.centres.assign(K, {0, 0, 0});
  for (uint32_t k = 0; k < K && dec.ok(); ++k)
    for (int a = 0; a < 3; ++a)
      out.centres[k][a] = static_cast<int32_t>(decode_fl(dec, BinContexts::bypass(), h.grid_bits));

  out.neighbours.assign(K, {});
  if (K > 1) {
    for (uint32_t k = 0; k < K && dec.ok(); ++k) {
      const int64_t n = decode_uegk(dec, BinContexts::one(ctx.neighbour_count), {0, 8, false});
      if (n > static_cast<int64_t>(profile::kMaxClusterNeighbours) || n >= static_cast<int64_t>(K)) {
        dec.fail(StatusCode::corrupt, "too many adjacent clusters");
        break;
      }
      int64_t last = -1;
      for (int64_t i = 0; i < n; ++i) {
        const uint32_t j = decode_fl(dec, BinContexts::one(ctx.neighbour_index), kbits);
        if (j >= K || j == k || static_cast<int64_t>(j) <= last) {
          dec.fail(StatusCode::corrupt, "adjacent cluster list not increasing, out of range or self");
          break;
        }
        out.neighbours[k].push_back(static_cast<uint8_t>(j));
        last = j;
      }
    }
  }

  out.eta.assign(V, 0);
  out.neighbour_weights.assign(V, {});
  uint64_t num_weights = 0;
  for (uint32_t v = 0; v < V && dec.ok(); ++v) {
    if (out.neighbours[part[v]].empty()) continue;
    out.eta[v] = static_cast<uint8_t>(dec.decode_decision(ctx.eta));
    if (out.eta[v]) num_weights += out.neighbours[part[v]].size();
  }
  std::vector<uint32_t> weights(num_weights, 0);
  if (dec.ok() && num_weights > 0)
    decode_bitplanes(dec, BinContexts::one(ctx.weight), weights.data(), weights.size(),
                     static_cast<unsigned>(h.weight_bits) + 1);
  const uint32_t total = 1u << h.weight_bits;
  size_t w = 0;
  for (uint32_t v = 0; v < V && dec.ok(); ++v) {
    if (!out.eta[v]) continue;
    uint32_t sum = 0;
    for (size_t i = 0; i < out.neighbours[part[v]].size(); ++i, ++w) {
      out.neighbour_weights[v].push_back(static_cast<uint16_t>(weights[w]));
      sum += weights[w];
    }
    if (sum > total) dec.fail(StatusCode::corrupt, "skinning weights of a vertex sum above 2^Qw");
  }
  return close_section(*s, "skinning section truncated");
}

class SegmentDecoder {
 public:
  SegmentDecoder(const StreamHeader& h, const ImeshOutput& im, const SkinningOutput& sk)
      : h_(h), im_(im), sk_(sk) {}

  Status decode(ByteSource& src, uint32_t index, SegmentOutput& out) {
    std::unique_ptr<Section> s;
    Status st = open_section(src, s, "segment truncated");
    if (!st.ok()) return st;
    CabacDecoder& dec = s->cabac;
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t first = 1 + index * h_.segment_frames;
    const uint32_t expected = h_.num_p_frames - (first - 1) < h_.segment_frames ? h_.num_p_frames - (first - 1)
                                                                                 : h_.segment_frames;
    const uint32_t n = decode_fl(dec, BinContexts::bypass(), 6) + 1;
    const int log2n = static_cast<int>(decode_fl(dec, BinContexts::bypass(), 3));
    if (dec.ok() && (n != expected || log2n > profile::kMaxLog2DctLength || (1u << log2n) < n))
      dec.fail(StatusCode::corrupt, "segment frame count or DCT length inconsistent with the header");
    uint32_t step[3];
    for (uint32_t& q : step) {
      q = decode_fl(dec, BinContexts::bypass(), 24);
      if (dec.ok() && q == 0) dec.fail(StatusCode::corrupt, "dequantisation step of zero");
    }
    LevelCoding coding[4];
    for (LevelCoding& c : coding) {
      c.k = static_cast<uint8_t>(decode_fl(dec, BinContexts::bypass(), 3) + 1);
      c.two_prefix_ctx = dec.decode_bypass();
    }
    if (!dec.ok()) return close_section(*s, "segment truncated");

    out.index = index;
    out.first_frame = first;
    out.num_frames = n;
    out.log2_dct_length = log2n;
    const uint32_t len = 1u << log2n;
    const IdctBasis basis(log2n);

    // Affine motion: K * 12 rows, row = param * K + cluster; D rows use step[0], b rows step[1].
    DctContexts motion_ctx;
    motion_ctx.init();
    motion_.assign(size_t{n} * K, ClusterMotion{});
    DctArrayDecoder motion_array(log2n, h_.f_shift, coding[0]);
    int32_t levels[profile::kMaxDctLength];
    int32_t coeffs[profile::kMaxDctLength];
    int64_t samples[profile::kMaxDctLength];
    for (int param = 0; param < profile::kAffineParams && dec.ok(); ++param) {
      const bool is_b = param >= 9;
      for (uint32_t k = 0; k < K && dec.ok(); ++k) {
        motion_array.decode_row(dec, motion_ctx, levels);
        if (!dequantise(dec, levels, len, step[is_b ? 1 : 0], coeffs)) break;
        inverse_dct(basis, coeffs, n, is_b ? kMaxAbsB : kMaxAbsD, samples);
        for (uint32_t t = 0; t < n; ++t) {
          ClusterMotion& m = motion_[size_t{t} * K + k];
          (is_b ? m.b[param - 9] : m.d[param]) = samples[t];
        }
      }
    }

    // Residuals: per coded vertex, rows x, y, z; then the skinned prediction and the reconstruction.
    DctContexts residual_ctx;
    residual_ctx.init();
    DctArrayDecoder axis_array[3] = {{log2n, h_.f_shift, coding[1]},
                                     {log2n, h_.f_shift, coding[2]},
                                     {log2n, h_.f_shift, coding[3]}};
    out.positions.assign(size_t{n} * V, {0, 0, 0});
    int64_t residual[3][profile::kMaxDctLength];
    for (uint32_t v = 0; v < V && dec.ok(); ++v) {
      for (int a = 0; a < 3 && dec.ok(); ++a) {
        axis_array[a].decode_row(dec, residual_ctx, levels);
        if (!dequantise(dec, levels, len, step[2], coeffs)) break;
        inverse_dct(basis, coeffs, n, kMaxAbsResidualQ8, residual[a]);
      }
      if (!dec.ok()) break;
      reconstruct_vertex(v, n, residual, out);
    }
    return close_section(*s, "segment truncated");
  }

 private:
  static bool dequantise(CabacDecoder& dec, const int32_t* levels, uint32_t len, uint32_t step, int32_t* coeffs) {
    if (dequantise_row(levels, len, step, coeffs)) return true;
    dec.fail(StatusCode::profile_violation, "dequantised coefficient exceeds 32 bits");
    return false;
  }

  void reconstruct_vertex(uint32_t v, uint32_t n, const int64_t (*residual)[profile::kMaxDctLength],
                          SegmentOutput& out) {
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t own = sk_.cluster_of_vertex[v];
    const int32_t x0[3] = {im_.positions[v][0], im_.positions[v][1], im_.positions[v][2]};
    // Clusters and weights of this vertex: its own cluster first, then the neighbours of it.
    uint32_t clusters[1 + profile::kMaxClusterNeighbours];
    uint32_t weights[1 + profile::kMaxClusterNeighbours];
    uint32_t count = 1;
    clusters[0] = own;
    weights[0] = 1u << h_.weight_bits;
    if (sk_.eta[v]) {
      const auto& nb = sk_.neighbours[own];
      for (size_t i = 0; i < nb.size(); ++i) {
        clusters[count] = nb[i];
        weights[count] = sk_.neighbour_weights[v][i];
        weights[0] -= weights[count];
        ++count;
      }
    }
    const int32_t* centres[1 + profile::kMaxClusterNeighbours];
    for (uint32_t j = 0; j < count; ++j) centres[j] = sk_.centres[clusters[j]].data();
    const ClusterMotion* motions[1 + profile::kMaxClusterNeighbours];
    for (uint32_t t = 0; t < n; ++t) {
      for (uint32_t j = 0; j < count; ++j) motions[j] = &motion_[size_t{t} * K + clusters[j]];
      int64_t p[3];
      skinned_predict_q24(x0, centres, motions, weights, count, h_.weight_bits, p);
      for (int a = 0; a < 3; ++a)
        out.positions[size_t{t} * V + v][a] =
            static_cast<uint16_t>(reconstruct_coordinate(p[a], residual[a][t], h_.grid_bits));
    }
  }

  const StreamHeader& h_;
  const ImeshOutput& im_;
  const SkinningOutput& sk_;
  std::vector<ClusterMotion> motion_;  // [t][cluster] for the current segment
};

}  // namespace

Status decode_stream(ByteSource& src, DecoderSink& sink) {
  StreamHeader h;
  Status st = read_stream_header(src, h);
  if (!st.ok()) return st;
  sink.on_header(h);
  ImeshOutput im;
  st = decode_imesh(src, h, im);
  if (!st.ok()) return st;
  sink.on_imesh(im);
  SkinningOutput sk;
  st = decode_skinning(src, h, sk);
  if (!st.ok()) return st;
  sink.on_skinning(sk);
  SegmentDecoder seg(h, im, sk);
  SegmentOutput out;
  for (uint32_t i = 0; i < h.num_segments(); ++i) {
    st = seg.decode(src, i, out);
    if (!st.ok()) return st;
    sink.on_segment(out);
  }
  uint8_t extra;
  if (src.next_byte(extra)) return {StatusCode::corrupt, "bytes after the last segment"};
  return Status::success();
}

}  // namespace famc
