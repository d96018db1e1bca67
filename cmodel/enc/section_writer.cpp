#include "enc/section_writer.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "common/binarization.h"
#include "common/range_coder.h"

namespace famc {
namespace {

void encode_signed_uegk(BinEncoder& enc, ContextModel* prefix, unsigned k, int64_t v) {
  encode_uegk(enc, {prefix, 2}, {k, 16, true}, v);
}

void add_bins(SectionBits& bits, const BinEncoder& w) {
  bits.bins.regular += w.bin_counts().regular;
  bits.bins.bypass += w.bin_counts().bypass;
  bits.bins.terminate += w.bin_counts().terminate;
}

}  // namespace

void append_section(const std::vector<uint8_t>& payload, std::vector<uint8_t>& stream) {
  if (payload.size() > UINT32_MAX) throw std::invalid_argument("a section exceeds 4 GiB: use shorter segments");
  write_u32le(static_cast<uint32_t>(payload.size()), stream);
  stream.insert(stream.end(), payload.begin(), payload.end());
}

std::vector<uint8_t> write_imesh_section(const StreamHeader& h, const ImeshSyntax& s, SectionBits& bits) {
  std::vector<uint8_t> out;
  CabacWriter w(out);
  ImeshContexts ctx;
  ctx.init();
  w.encode_bypass(s.vertex_order_present);
  if (s.vertex_order_present)
    for (uint32_t o : s.coded_to_original) encode_fl(w, BinContexts::bypass(), o, index_bits(h.num_vertices));
  int64_t prev[3] = {0, 0, 0};
  for (const auto& p : s.positions)
    for (int a = 0; a < 3; ++a) {
      encode_signed_uegk(w, ctx.position_prefix[a], kPositionK, p[a] - prev[a]);
      prev[a] = p[a];
    }
  int64_t prev_first = 0;
  for (const auto& t : s.triangles) {
    encode_signed_uegk(w, ctx.triangle_prefix[0], kTriangleK, int64_t{t[0]} - prev_first);
    encode_signed_uegk(w, ctx.triangle_prefix[1], kTriangleK, int64_t{t[1]} - t[0]);
    encode_signed_uegk(w, ctx.triangle_prefix[2], kTriangleK, int64_t{t[2]} - t[0]);
    prev_first = t[0];
  }
  w.encode_terminate(1);
  add_bins(bits, w);
  return out;
}

std::vector<uint8_t> write_skinning_section(const StreamHeader& h, const SkinningSyntax& s, SectionBits& bits) {
  std::vector<uint8_t> out;
  CabacWriter w(out);
  SkinningContexts ctx;
  ctx.init();
  const uint32_t V = h.num_vertices, K = s.num_clusters;
  encode_fl(w, BinContexts::bypass(), K - 1, 6);
  const unsigned kbits = index_bits(K);
  if (K > 1 && !s.explicit_partition.empty()) {
    for (const auto& [sym, run] : s.explicit_partition) {
      encode_fl(w, BinContexts::one(ctx.partition_symbol), sym, kbits);
      encode_uegk(w, BinContexts::one(ctx.partition_run), kRunUegParams, int64_t{run} - 1);
    }
  } else if (K > 1) {
    encode_symbol_runs(w, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run),
                       s.cluster_of_vertex.data(), V, kbits);
  }
  for (const auto& c : s.centres)
    for (int a = 0; a < 3; ++a) encode_fl(w, BinContexts::bypass(), static_cast<uint32_t>(c[a]), h.grid_bits);
  if (K > 1) {
    for (const auto& nb : s.neighbours) {
      encode_uegk(w, BinContexts::one(ctx.neighbour_count), kNeighbourCountParams, static_cast<int64_t>(nb.size()));
      for (uint32_t j : nb) encode_fl(w, BinContexts::one(ctx.neighbour_index), j, kbits);
    }
  }
  std::vector<uint32_t> all_weights;
  for (uint32_t v = 0; v < V; ++v) {
    if (s.neighbours[s.cluster_of_vertex[v]].empty()) continue;
    w.encode_decision(ctx.eta, s.eta[v]);
    if (s.eta[v]) all_weights.insert(all_weights.end(), s.weights[v].begin(), s.weights[v].end());
  }
  if (!all_weights.empty())
    encode_bitplanes(w, BinContexts::one(ctx.weight), all_weights.data(), all_weights.size(),
                     static_cast<unsigned>(h.weight_bits) + 1);
  w.encode_terminate(1);
  add_bins(bits, w);
  return out;
}

