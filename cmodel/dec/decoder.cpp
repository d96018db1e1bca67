#include "dec/decoder.h"

#include <memory>

#include "common/binarization.h"
#include "common/cabac_decoder.h"
#include "common/idct.h"
#include "common/quantisation.h"
#include "common/range_coder.h"
#include "dec/coder1_row_source.h"
#include "dec/coder2_row_source.h"
#include "dec/dct_array_decoder.h"
#include "dec/nary_row_source.h"
#include "dec/section_tracer.h"

namespace famc {

namespace {

using detail::SectionTracer;

// The tracer numbers contexts by their place in these structs: each must be a plain array of
// ContextModels in the order of docs/bitstream.md's index columns.
static_assert(sizeof(ContextModel) == 2, "ContextModel is (pStateIdx, valMPS)");
static_assert(sizeof(ImeshContexts) == 12 * sizeof(ContextModel), "ImeshContexts: 12 contexts");
static_assert(sizeof(SkinningContexts) == 6 * sizeof(ContextModel), "SkinningContexts: 6 contexts");
static_assert(sizeof(DctContexts) == 136 * sizeof(ContextModel), "DctContexts: 136 contexts");
static_assert(sizeof(Coder1Contexts) == 4 * sizeof(ContextModel), "Coder1Contexts: 4 contexts");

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
  std::unique_ptr<SectionTracer> tracer;  // only with an observer
};

// Where the decoder is, for the observer.
struct TraceContext {
  DecoderObserver* observer;
  SectionKind section;
  uint32_t segment;
};

// Ends a section: the terminating bin, zero alignment bits, and every byte of it consumed.
Status close_section(Section& s, ErrorId what_truncated) {
  CabacDecoder& dec = s.cabac;
  if (dec.ok()) {
    const uint64_t mark = s.tracer ? s.tracer->mark() : 0;
    const int end = dec.decode_terminate();
    if (s.tracer) s.tracer->element(SyntaxId::end_of_section, -1, -1, -1, end, mark);
    if (end != 1) dec.fail(ErrorId::terminate);
  }
  if (dec.ok()) dec.finish_segment();
  if (dec.ok() && s.bytes.position() != s.bytes.limit())
    dec.fail(ErrorId::byte_count);
  if (dec.status().code == StatusCode::truncated) return Status::of(what_truncated);
  return dec.status();
}

// Tells the observer about a section whose byte count, `size`, was read at `count_offset`.
void announce_section(const TraceContext& tc, uint64_t count_offset, uint32_t size) {
  if (!tc.observer) return;
  const SyntaxId id = tc.section == SectionKind::imesh      ? SyntaxId::imesh_section_bytes
                      : tc.section == SectionKind::skinning ? SyntaxId::skinning_section_bytes
                                                            : SyntaxId::segment_bytes;
  const int32_t i0 = tc.section == SectionKind::segment ? static_cast<int32_t>(tc.segment) : -1;
  tc.observer->on_section({tc.section, tc.segment, count_offset + 4, size});
  tc.observer->on_syntax({tc.section, tc.segment, id, {i0, -1, -1}, size, count_offset * 8});
}

Status open_section(ByteSource& src, std::unique_ptr<Section>& s, ErrorId what, const TraceContext& tc) {
  const uint64_t count_offset = src.position();
  uint32_t size = 0;
  if (!read_u32le(src, size)) return Status::of(what);
  announce_section(tc, count_offset, size);
  s = std::make_unique<Section>(src, size);
  if (tc.observer) {
    s->tracer = std::make_unique<SectionTracer>(*tc.observer, tc.section, tc.segment, count_offset + 4);
    s->tracer->attach(s->cabac);
  }
  return s->cabac.status().code == StatusCode::truncated ? Status::of(what) : s->cabac.status();
}

int64_t decode_signed_uegk(CabacDecoder& dec, ContextModel* prefix, unsigned k) {
  return decode_uegk(dec, {prefix, 2}, {k, 16, true});
}

Status decode_imesh(ByteSource& src, const StreamHeader& h, ImeshOutput& out, DecoderObserver* obs) {
  std::unique_ptr<Section> s;
  Status st = open_section(src, s, ErrorId::imesh_truncated, {obs, SectionKind::imesh, 0});
  if (!st.ok()) return st;
  CabacDecoder& dec = s->cabac;
  ImeshContexts ctx;
  ctx.init();
  SectionTracer* tr = s->tracer.get();
  if (tr) tr->add_context_set(&ctx, 12, kImeshCtxBase);
  const uint32_t V = h.num_vertices;
  // The arrays grow with the elements decoded (push_back), not from V and T: a short stream that
  // declares 2^20 vertices and 2^21 triangles costs what it holds, not 34 MiB before its data ends.
  out.coded_to_original.clear();
  out.positions.clear();
  out.triangles.clear();

  uint64_t mark = tr ? tr->mark() : 0;
  const int order_present = dec.decode_bypass();
  if (tr) tr->element(SyntaxId::vertex_order_present, -1, -1, -1, order_present, mark);
  if (order_present) {
    std::vector<uint8_t> seen(V, 0);
    const unsigned bits = index_bits(V);
    for (uint32_t c = 0; c < V && dec.ok(); ++c) {
      if (tr) mark = tr->mark();
      const uint32_t o = decode_fl(dec, BinContexts::bypass(), bits);
      if (tr) tr->element(SyntaxId::coded_to_original, static_cast<int32_t>(c), -1, -1, o, mark);
      if (o >= V || seen[o]) {
        dec.fail(ErrorId::vertex_order);
        break;
      }
      seen[o] = 1;
      out.coded_to_original.push_back(o);
    }
  }

  const int64_t grid_max = (int64_t{1} << h.grid_bits) - 1;
  int64_t prev[3] = {0, 0, 0};
  for (uint32_t c = 0; c < V && dec.ok(); ++c) {
    std::array<uint16_t, 3> position = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      if (tr) mark = tr->mark();
      const int64_t delta = decode_signed_uegk(dec, ctx.position_prefix[a], kPositionK);
      if (tr) tr->element(SyntaxId::position_delta, static_cast<int32_t>(c), a, -1, delta, mark);
      const int64_t v = prev[a] + delta;
      if (v < 0 || v > grid_max) {
        dec.fail(ErrorId::position_range);
        break;
      }
      position[a] = static_cast<uint16_t>(v);
      prev[a] = v;
    }
    out.positions.push_back(position);
  }

