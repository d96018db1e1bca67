#include "dec/decoder.h"

#include "common/binarization.h"
#include "common/cabac_decoder.h"
#include "common/idct.h"
#include "common/range_coder.h"
#include "dec/coder1_row_source.h"
#include "dec/coder2_row_source.h"
#include "dec/nary_row_source.h"
#include "dec/row_transform.h"
#include "dec/trace.h"

namespace famc {

namespace {

using detail::NoTrace;
using detail::ParseTrace;
using detail::Trace;

// The tracer numbers contexts by their place in these structs: each must be a plain array of
// ContextModels in the order of docs/bitstream.md's index columns.
static_assert(sizeof(ContextModel) == 2, "ContextModel is (pStateIdx, valMPS)");
static_assert(sizeof(ImeshContexts) == 12 * sizeof(ContextModel), "ImeshContexts: 12 contexts");
static_assert(sizeof(SkinningContexts) == 6 * sizeof(ContextModel), "SkinningContexts: 6 contexts");
static_assert(sizeof(DctContexts) == 136 * sizeof(ContextModel), "DctContexts: 136 contexts");
static_assert(sizeof(Coder1Contexts) == 4 * sizeof(ContextModel), "Coder1Contexts: 4 contexts");

// Tells the observer about a section (before its first bin) and its byte count.
template <class T>
void announce_section(T& trace, SectionKind section, uint32_t segment, const SectionBytes& b) {
  const SyntaxId id = section == SectionKind::imesh      ? SyntaxId::imesh_section_bytes
                      : section == SectionKind::skinning ? SyntaxId::skinning_section_bytes
                                                         : SyntaxId::segment_bytes;
  const int32_t i0 = section == SectionKind::segment ? static_cast<int32_t>(segment) : -1;
  trace.section({section, segment, b.count_offset + 4, b.declared});
  trace.syntax({section, segment, id, {i0, -1, -1}, b.declared, b.count_offset * 8});
}

// A section's status as the stream reports it: running out of data is the section's own error.
Status section_status(Status st, ErrorId what_truncated) {
  return st.code == StatusCode::truncated ? Status::of(what_truncated) : st;
}

// A CABAC section being decoded: the engine on its bytes and the trace policy's hooks for it, and the
// errors it reports as the stream does (running out of data is the section's own `truncated` error).
template <class T>
class OpenSection {
 public:
  // Announces the section to the observer (before its first bin) and starts the engine.
  OpenSection(const SectionBytes& b, T& trace, SectionKind kind, uint32_t segment, ErrorId what_truncated)
      : bytes_(b), engine_(trace.engine(b.data.data(), b.data.size())), hooks_(trace, kind, segment, b.count_offset + 4, engine_),
        what_truncated_(what_truncated) {
    announce_section(trace, kind, segment, b);
  }
  typename T::Section& hooks() { return hooks_; }
  typename T::Section::Bins& bins() { return hooks_.bins(); }
  // An element with subscripts [i0][i1] decoded by `decode` (detail::element).
  template <class Decode>
  auto element(SyntaxId id, int32_t i0, int32_t i1, Decode&& decode) {
    return detail::element(hooks_, id, i0, i1, -1, decode);
  }
  // False when the first 9 bits are missing or corrupt; status() then says why.
  bool started() const { return engine_.ok(); }
  Status status() const { return section_status(engine_.status(), what_truncated_); }
  // Ends the section: the terminating bin, zero alignment bits, and every byte of it consumed.
  Status close() {
    typename T::Section::Bins& dec = hooks_.bins();
    if (dec.ok()) {
      const int end = detail::element(hooks_, SyntaxId::end_of_section, -1, -1, -1, [&] { return dec.decode_terminate(); });
      if (end != 1) dec.fail(ErrorId::terminate);
    }
    if (dec.ok()) dec.finish_segment();
    if (dec.ok() && engine_.consumed_bytes() != bytes_.declared) dec.fail(ErrorId::byte_count);
    return status();
  }