namespace {

// Rows in stream order: the K * 12 motion rows, `motion_done()`, then x, y, z of each coded vertex;
// `row(array, plan)` with array 0 = motion, 1..3 = x, y, z.
template <class RowFn, class DoneFn>
void for_each_row(const StreamHeader& h, const SegmentSyntax& s, RowFn&& row, DoneFn&& motion_done) {
  for (const RowPlan& r : s.motion_rows) row(0, r);
  motion_done();
  for (uint32_t v = 0; v < h.num_vertices; ++v)
    for (int a = 0; a < 3; ++a) row(1 + a, s.axis_rows[a][v]);
}

// coder1 (paper sec. 4.3): the side information and significance flags row by row, then per array
// the magnitudes |r| - 1 of all its significant coefficients as bit planes, plane by plane over the
// whole array (one context: the planes are processed in turn, so it adapts to each), then the signs.
void write_coder1_rows(CabacWriter& w, const StreamHeader& h, const SegmentSyntax& s, SectionBits& bits) {
  Coder1Contexts ctx[2];  // motion, residual
  ctx[0].init();
  ctx[1].init();
  const uint32_t n = 1u << s.log2_dct_length;
  const UegkParams ueg0{0, kSideInfoUcoff, false};
  std::vector<uint32_t> magnitudes[4];
  std::vector<uint8_t> negative[4];
  uint64_t motion_end = 0;
  const uint64_t start = w.bits_written();
  for_each_row(
      h, s,
      [&](int array, const RowPlan& r) {
        Coder1Contexts& c = ctx[array == 0 ? 0 : 1];
        encode_uegk(w, BinContexts::one(c.p_prefix), ueg0, r.p);
        if (r.p > 0) encode_uegk(w, BinContexts::one(c.f_prefix), ueg0, r.f - 1);
        for (uint32_t k = 0; k < n; ++k) {
          w.encode_decision(c.significant, r.residual[k] != 0);
          if (r.residual[k] != 0) {
            magnitudes[array].push_back(static_cast<uint32_t>(std::abs(r.residual[k]) - 1));
            negative[array].push_back(r.residual[k] < 0);
          }
        }
      },
      [&] { motion_end = w.bits_written(); });
  const uint64_t maps_end = w.bits_written();
  uint64_t motion_magnitude_bits = 0;
  for (int a = 0; a < 4; ++a) {
    const uint64_t before = w.bits_written();
    encode_bitplanes(w, BinContexts::one(ctx[a == 0 ? 0 : 1].magnitude), magnitudes[a].data(), magnitudes[a].size(),
                     s.magnitude_planes[a]);
    for (uint8_t neg : negative[a]) w.encode_bypass(neg);
    if (a == 0) motion_magnitude_bits = w.bits_written() - before;
  }
  bits.motion_bits += motion_end - start + motion_magnitude_bits;
  bits.residual_bits += (maps_end - motion_end) + (w.bits_written() - maps_end - motion_magnitude_bits);
}

std::vector<uint8_t> write_segment_nary(const StreamHeader& h, const SegmentSyntax& s, SectionBits& bits) {
  std::vector<uint8_t> out;
  RangeEncoder rc(out);
  rc.encode_bits(s.num_frames - 1, 6);
  rc.encode_bits(static_cast<uint32_t>(s.log2_dct_length), 3);
  for (uint32_t step : s.step) {
    rc.encode_bits(step >> 16, 8);
    rc.encode_bits(step & 0xFFFF, 16);
  }
  const uint32_t n = 1u << s.log2_dct_length;
  NaryModels models[2];  // motion, residual
  uint64_t motion_bytes = 0;
  const uint64_t start = rc.bytes_written();
  for_each_row(
      h, s,
      [&](int array, const RowPlan& r) {
        NaryModels& m = models[array == 0 ? 0 : 1];
        m.p.encode(rc, static_cast<int32_t>(r.p));
        if (r.p > 0) m.f_minus1.encode(rc, static_cast<int32_t>(r.f - 1));
        for (uint32_t k = 0; k < n; ++k) m.coefficient.encode(rc, r.residual[k]);
      },
      [&] { motion_bytes = rc.bytes_written() - start; });
  const uint64_t end = rc.bytes_written() - start;
  rc.finish();
  bits.motion_bits += 8 * motion_bytes;
  bits.residual_bits += 8 * (end - motion_bytes);
  return out;
}

}  // namespace

