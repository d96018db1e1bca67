// The parser's DCT rows (docs/bitstream.md, "DCT row"): a segment's rows in stream order, K x 12 motion
// rows (param-major, cluster-minor), then per coded vertex its x, y, z residual rows. Per row the
// predictor side information (skip_flag, p, abs_dim_res, dim_res_sign, against the array's p_prev,
// f_pred and f_max), the significance map (coded_block_flag, significant_coeff_flag[k],
// last_significant_coeff_flag[k]) and the levels in reverse scan order (abs_level_minus1,
// coeff_sign_flag). Produces per row a row token (array, p, f, number of coefficients) followed by a
// coef token per non-zero residual; the inverse delta prediction rebuilds the levels.
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_cabac_engine.h"
#include "famc_hls_limits.h"
#include "famc_hls_parser_states.h"
#include "famc_hls_segment_header.h"
#include "famc_hls_stream_header.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Its states: parser_states::dct_row (spec/parser_states.def).
class DctRow : parser_states::dct_row {
 public:
  // The segment's first row; every array's state starts afresh (p_prev 0, f_pred f_max, r 0).
  void begin_segment(const SegmentParams& segment) {
  segment_array_reset:
    for (unsigned a = 0; a < 4; ++a) {
#pragma HLS UNROLL
      p_prev[a] = 0;
      f_pred[a] = segment.f_max;
      p_max[a] = 0;
    }
    array = 0;
    motion_param = 0;
    cluster = 0;
    vertex = 0;
    start_row();
  }
  // The states that decode a multi-bin element: the parser runs its bins, then step() consumes its value.
  bool decodes_element() const { return multi_bin(static_cast<unsigned>(state)); }

  // num_clusters: K of the skinning section. done: the segment's last row is complete.
  template <class In>
  Step step(In& in, ParserDatapath& dp, const StreamParams& stream, uint64_t num_clusters,
            const SegmentParams& segment) {
    const int64_t value = dp.element.value();
    const unsigned a = static_cast<unsigned>(array);
    const unsigned set = static_cast<unsigned>(ctx_set);
    unsigned b = 0;
    switch (static_cast<unsigned>(state)) {
      case ROW_SKIP_FLAG: {
        if (!dp.decision(in, set + famc::ctx::dct_skip_flag.index, b)) return Step::stall;
        if (b) {
          row_p = p_prev[a];
          row_f = f_pred[a];
          state = ROW_CODED_BLOCK_FLAG;
        } else {
          dp.element.start_uegk<famc::SyntaxId::p>(set + famc::ctx::dct_p_prefix.at(0), set + famc::ctx::dct_p_prefix.at(1));
          state = ROW_P;
        }
        return Step::busy;
      }
      case ROW_P: {
        if (value > static_cast<int64_t>(to_u64(p_max[a]))) {  // p <= min(r, 32)
          dp.fail(famc::ErrorId::delta_offset);
          return Step::busy;
        }
        row_p = static_cast<uint64_t>(value);
        row_f = f_pred[a];
        if (value == 0) {
          state = ROW_CODED_BLOCK_FLAG;
        } else {
          dp.element.start_uegk<famc::SyntaxId::abs_dim_res>(set + famc::ctx::dct_dimres_prefix.at(0),
                                                             set + famc::ctx::dct_dimres_prefix.at(1));
          state = ROW_ABS_DIM_RES;
        }
        return Step::busy;
      }
      case ROW_ABS_DIM_RES: {
        if (value > static_cast<int64_t>(to_u64(segment.f_max))) {
          dp.fail(famc::ErrorId::dimres_range);
          return Step::busy;
        }
        if (value == 0) {  // f = f_pred
          state = ROW_CODED_BLOCK_FLAG;
          return Step::busy;
        }
        f_delta = static_cast<uint64_t>(value) << static_cast<unsigned>(stream.f_shift);
        const uint64_t fp = to_u64(f_pred[a]);
        const bool positive_ok = fp + to_u64(f_delta) <= to_u64(segment.f_max);
        const bool negative_ok = to_u64(f_delta) < fp;
        if (positive_ok && negative_ok) {
          state = ROW_DIM_RES_SIGN;
        } else if (positive_ok || negative_ok) {  // the sign is inferred
          row_f = negative_ok ? fp - to_u64(f_delta) : fp + to_u64(f_delta);
          f_pred[a] = row_f;
          state = ROW_CODED_BLOCK_FLAG;
        } else {
          dp.fail(famc::ErrorId::dimres_sign);
        }
        return Step::busy;
      }
      case ROW_DIM_RES_SIGN: {
        if (!dp.bypass(in, b)) return Step::stall;
        const uint64_t fp = to_u64(f_pred[a]);
        row_f = b ? fp - to_u64(f_delta) : fp + to_u64(f_delta);
        f_pred[a] = row_f;
        state = ROW_CODED_BLOCK_FLAG;
        return Step::busy;
      }
      case ROW_CODED_BLOCK_FLAG: {
        if (!dp.decision(in, set + famc::ctx::dct_coded_block_flag.index, b)) return Step::stall;
        num_sig = 0;
        if (!b) {  // all residuals zero
          dp.emit(row_token(a, to_u64(row_p), to_u64(row_f), 0));
          return row_done(stream, num_clusters);
        }
        sig_k = 0;
        if (segment.dct_length == 1) {  // empty map: coefficient 0 is significant
          sig_pos[0] = 0;
          num_sig = 1;
          begin_levels(dp, segment);
        } else {
          state = ROW_SIGNIFICANT_COEFF_FLAG;
        }
        return Step::busy;
      }
      case ROW_SIGNIFICANT_COEFF_FLAG: {
        const unsigned k = static_cast<unsigned>(sig_k);
        if (!dp.decision(in, set + famc::ctx::dct_significant_coeff_flag.at(k), b)) return Step::stall;
        if (b) {
          sig_pos[to_u64(num_sig)] = k;
          num_sig = num_sig + 1;
          state = ROW_LAST_SIGNIFICANT_COEFF_FLAG;
        } else {
          next_sig_k(dp, segment);
        }
        return Step::busy;
      }
      case ROW_LAST_SIGNIFICANT_COEFF_FLAG: {
        const unsigned k = static_cast<unsigned>(sig_k);
        if (!dp.decision(in, set + famc::ctx::dct_last_significant_coeff_flag.at(k), b)) return Step::stall;
        if (b)
          begin_levels(dp, segment);
        else
          next_sig_k(dp, segment);
        return Step::busy;
      }
      case ROW_ABS_LEVEL_MINUS1: {
        if (value >= kMaxAbsLevelMinus1) {  // checked before the sign bin
          dp.fail(famc::ErrorId::level_residual);
          return Step::busy;
        }
        abs_level = static_cast<uint64_t>(value) + 1;
        state = ROW_COEFF_SIGN_FLAG;
        return Step::busy;
      }
      default: {  // ROW_COEFF_SIGN_FLAG
        if (!dp.bypass(in, b)) return Step::stall;
        const int64_t m = static_cast<int64_t>(to_u64(abs_level));
        dp.emit(coef_token(to_u64(sig_pos[to_u64(level_j)]), b ? -m : m));
        if (level_j == 0) return row_done(stream, num_clusters);
        level_j = level_j - 1;
        start_level(dp, segment);
        return Step::busy;
      }
    }
  }