  int64_t prev_first = 0;
  for (uint32_t t = 0; t < h.num_triangles && dec.ok(); ++t) {
    int64_t delta[3];
    for (int j = 0; j < 3; ++j) {
      if (tr) mark = tr->mark();
      delta[j] = decode_signed_uegk(dec, ctx.triangle_prefix[j], kTriangleK);
      if (tr)
        tr->element(j == 0 ? SyntaxId::corner0_delta : j == 1 ? SyntaxId::corner1_delta : SyntaxId::corner2_delta,
                    static_cast<int32_t>(t), -1, -1, delta[j], mark);
    }
    int64_t idx[3];
    idx[0] = prev_first + delta[0];
    idx[1] = idx[0] + delta[1];
    idx[2] = idx[0] + delta[2];
    std::array<uint32_t, 3> triangle = {0, 0, 0};
    for (int j = 0; j < 3; ++j) {
      if (idx[j] < 0 || idx[j] >= V) {
        dec.fail(ErrorId::triangle_index);
        break;
      }
      triangle[j] = static_cast<uint32_t>(idx[j]);
    }
    out.triangles.push_back(triangle);
    prev_first = idx[0];
  }
  st = close_section(*s, ErrorId::imesh_truncated);
  if (st.ok() && !order_present)
    for (uint32_t c = 0; c < V; ++c) out.coded_to_original.push_back(c);
  return st;
}

// The partition: decode_symbol_runs (common/binarization.h), with each (symbol, run) pair reported.
void decode_partition(CabacDecoder& dec, SkinningContexts& ctx, uint32_t* symbols, uint32_t n, unsigned symbol_bits,
                      uint32_t max_symbol, SectionTracer& tr) {
  uint32_t i = 0;
  for (int32_t pair = 0; i < n && dec.ok(); ++pair) {
    uint64_t mark = tr.mark();
    const uint32_t sym = decode_fl(dec, BinContexts::one(ctx.partition_symbol), symbol_bits);
    tr.element(SyntaxId::partition_symbol, pair, -1, -1, sym, mark);
    mark = tr.mark();
    const int64_t run_minus1 = decode_uegk(dec, BinContexts::one(ctx.partition_run), kRunUegParams);
    tr.element(SyntaxId::partition_run_minus1, pair, -1, -1, run_minus1, mark);
    if (sym > max_symbol) {
      dec.fail(ErrorId::partition_symbol);
      break;
    }
    if (static_cast<uint64_t>(run_minus1) >= n - i) {
      dec.fail(ErrorId::partition_run);
      break;
    }
    for (int64_t r = 0; r <= run_minus1; ++r) symbols[i++] = sym;
  }
  for (; i < n; ++i) symbols[i] = 0;
}

