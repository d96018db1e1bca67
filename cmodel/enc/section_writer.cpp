#include "enc/section_writer.h"

#include <stdexcept>

#include "common/binarization.h"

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
  if (K > 1)
    encode_symbol_runs(w, BinContexts::one(ctx.partition_symbol), BinContexts::one(ctx.partition_run),
                       s.cluster_of_vertex.data(), V, kbits);
  for (const auto& c : s.centres)
    for (int a = 0; a < 3; ++a) encode_fl(w, BinContexts::bypass(), static_cast<uint32_t>(c[a]), h.grid_bits);
  if (K > 1) {
    for (const auto& nb : s.neighbours) {
      encode_uegk(w, BinContexts::one(ctx.neighbour_count), {0, 8, false}, static_cast<int64_t>(nb.size()));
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

std::vector<uint8_t> write_segment_section(const StreamHeader& h, const SegmentSyntax& s, SectionBits& bits) {
  std::vector<uint8_t> out;
  CabacWriter w(out);
  encode_fl(w, BinContexts::bypass(), s.num_frames - 1, 6);
  encode_fl(w, BinContexts::bypass(), static_cast<uint32_t>(s.log2_dct_length), 3);
  for (uint32_t step : s.step) encode_fl(w, BinContexts::bypass(), step, 24);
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