 private:
  // abs_level_minus1 >= 2 kMaxAbsLevel is profile_violation (docs/bitstream.md, "Coefficients").
  static constexpr int64_t kMaxAbsLevelMinus1 = 2 * int64_t{v1::kMaxAbsLevel};

  void start_row() {
    ctx_set = array == 0 ? 0 : kResidualContextOffset;
    state = ROW_SKIP_FLAG;
  }
  void start_level(ParserDatapath& dp, const SegmentParams& segment) {
    const unsigned set = static_cast<unsigned>(ctx_set);
    const unsigned a = static_cast<unsigned>(array);
    const unsigned rest = segment.level_two_prefix_ctx[a] ? 1 : 0;
    dp.element.start_uegk<famc::SyntaxId::abs_level_minus1>(static_cast<unsigned>(segment.level_k[a]),
                                                            set + famc::ctx::dct_abs_level_prefix.at(0),
                                                            set + famc::ctx::dct_abs_level_prefix.at(rest));
    state = ROW_ABS_LEVEL_MINUS1;
  }
  void begin_levels(ParserDatapath& dp, const SegmentParams& segment) {  // the map is complete: the row token
    dp.emit(row_token(to_u64(array), to_u64(row_p), to_u64(row_f), to_u64(num_sig)));
    level_j = to_u64(num_sig) - 1;
    start_level(dp, segment);
  }
  void next_sig_k(ParserDatapath& dp, const SegmentParams& segment) {  // the next k of the significance map
    sig_k = sig_k + 1;
    if (to_u64(sig_k) + 1 == to_u64(segment.dct_length)) {  // reached N - 1 without a last flag: inferred significant
      sig_pos[to_u64(num_sig)] = to_u64(segment.dct_length) - 1;
      num_sig = num_sig + 1;
      begin_levels(dp, segment);
    } else {
      state = ROW_SIGNIFICANT_COEFF_FLAG;
    }
  }
  // The row is complete: the array's state, and the next row (done after the last vertex's z row).
  Step row_done(const StreamParams& stream, uint64_t num_clusters) {
    const unsigned a = static_cast<unsigned>(array);
    p_prev[a] = row_p;
    if (p_max[a] < kMaxDeltaOffset) p_max[a] = p_max[a] + 1;
    if (a == 0) {
      cluster = cluster + 1;
      if (cluster == num_clusters) {
        cluster = 0;
        motion_param = motion_param + 1;
        if (motion_param == kAffineParams) {
          array = 1;
          vertex = 0;
        }
      }
    } else if (a == 3) {
      array = 1;
      vertex = vertex + 1;
      if (vertex == stream.num_vertices) return Step::done;
    } else {
      array = a + 1;
    }
    start_row();
    return Step::busy;
  }

  uint_t<4> state;
  uint_t<2> array;                     // of the current row: 0 motion, 1..3 residual x, y, z
  uint_t<9> ctx_set;                   // the first context of the row's set (motion or residual)
  uint_t<4> motion_param;              // of the current motion row: 0..8 D, 9..11 b
  uint_t<kClusterCountBits> cluster;   // of the current motion row
  uint_t<kVertexCountBits> vertex;     // of the current residual rows
  uint_t<6> p_prev[4];                 // per array: p of its previous row
  uint_t<6> p_max[4];                  // per array: min(r, 32), the largest p its next row may code
  uint_t<7> f_pred[4];                 // per array: the last f coded explicitly
  uint_t<6> row_p;                     // the row's p
  uint_t<7> row_f;                     // the row's f
  uint_t<12> f_delta;                  // abs_dim_res << b
  uint_t<7> sig_k, num_sig;            // the significance map's next k; the significant coefficients so far
  uint_t<6> level_j;                   // the level being decoded (reverse scan order)
  uint_t<kResidualBits - 1> abs_level;  // abs_level_minus1 + 1
  uint_t<6> sig_pos[kMaxDct];          // the significant coefficients' indices
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