Status decode_skinning(ByteSource& src, const StreamHeader& h, SkinningOutput& out, DecoderObserver* obs) {
  std::unique_ptr<Section> s;
  Status st = open_section(src, s, ErrorId::skinning_truncated, {obs, SectionKind::skinning, 0});
  if (!st.ok()) return st;
  CabacDecoder& dec = s->cabac;
  SkinningContexts ctx;
  ctx.init();
  SectionTracer* tr = s->tracer.get();
  if (tr) tr->add_context_set(&ctx, 6, kSkinningCtxBase);
  const uint32_t V = h.num_vertices;

  uint64_t mark = tr ? tr->mark() : 0;
  const uint32_t K = decode_fl(dec, BinContexts::bypass(), 6) + 1;
  if (tr) tr->element(SyntaxId::num_clusters_minus1, -1, -1, -1, K - 1, mark);
  out.num_clusters = K;
  const unsigned kbits = index_bits(K);
  std::vector<uint32_t> part(V, 0);
  if (K > 1) {
    if (tr)
      decode_partition(dec, ctx, part.data(), V, kbits, K - 1, *tr);
    else
      decode_symbol_runs(dec, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run),
                         part.data(), V, kbits, K - 1);
  }
  out.cluster_of_vertex.assign(part.begin(), part.end());

  out.centres.assign(K, {0, 0, 0});
  for (uint32_t k = 0; k < K && dec.ok(); ++k)
    for (int a = 0; a < 3; ++a) {
      if (tr) mark = tr->mark();
      out.centres[k][a] = static_cast<int32_t>(decode_fl(dec, BinContexts::bypass(), h.grid_bits));
      if (tr) tr->element(SyntaxId::cluster_centre, static_cast<int32_t>(k), a, -1, out.centres[k][a], mark);
    }

  out.neighbours.assign(K, {});
  if (K > 1) {
    for (uint32_t k = 0; k < K && dec.ok(); ++k) {
      if (tr) mark = tr->mark();
      const int64_t n = decode_uegk(dec, BinContexts::one(ctx.neighbour_count), kNeighbourCountParams);
      if (tr) tr->element(SyntaxId::num_neighbours, static_cast<int32_t>(k), -1, -1, n, mark);
      if (n > static_cast<int64_t>(profile::kMaxClusterNeighbours) || n >= static_cast<int64_t>(K)) {
        dec.fail(ErrorId::num_neighbours);
        break;
      }
      int64_t last = -1;
      for (int64_t i = 0; i < n; ++i) {
        if (tr) mark = tr->mark();
        const uint32_t j = decode_fl(dec, BinContexts::one(ctx.neighbour_index), kbits);
        if (tr) tr->element(SyntaxId::neighbour, static_cast<int32_t>(k), static_cast<int32_t>(i), -1, j, mark);
        if (j >= K || j == k || static_cast<int64_t>(j) <= last) {
          dec.fail(ErrorId::neighbour_index);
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
    if (tr) mark = tr->mark();
    out.eta[v] = static_cast<uint8_t>(dec.decode_decision(ctx.eta));
    if (tr) tr->element(SyntaxId::eta, static_cast<int32_t>(v), -1, -1, out.eta[v], mark);
    if (out.eta[v]) num_weights += out.neighbours[part[v]].size();
  }
  std::vector<uint32_t> weights(num_weights, 0);
  if (tr) mark = tr->mark();  // the weights are one bit-plane coded list: every one is reported at its start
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
      if (tr) tr->element(SyntaxId::neighbour_weight, static_cast<int32_t>(v), static_cast<int32_t>(i), -1, weights[w], mark);
      sum += weights[w];
    }
    if (sum > total) dec.fail(ErrorId::weight_sum);
  }
  return close_section(*s, ErrorId::skinning_truncated);
}

class SegmentDecoder {
 public:
  SegmentDecoder(const StreamHeader& h, const ImeshOutput& im, const SkinningOutput& sk, DecoderObserver* obs)
      : h_(h), im_(im), sk_(sk), obs_(obs) {}