 private:
  const SectionBytes& bytes_;
  typename T::Section::Engine engine_;
  typename T::Section hooks_;
  ErrorId what_truncated_;
};

template <class Bins>
int64_t decode_signed_uegk(Bins& dec, ContextModel* prefix, unsigned k) {
  return decode_uegk(dec, {prefix, 2}, {k, 16, true});
}

template <class T>
Status decode_imesh(const SectionBytes& b, const StreamHeader& h, ImeshOutput& out, T& trace) {
  OpenSection<T> section(b, trace, SectionKind::imesh, 0, ErrorId::imesh_truncated);
  if (!section.started()) return section.status();
  typename T::Section::Bins& dec = section.bins();
  ImeshContexts ctx;
  ctx.init();
  section.hooks().add_context_set(&ctx, 12, kImeshCtxBase);
  const uint32_t V = h.num_vertices;
  // The arrays grow with the elements decoded (push_back), not from V and T: a short stream that
  // declares 2^20 vertices and 2^21 triangles costs what it holds, not 34 MiB before its data ends.
  out.coded_to_original.clear();
  out.positions.clear();
  out.triangles.clear();

  const int order_present = section.element(SyntaxId::vertex_order_present, -1, -1, [&] { return dec.decode_bypass(); });
  if (order_present) {
    std::vector<uint8_t> seen(V, 0);
    const unsigned bits = index_bits(V);
    for (uint32_t c = 0; c < V && dec.ok(); ++c) {
      const uint32_t o = section.element(SyntaxId::coded_to_original, static_cast<int32_t>(c), -1,
                                 [&] { return decode_fl(dec, BinContexts::bypass(), bits); });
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
      const int64_t delta = section.element(SyntaxId::position_delta, static_cast<int32_t>(c), a,
                                    [&] { return decode_signed_uegk(dec, ctx.position_prefix[a], kPositionK); });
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

  static constexpr SyntaxId kCornerIds[3] = {SyntaxId::corner0_delta, SyntaxId::corner1_delta, SyntaxId::corner2_delta};
  int64_t prev_first = 0;
  for (uint32_t t = 0; t < h.num_triangles && dec.ok(); ++t) {
    int64_t delta[3];
    for (int j = 0; j < 3; ++j)
      delta[j] = section.element(kCornerIds[j], static_cast<int32_t>(t), -1,
                         [&] { return decode_signed_uegk(dec, ctx.triangle_prefix[j], kTriangleK); });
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
  const Status st = section.close();
  if (st.ok() && !order_present)
    for (uint32_t c = 0; c < V; ++c) out.coded_to_original.push_back(c);
  return st;
}

template <class T>
Status decode_skinning(const SectionBytes& b, const StreamHeader& h, SkinningOutput& out, T& trace) {
  OpenSection<T> section(b, trace, SectionKind::skinning, 0, ErrorId::skinning_truncated);
  if (!section.started()) return section.status();
  typename T::Section::Bins& dec = section.bins();
  SkinningContexts ctx;
  ctx.init();
  section.hooks().add_context_set(&ctx, 6, kSkinningCtxBase);
  const uint32_t V = h.num_vertices;

  const uint32_t K =
      section.element(SyntaxId::num_clusters_minus1, -1, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 6); }) + 1;
  out.num_clusters = K;
  const unsigned kbits = index_bits(K);
  std::vector<uint32_t> part(V, 0);
  if (K > 1)  // the partition: (symbol, run) pairs, each pair's elements reported
    decode_symbol_runs(dec, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run), part.data(),
                       V, kbits, K - 1, section.hooks());
  out.cluster_of_vertex.assign(part.begin(), part.end());

  out.centres.assign(K, {0, 0, 0});
  for (uint32_t k = 0; k < K && dec.ok(); ++k)
    for (int a = 0; a < 3; ++a)
      out.centres[k][a] = static_cast<int32_t>(section.element(SyntaxId::cluster_centre, static_cast<int32_t>(k), a,
                                                       [&] { return decode_fl(dec, BinContexts::bypass(), h.grid_bits); }));

  out.neighbours.assign(K, {});
  if (K > 1) {
    for (uint32_t k = 0; k < K && dec.ok(); ++k) {
      const int64_t n = section.element(SyntaxId::num_neighbours, static_cast<int32_t>(k), -1, [&] {
        return decode_uegk(dec, BinContexts::one(ctx.neighbour_count), kNeighbourCountParams);
      });
      if (n > static_cast<int64_t>(profile::kMaxClusterNeighbours) || n >= static_cast<int64_t>(K)) {
        dec.fail(ErrorId::num_neighbours);
        break;
      }
      int64_t last = -1;
      for (int64_t i = 0; i < n; ++i) {
        const uint32_t j = section.element(SyntaxId::neighbour, static_cast<int32_t>(k), static_cast<int32_t>(i),
                                   [&] { return decode_fl(dec, BinContexts::one(ctx.neighbour_index), kbits); });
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
    out.eta[v] = static_cast<uint8_t>(
        section.element(SyntaxId::eta, static_cast<int32_t>(v), -1, [&] { return dec.decode_decision(ctx.eta); }));
    if (out.eta[v]) num_weights += out.neighbours[part[v]].size();
  }
  std::vector<uint32_t> weights(num_weights, 0);
  const uint64_t mark = section.hooks().mark();  // the weights are one bit-plane coded list: every one is reported at its start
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
      section.hooks().element(SyntaxId::neighbour_weight, static_cast<int32_t>(v), static_cast<int32_t>(i), -1, weights[w], mark);
      sum += weights[w];
    }
    if (sum > total) dec.fail(ErrorId::weight_sum);
  }
  return section.close();
}

// A segment: everything after the entropy decoding is the same for every entropy_coder.
template <class T>
class SegmentReconstruction {
 public:
  SegmentReconstruction(const StreamStart& start, SegmentDecoder::Buffers& buffers, T& trace)
      : h_(start.header), im_(start.imesh), sk_(start.skinning), motion_(buffers.motion), affine_(buffers.affine),
        trace_(trace) {}