uint8_t magnitude_planes(const std::vector<RowPlan>& rows, uint32_t n) {
  uint32_t max = 0;
  for (const RowPlan& r : rows)
    for (uint32_t k = 0; k < n; ++k)
      if (r.residual[k] != 0) max = std::max(max, static_cast<uint32_t>(std::abs(r.residual[k]) - 1));
  uint8_t planes = 0;
  while (planes < 32 && (uint64_t{1} << planes) <= max) ++planes;
  return planes;
}

std::vector<uint8_t> write_segment_section(const StreamHeader& h, const SegmentSyntax& s, SectionBits& bits) {
  if (h.entropy_coder == EntropyCoder::nary) return write_segment_nary(h, s, bits);
  std::vector<uint8_t> out;
  CabacWriter w(out);
  encode_fl(w, BinContexts::bypass(), s.num_frames - 1, 6);
  encode_fl(w, BinContexts::bypass(), static_cast<uint32_t>(s.log2_dct_length), 3);
  for (uint32_t step : s.step) encode_fl(w, BinContexts::bypass(), step, 24);
  if (h.entropy_coder == EntropyCoder::coder1) {
    for (uint8_t planes : s.magnitude_planes) encode_fl(w, BinContexts::bypass(), planes, 5);
    write_coder1_rows(w, h, s, bits);
    w.encode_terminate(1);
    add_bins(bits, w);
    return out;
  }
  for (const LevelCoding& c : s.coding) {
    encode_fl(w, BinContexts::bypass(), c.k - 1u, 3);
    w.encode_bypass(c.two_prefix_ctx);
  }
  DctContexts motion_ctx, residual_ctx;
  motion_ctx.init();
  residual_ctx.init();
  DctRowWriter motion_writer(s.log2_dct_length, h.f_shift);
  const uint64_t bits_before_motion = w.bits_written();
  for (const RowPlan& r : s.motion_rows) motion_writer.write(w, motion_ctx, s.coding[0], r);
  const uint64_t bits_after_motion = w.bits_written();
  DctRowWriter axis_writer[3] = {{s.log2_dct_length, h.f_shift}, {s.log2_dct_length, h.f_shift},
                                 {s.log2_dct_length, h.f_shift}};
  for (uint32_t v = 0; v < h.num_vertices; ++v)
    for (int a = 0; a < 3; ++a) axis_writer[a].write(w, residual_ctx, s.coding[1 + a], s.axis_rows[a][v]);
  bits.motion_bits += bits_after_motion - bits_before_motion;
  bits.residual_bits += w.bits_written() - bits_after_motion;
  w.encode_terminate(1);
  add_bins(bits, w);
  return out;
}

}  // namespace famc