  Status decode(ByteSource& src, uint32_t index, SegmentOutput& out) {
    if (h_.entropy_coder == EntropyCoder::nary) return decode_nary(src, index, out);
    std::unique_ptr<Section> s;
    Status st = open_section(src, s, ErrorId::segment_truncated, {obs_, SectionKind::segment, index});
    if (!st.ok()) return st;
    if (h_.entropy_coder == EntropyCoder::coder1) {
      Coder1RowSource rows(s->cabac, sk_.num_clusters * profile::kAffineParams, h_.num_vertices, s->tracer.get());
      decode_rows(rows, index, out);
    } else {
      Coder2RowSource rows(s->cabac, h_.f_shift, s->tracer.get());
      decode_rows(rows, index, out);
    }
    return close_section(*s, ErrorId::segment_truncated);
  }

 private:
  // The nary segment: the N-ary coder on exactly the section's bytes (no CABAC framing). The observer
  // sees the section and its rows, not its symbols (the range coder has no bins).
  Status decode_nary(ByteSource& src, uint32_t index, SegmentOutput& out) {
    const uint64_t count_offset = src.position();
    uint32_t size = 0;
    if (!read_u32le(src, size)) return Status::of(ErrorId::segment_truncated);
    announce_section({obs_, SectionKind::segment, index}, count_offset, size);
    SectionSource bytes(src, size);
    RangeDecoder range(bytes);
    NaryRowSource rows(range);
    decode_rows(rows, index, out);
    if (rows.ok() && bytes.position() != size)
      rows.fail(ErrorId::byte_count);
    if (rows.status().code == StatusCode::truncated) return Status::of(ErrorId::segment_truncated);
    return rows.status();
  }

  // Everything after the entropy decoding, the same for every configuration.
  void decode_rows(SegmentRowSource& rows, uint32_t index, SegmentOutput& out) {
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t first = 1 + index * h_.segment_frames;
    const uint32_t expected = h_.num_p_frames - (first - 1) < h_.segment_frames ? h_.num_p_frames - (first - 1)
                                                                                 : h_.segment_frames;
    SegmentHeaderFields fields;
    rows.read_header(fields, expected);
    if (!rows.ok()) return;
    const uint32_t n = fields.num_frames;
    const int log2n = fields.log2_dct_length;
    const uint32_t* step = fields.step;

    out.index = index;
    out.first_frame = first;
    out.num_frames = n;
    out.log2_dct_length = log2n;
    const uint32_t len = 1u << log2n;
    const IdctBasis basis(log2n);

    // Affine motion: K * 12 rows, row = param * K + cluster; D rows use step[0], b rows step[1].
    motion_.assign(size_t{n} * K, ClusterMotion{});
    int32_t levels[profile::kMaxDctLength];
    int32_t coeffs[profile::kMaxDctLength];
    int64_t samples[profile::kMaxDctLength];
    RowSideInfo info;
    for (int param = 0; param < profile::kAffineParams && rows.ok(); ++param) {
      const bool is_b = param >= 9;
      for (uint32_t k = 0; k < K && rows.ok(); ++k) {
        const uint32_t row = static_cast<uint32_t>(param) * K + k;
        rows.next_row(kArrayMotion, levels, info);
        if (!dequantise(rows, levels, len, step[is_b ? 1 : 0], coeffs)) {
          if (obs_) report_row(index, kArrayMotion, row, info, len, n, levels, nullptr, nullptr);
          break;
        }
        inverse_dct(basis, coeffs, n, is_b ? kMaxAbsB : kMaxAbsD, samples);
        if (obs_) report_row(index, kArrayMotion, row, info, len, n, levels, coeffs, samples);
        for (uint32_t t = 0; t < n; ++t) {
          ClusterMotion& m = motion_[size_t{t} * K + k];
          (is_b ? m.b[param - 9] : m.d[param]) = samples[t];
        }
      }
    }

    // Residuals: per coded vertex, rows x, y, z; then the skinned prediction and the reconstruction.
    out.positions.assign(size_t{n} * V, {0, 0, 0});
    int64_t residual[3][profile::kMaxDctLength];
    for (uint32_t v = 0; v < V && rows.ok(); ++v) {
      for (int a = 0; a < 3 && rows.ok(); ++a) {
        rows.next_row(kArrayRx + a, levels, info);
        if (!dequantise(rows, levels, len, step[2], coeffs)) {
          if (obs_) report_row(index, kArrayRx + a, v, info, len, n, levels, nullptr, nullptr);
          break;
        }
        inverse_dct(basis, coeffs, n, kMaxAbsResidualQ8, residual[a]);
        if (obs_) report_row(index, kArrayRx + a, v, info, len, n, levels, coeffs, residual[a]);
      }
      if (!rows.ok()) break;
      reconstruct_vertex(v, n, residual, out, first);
    }
  }