  template <class R>
  void decode_rows(R& rows, uint32_t index, SegmentOutput& out) {
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t first = h_.segment_first_frame(index);
    SegmentHeaderFields fields;
    rows.read_header(fields, h_.segment_num_frames(index));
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
    RowTransform motion_transform(basis);
    RowTransform residual_transform[3] = {RowTransform(basis), RowTransform(basis), RowTransform(basis)};

    // Affine motion: K * 12 rows, row = param * K + cluster; D rows use step[0], b rows step[1].
    motion_.assign(size_t{n} * K, ClusterMotion{});
    int32_t levels[profile::kMaxDctLength];
    int64_t samples[profile::kMaxDctLength];
    RowSideInfo info;
    for (int param = 0; param < profile::kAffineParams && rows.ok(); ++param) {
      const bool is_b = param >= 9;
      for (uint32_t k = 0; k < K && rows.ok(); ++k) {
        const uint32_t row = static_cast<uint32_t>(param) * K + k;
        rows.next_row(kArrayMotion, levels, info);
        const int32_t* coeffs = motion_transform.dequantise(levels, step[is_b ? 1 : 0]);
        if (!coeffs) {
          rows.fail(ErrorId::coefficient);
          trace_.row({index, kArrayMotion, row, info.p, info.f, len, n, levels, nullptr, nullptr});
          break;
        }
        if constexpr (T::kReconstructs) {
          motion_transform.transform(info.p, n, is_b ? kMaxAbsB : kMaxAbsD, samples);
          trace_.row({index, kArrayMotion, row, info.p, info.f, len, n, levels, coeffs, samples});
          set_motion_row(row, K, samples, n, motion_.data());
        }
      }
    }
    if constexpr (T::kReconstructs) {
      affine_.resize(motion_.size());
      for (size_t i = 0; i < motion_.size(); ++i) affine_[i] = cluster_affine(motion_[i], sk_.centres[i % K].data());
    }

    // Residuals: per coded vertex, rows x, y, z; then the skinned prediction and the reconstruction.
    if constexpr (T::kReconstructs) out.positions.assign(size_t{n} * V, {0, 0, 0});
    else out.positions.clear();
    int64_t residual[3][profile::kMaxDctLength];
    for (uint32_t v = 0; v < V && rows.ok(); ++v) {
      for (int a = 0; a < 3 && rows.ok(); ++a) {
        rows.next_row(kArrayRx + a, levels, info);
        const int32_t* coeffs = residual_transform[a].dequantise(levels, step[2]);
        if (!coeffs) {
          rows.fail(ErrorId::coefficient);
          trace_.row({index, kArrayRx + a, v, info.p, info.f, len, n, levels, nullptr, nullptr});
          break;
        }
        if constexpr (T::kReconstructs) {
          residual_transform[a].transform(info.p, n, kMaxAbsResidualQ8, residual[a]);
          trace_.row({index, kArrayRx + a, v, info.p, info.f, len, n, levels, coeffs, residual[a]});
        }
      }
      if (!rows.ok()) break;
      if constexpr (T::kReconstructs) reconstruct_vertex(v, n, residual, out, first);
    }
  }

