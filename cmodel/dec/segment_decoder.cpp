#include "dec/segment_decoder.h"

#include <type_traits>

#include "common/idct.h"
#include "common/quantisation.h"
#include "common/range_coder.h"
#include "dec/coder1_row_source.h"
#include "dec/coder2_row_source.h"
#include "dec/nary_row_source.h"
#include "dec/recon_kernel.h"
#include "dec/row_transform.h"
#include "dec/section_framer.h"
#include "dec/trace.h"

namespace famc::detail {

namespace {

// A segment: everything after the entropy decoding is the same for every entropy_coder.
template <class T>
class SegmentReconstruction {
 public:
  SegmentReconstruction(const StreamStart& start, SegmentDecoder::Buffers& buffers, T& trace)
      : h_(start.header), im_(start.imesh), sk_(start.skinning), motion_(buffers.motion), affine_(buffers.affine),
        tracks_(buffers.tracks), trace_(trace) {}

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
    // The plain decode runs the kernels selected (dec/recon_kernel.h); an observed one, or the reference
    // selection, the code below alone (asked in every decode, so that with the reference selected the
    // plain and the observed decode make the same calls: tests/dec/test_one_path.cpp).
    const ReconKernels* selected = selected_fast_recon_kernels();
    const ReconKernels* fast = std::is_same_v<T, NoTrace> ? selected : nullptr;
    if constexpr (T::kReconstructs) {
      affine_.resize(motion_.size());
      for (size_t i = 0; i < motion_.size(); ++i) affine_[i] = cluster_affine(motion_[i], sk_.centres[i % K].data());
      if (fast) fast->prepare(affine_.data(), K, n, tracks_);
    }

    // Residuals: per coded vertex, rows x, y, z; then the skinned prediction and the reconstruction.
    // Every position is written before the segment is delivered: the fast path does not clear a
    // buffer it reuses.
    if constexpr (T::kReconstructs) {
      if (fast) out.positions.resize(size_t{n} * V);
      else out.positions.assign(size_t{n} * V, {0, 0, 0});
    } else {
      out.positions.clear();
    }
    int64_t residual[3][profile::kMaxDctLength];
    int32_t fast_coeffs[profile::kMaxDctLength];
    for (uint32_t v = 0; v < V && rows.ok(); ++v) {
      for (int a = 0; a < 3 && rows.ok(); ++a) {
        rows.next_row(kArrayRx + a, levels, info);
        const int32_t* coeffs = !fast ? residual_transform[a].dequantise(levels, step[2])
                                : dequantise_row(levels, len, step[2], fast_coeffs) ? fast_coeffs
                                                                                     : nullptr;
        if (!coeffs) {
          rows.fail(ErrorId::coefficient);
          trace_.row({index, kArrayRx + a, v, info.p, info.f, len, n, levels, nullptr, nullptr});
          break;
        }
        if constexpr (T::kReconstructs) {
          if (fast) fast->inverse_dct(basis, coeffs, n, kMaxAbsResidualQ8, residual[a]);
          else residual_transform[a].transform(info.p, n, kMaxAbsResidualQ8, residual[a]);
          trace_.row({index, kArrayRx + a, v, info.p, info.f, len, n, levels, coeffs, residual[a]});
        }
      }
      if (!rows.ok()) break;
      if constexpr (T::kReconstructs) reconstruct_vertex(v, n, residual, out, first, fast);
    }
  }

 private:
  void reconstruct_vertex(uint32_t v, uint32_t n, const int64_t (*residual)[profile::kMaxDctLength],
                          SegmentOutput& out, uint32_t first, const ReconKernels* fast) {
    const uint32_t V = h_.num_vertices, K = sk_.num_clusters;
    const uint32_t own = sk_.cluster_of_vertex[v];
    const int32_t x0[3] = {im_.positions[v][0], im_.positions[v][1], im_.positions[v][2]};
    const VertexSkin skin = vertex_skin(own, sk_.eta[v], sk_.neighbours[own], sk_.neighbour_weights[v], h_.weight_bits);
    const VertexRecon r{x0, &skin, affine_.data(), &tracks_, K, n, h_.weight_bits, h_.grid_bits, residual,
                        &out.positions[v], V};
    if (fast) {
      fast->reconstruct_vertex(r);
      return;
    }
    reconstruct_vertex_c(r, [&](uint32_t t, const int64_t* p, const std::array<uint16_t, 3>& pos) {
      trace_.vertex({out.index, v, first + t, {p[0], p[1], p[2]}, {residual[0][t], residual[1][t], residual[2][t]},
                     {pos[0], pos[1], pos[2]}});
    });
  }

  const StreamHeader& h_;
  const ImeshOutput& im_;
  const SkinningOutput& sk_;
  std::vector<ClusterMotion>& motion_;
  std::vector<ClusterAffine>& affine_;
  ClusterTracks& tracks_;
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

}  // namespace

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

template Status decode_segment(const StreamStart&, SegmentDecoder::Buffers&, const SectionBytes&, uint32_t, SegmentOutput&,
                               NoTrace&);
template Status decode_segment(const StreamStart&, SegmentDecoder::Buffers&, const SectionBytes&, uint32_t, SegmentOutput&,
                               Trace&);
template Status decode_segment(const StreamStart&, SegmentDecoder::Buffers&, const SectionBytes&, uint32_t, SegmentOutput&,
                               ParseTrace&);

}  // namespace famc::detail