  static bool dequantise(SegmentRowSource& rows, const int32_t* levels, uint32_t len, uint32_t step, int32_t* coeffs) {
    if (dequantise_row(levels, len, step, coeffs)) return true;
    rows.fail(ErrorId::coefficient);
    return false;
  }

  void report_row(uint32_t segment, int32_t array, uint32_t row, const RowSideInfo& info, uint32_t len, uint32_t n,
                  const int32_t* levels, const int32_t* coeffs, const int64_t* samples) {
    obs_->on_row({segment, array, row, info.p, info.f, len, n, levels, coeffs, samples});
  }

  void reconstruct_vertex(uint32_t v, uint32_t n, const int64_t (*residual)[profile::kMaxDctLength],
                          SegmentOutput& out, uint32_t first) {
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
      if (obs_) {
        const auto& pos = out.positions[size_t{t} * V + v];
        obs_->on_vertex({out.index, v, first + t, {p[0], p[1], p[2]},
                         {residual[0][t], residual[1][t], residual[2][t]}, {pos[0], pos[1], pos[2]}});
      }
    }
  }

  const StreamHeader& h_;
  const ImeshOutput& im_;
  const SkinningOutput& sk_;
  DecoderObserver* obs_;
  std::vector<ClusterMotion> motion_;  // [t][cluster] for the current segment
};

}  // namespace

// The header's fields as syntax elements (raw bytes: the bit position is 8 x the byte offset).
void report_header(DecoderObserver& obs, const StreamHeader& h, uint64_t start) {
  const uint64_t b = start * 8;
  auto e = [&](SyntaxId id, uint32_t offset, int64_t value) {
    obs.on_syntax({SectionKind::header, 0, id, {-1, -1, -1}, value, b + 8 * offset});
  };
  obs.on_section({SectionKind::header, 0, start, kStreamHeaderBytes});
  e(SyntaxId::magic, 0, 0x434d4146);  // 'F' 'A' 'M' 'C' read as u32le
  e(SyntaxId::version, 4, h.version);
  e(SyntaxId::entropy_coder, 5, static_cast<int64_t>(h.entropy_coder));
  e(SyntaxId::grid_bits, 6, h.grid_bits);
  e(SyntaxId::weight_bits, 7, h.weight_bits);
  e(SyntaxId::f_shift, 8, h.f_shift);
  e(SyntaxId::segment_frames, 9, h.segment_frames);
  e(SyntaxId::reserved_zero_16bits, 10, 0);
  e(SyntaxId::num_vertices, 12, h.num_vertices);
  e(SyntaxId::num_triangles, 16, h.num_triangles);
  e(SyntaxId::num_p_frames, 20, h.num_p_frames);
  e(SyntaxId::bbox_min_x, 24, h.bbox_min_bits[0]);
  e(SyntaxId::bbox_min_y, 28, h.bbox_min_bits[1]);
  e(SyntaxId::bbox_min_z, 32, h.bbox_min_bits[2]);
  e(SyntaxId::grid_step, 36, h.grid_step_bits);
}

Status decode_stream(ByteSource& src, DecoderSink& sink, DecoderObserver* observer) {
  StreamHeader h;
  const uint64_t start = src.position();
  Status st = read_stream_header(src, h);
  if (!st.ok()) return st;
  if (observer) report_header(*observer, h, start);
  sink.on_header(h);
  ImeshOutput im;
  st = decode_imesh(src, h, im, observer);
  if (!st.ok()) return st;
  sink.on_imesh(im);
  SkinningOutput sk;
  st = decode_skinning(src, h, sk, observer);
  if (!st.ok()) return st;
  sink.on_skinning(sk);
  SegmentDecoder seg(h, im, sk, observer);
  SegmentOutput out;
  for (uint32_t i = 0; i < h.num_segments(); ++i) {
    st = seg.decode(src, i, out);
    if (!st.ok()) return st;
    sink.on_segment(out);
  }
  uint8_t extra;
  if (src.next_byte(extra)) return Status::of(ErrorId::trailing_bytes);
  return Status::success();
}

}  // namespace famc