 private:
  void reconstruct_vertex(uint32_t v, uint32_t n, const int64_t (*residual)[profile::kMaxDctLength],
                          SegmentOutput& out, uint32_t first) {
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t own = sk_.cluster_of_vertex[v];
    const int32_t x0[3] = {im_.positions[v][0], im_.positions[v][1], im_.positions[v][2]};
    const VertexSkin skin = vertex_skin(own, sk_.eta[v], sk_.neighbours[own], sk_.neighbour_weights[v], h_.weight_bits);
    for (uint32_t t = 0; t < n; ++t) {
      int64_t p[3];
      skinned_predict_q24(x0, skin, &affine_[size_t{t} * K], h_.weight_bits, p);
      std::array<uint16_t, 3>& pos = out.positions[size_t{t} * V + v];
      for (int a = 0; a < 3; ++a)
        pos[a] = static_cast<uint16_t>(reconstruct_coordinate(p[a], residual[a][t], h_.grid_bits));
      trace_.vertex({out.index, v, first + t, {p[0], p[1], p[2]}, {residual[0][t], residual[1][t], residual[2][t]},
                     {pos[0], pos[1], pos[2]}});
    }
  }

  const StreamHeader& h_;
  const ImeshOutput& im_;
  const SkinningOutput& sk_;
  std::vector<ClusterMotion>& motion_;
  std::vector<ClusterAffine>& affine_;
  T& trace_;
};

// A nary segment: the N-ary coder on exactly the section's bytes (no CABAC framing). The observer sees
// the section and its rows, not its symbols (the range coder has no bins).
template <class T>
Status decode_nary_segment(SegmentReconstruction<T>& recon, T& trace, const SectionBytes& b, uint32_t index,
                           SegmentOutput& out) {
  announce_section(trace, SectionKind::segment, index, b);
  MemoryByteSource bytes(b.data.data(), b.data.size());
  RangeDecoder range(bytes);
  NaryRowSource rows(range);
  recon.decode_rows(rows, index, out);
  if (rows.ok() && bytes.position() != b.declared) rows.fail(ErrorId::byte_count);
  return section_status(rows.status(), ErrorId::segment_truncated);
}

template <class T>
Status decode_segment(const StreamStart& start, SegmentDecoder::Buffers& buffers, const SectionBytes& b,
                      uint32_t index, SegmentOutput& out, T& trace) {
  const StreamHeader& h = start.header;
  SegmentReconstruction<T> recon(start, buffers, trace);
  if (h.entropy_coder == EntropyCoder::nary) return decode_nary_segment(recon, trace, b, index, out);
  OpenSection<T> section(b, trace, SectionKind::segment, index, ErrorId::segment_truncated);
  if (!section.started()) return section.status();
  auto decode_rows = [&](auto&& rows) { recon.decode_rows(rows, index, out); };
  using S = typename T::Section;
  if (h.entropy_coder == EntropyCoder::coder1)
    decode_rows(Coder1RowSource<S>(section.hooks(), start.skinning.num_clusters * profile::kAffineParams, h.num_vertices));
  else
    decode_rows(Coder2RowSource<S>(section.hooks(), h.f_shift));
  return section.close();
}

// The header's fields as syntax elements (raw bytes: the bit position is 8 x the byte offset).
template <class T>
void report_header(T& trace, const StreamHeader& h, uint64_t start) {
  const uint64_t b = start * 8;
  auto e = [&](SyntaxId id, uint32_t offset, int64_t value) {
    trace.syntax({SectionKind::header, 0, id, {-1, -1, -1}, value, b + 8 * offset});
  };
  trace.section({SectionKind::header, 0, start, kStreamHeaderBytes});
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

// The only place where the observer is looked at: it picks the instantiation `decode` runs with.
template <class Decode>
Status with_trace(DecoderObserver* observer, Decode&& decode) {
  if (BinLog* log = observer ? observer->bin_log() : nullptr) {
    ParseTrace trace{*observer, *log};
    return decode(trace);
  }
  if (observer) {
    Trace trace{*observer};
    return decode(trace);
  }
  NoTrace trace;
  return decode(trace);
}

}  // namespace

bool read_section(ByteSource& src, SectionBytes& section) {
  section.count_offset = src.position();
  section.data.clear();
  if (!read_u32le(src, section.declared)) return false;
  uint8_t byte;
  while (section.data.size() < section.declared && src.next_byte(byte)) section.data.push_back(byte);
  return true;
}

Status decode_stream_header(ByteSource& src, StreamHeader& header, DecoderObserver* observer) {
  const uint64_t begin = src.position();
  const Status st = read_stream_header(src, header);
  if (!st.ok()) return st;
  return with_trace(observer, [&](auto& trace) {
    report_header(trace, header, begin);
    return Status::success();
  });
}

Status decode_imesh_section(const SectionBytes& section, const StreamHeader& header, ImeshOutput& out,
                            DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) { return decode_imesh(section, header, out, trace); });
}

