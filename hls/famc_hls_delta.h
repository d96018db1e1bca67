// Process 2 of the famc HLS decoder: inverse delta prediction (docs/bitstream.md, "Inverse delta
// prediction"; docs/fixed_point.md, "Delta prediction").
//
// Per DCT row it collects the parser's row token (array, p, f, number of coefficients) and the sparse
// coef tokens (the non-zero residuals), then produces the row's N quantised levels, one per iteration:
//   level[k] = residual[k] + ((p > 0 && k < f) ? level_{r-p}[k] : 0),  |level| <= 2^17 - 1
// from a history of the last 33 rows of each of the four arrays (motion, x, y, z), and sends them as
// lrow + N x level tokens. Every other token is forwarded unchanged.
//
// A level beyond 17 bits is profile_violation: the process emits an end token with it and discards its
// input up to the parser's end token (which ends the stream on this link).
#pragma once

#include "famc_hls_limits.h"
#include "famc_hls_probe.h"
#include "famc_hls_process.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
struct DeltaStats : ProcessStats {
  uint64_t rows = 0, levels = 0, adds = 0;
};
#endif

class Delta : public ChainProcess<Delta, DeltaStats> {
 public:
  enum State : uint8_t {
    AWAIT_ROW,        // forwarding tokens up to the next row token
    AWAIT_RESIDUALS,  // the row's coef tokens
    ROW_OUT,          // the lrow token
    LEVEL_OUT,        // one level per iteration
  };

  void reset() {
    state = AWAIT_ROW;
    reset_chain();
  }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#pragma HLS ARRAY_PARTITION variable = history dim = 1 complete
    switch (static_cast<unsigned>(state)) {
      case AWAIT_ROW:
      case AWAIT_RESIDUALS: {
        Token tk;
        const Input got = next_token(in, tk);
        if (got == Input::empty) return false;
        if (got == Input::handled) break;  // an end token (possibly inside a row), or after an own error
        const famc::TokenKind kind = kind_of(tk);
        if (state == AWAIT_RESIDUALS && kind == famc::TokenKind::coef) {
          const unsigned k = get(tk, token::coef::coeff_index);
          residual[k] = get(tk, token::coef::residual);
          residual_present = to_u64(residual_present) | (uint64_t{1} << k);
          residuals_left = residuals_left - 1;
          if (residuals_left == 0) state = ROW_OUT;
          break;
        }
        if (kind == famc::TokenKind::row) {
          array = get(tk, token::row::array);
          row_p = get(tk, token::row::p);
          row_f = get(tk, token::row::f);
          residuals_left = get(tk, token::row::num_coeffs);
          residual_present = 0;
          state = residuals_left == 0 ? ROW_OUT : AWAIT_RESIDUALS;
          break;
        }
        if (kind == famc::TokenKind::seg_hdr) {
#ifndef __SYNTHESIS__
          ++probe_segments;
#endif
          dct_length = uint64_t{1} << get(tk, token::seg_hdr::log2_dct_length);
        seg_reset:
          for (unsigned a = 0; a < 4; ++a) {
#pragma HLS UNROLL
            next_slot[a] = 0;
            rows_decoded[a] = 0;
          }
        }
        emit(tk);  // forwarded unchanged
        break;
      }
      case ROW_OUT: {
        const unsigned a = static_cast<unsigned>(array);
        emit(lrow_token(a, to_u64(rows_decoded[a])));
        const unsigned slot = static_cast<unsigned>(next_slot[a]);
        const unsigned p = static_cast<unsigned>(row_p);
        ref_slot = slot >= p ? slot - p : slot + kHistoryRows - p;  // row r - p in the ring of 33
        coeff_index = 0;
        state = LEVEL_OUT;
#ifndef __SYNTHESIS__
        ++stats.rows;
#endif
        break;
      }
      case LEVEL_OUT: {
#pragma HLS DEPENDENCE variable = history inter false
        const unsigned a = static_cast<unsigned>(array);
        const unsigned k = static_cast<unsigned>(coeff_index);
        const int_t<kResidualBits> r = ((to_u64(residual_present) >> k) & 1) ? static_cast<int64_t>(residual[k]) : 0;
        const bool predicted = row_p > 0 && k < static_cast<unsigned>(row_f);
        const int_t<kLevelBits> ref_level = predicted ? static_cast<int64_t>(history[a][to_u64(ref_slot)][k]) : 0;
        const int_t<kLevelSumBits> level_w = static_cast<int64_t>(r) + static_cast<int64_t>(ref_level);
        const int64_t level = static_cast<int64_t>(level_w);
#ifndef __SYNTHESIS__
        ++stats.levels;
        if (predicted) ++stats.adds;
#endif
        if (level > kMaxAbsLevel || level < -kMaxAbsLevel) {
          fail(famc::ErrorId::level_delta, famc::ProcessId::delta);
          state = AWAIT_ROW;
          break;
        }
        history[a][to_u64(next_slot[a])][k] = level;
        emit(level_token(k, level));
        coeff_index = coeff_index + 1;
        if (coeff_index == dct_length) {
#ifndef __SYNTHESIS__
          if (probe) {
            int64_t levels[kMaxDct];
            for (unsigned i = 0; i < static_cast<unsigned>(dct_length); ++i)
              levels[i] = static_cast<int64_t>(history[a][to_u64(next_slot[a])][i]);
            probe->on_levels(probe_segments - 1, a, static_cast<unsigned>(rows_decoded[a]),
                             static_cast<unsigned>(row_p), static_cast<unsigned>(row_f),
                             static_cast<unsigned>(dct_length), levels);
          }
#endif
          next_slot[a] = next_slot[a] == kHistoryRows - 1 ? 0 : to_u64(next_slot[a]) + 1;
          rows_decoded[a] = rows_decoded[a] + 1;
          state = AWAIT_ROW;
        }
        break;
      }
      default:
        break;
    }
    return true;
  }

 private:
  static constexpr int64_t kMaxAbsLevel = v1::kMaxAbsLevel;

  uint_t<2> state;
  uint_t<7> dct_length;                             // N of the segment
  uint_t<2> array;                                  // of the current row: 0 motion, 1..3 residual x, y, z
  uint_t<6> row_p;                                  // the row's p (0: no prediction)
  uint_t<7> row_f, residuals_left, coeff_index;     // the row's f; coef tokens still to come; k
  uint_t<64> residual_present;                      // bit k: residual[k] received for this row
  uint_t<6> ref_slot;                               // ring slot of row r - p
  uint_t<6> next_slot[4];                           // ring slot of the next row, per array
  uint_t<kVertexCountBits> rows_decoded[4];         // r: rows of each array in this segment
  int_t<kResidualBits> residual[kMaxDct];                  // residuals of the current row (valid where present)
  int_t<kLevelBits> history[4][kHistoryRows][kMaxDct];    // levels of the last 33 rows, per array
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