Status decode_skinning_section(const SectionBytes& section, const StreamHeader& header, SkinningOutput& out,
                               DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) { return decode_skinning(section, header, out, trace); });
}

Status decode_stream_start(ByteSource& src, DecoderSink& sink, StreamStart& start, DecoderObserver* observer) {
  Status st = decode_stream_header(src, start.header, observer);
  if (!st.ok()) return st;
  sink.on_header(start.header);
  SectionBytes b;
  if (!read_section(src, b)) return Status::of(ErrorId::imesh_truncated);
  st = decode_imesh_section(b, start.header, start.imesh, observer);
  if (!st.ok()) return st;
  sink.on_imesh(start.imesh);
  if (!read_section(src, b)) return Status::of(ErrorId::skinning_truncated);
  st = decode_skinning_section(b, start.header, start.skinning, observer);
  if (!st.ok()) return st;
  sink.on_skinning(start.skinning);
  return st;
}

Status SegmentDecoder::decode(const SectionBytes& section, uint32_t index, SegmentOutput& out, DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) { return decode_segment(start_, buffers_, section, index, out, trace); });
}
Status check_stream_end(ByteSource& src) {
  uint8_t extra;
  if (src.next_byte(extra)) return Status::of(ErrorId::trailing_bytes);
  return Status::success();
}

Status decode_stream(ByteSource& src, DecoderSink& sink, DecoderObserver* observer) {
  StreamStart start;
  Status st = decode_stream_start(src, sink, start, observer);
  if (!st.ok()) return st;
  SegmentDecoder segments(start);
  SectionBytes bytes;
  SegmentOutput out;
  for (uint32_t i = 0; i < start.header.num_segments(); ++i) {
    if (!read_section(src, bytes)) return Status::of(ErrorId::segment_truncated);
    st = segments.decode(bytes, i, out, observer);
    if (!st.ok()) return st;
    sink.on_segment(out);
  }
  return check_stream_end(src);
}

}  // namespace famc
