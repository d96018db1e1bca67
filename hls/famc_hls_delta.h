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
  enum State : uint8_t { D_IDLE, D_COEF, D_LROW, D_LEVEL };

  void reset() {
    st = D_IDLE;
    reset_chain();
  }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#pragma HLS ARRAY_PARTITION variable = hist dim = 1 complete
    switch (static_cast<unsigned>(st)) {
      case D_IDLE:
      case D_COEF: {
        Token tk;
        const Input got = next_token(in, tk);
        if (got == Input::empty) return false;
        if (got == Input::handled) break;  // an end token (possibly inside a row), or after an own error
        const famc::TokenKind kind = kind_of(tk);
        if (st == D_COEF && kind == famc::TokenKind::coef) {
          const unsigned pos = get(tk, token::coef::coeff_index);
          res[pos] = get(tk, token::coef::residual);
          mask = to_u64(mask) | (uint64_t{1} << pos);
          cnt = cnt - 1;
          if (cnt == 0) st = D_LROW;
          break;
        }
        if (kind == famc::TokenKind::row) {
          arr = get(tk, token::row::array);
          p = get(tk, token::row::p);
          f = get(tk, token::row::f);
          cnt = get(tk, token::row::num_coeffs);
          mask = 0;
          st = cnt == 0 ? D_LROW : D_COEF;
          break;
        }
        if (kind == famc::TokenKind::seg_hdr) {
#ifndef __SYNTHESIS__
          ++probe_segments;
#endif
          N = uint64_t{1} << get(tk, token::seg_hdr::log2_dct_length);
        seg_reset:
          for (unsigned a = 0; a < 4; ++a) {
#pragma HLS UNROLL
            wr[a] = 0;
            rows[a] = 0;
          }
        }
        emit(tk);  // forwarded unchanged
        break;
      }
      case D_LROW: {
        const unsigned a = static_cast<unsigned>(arr);
        emit(lrow_token(a, to_u64(rows[a])));
        const unsigned w = static_cast<unsigned>(wr[a]);
        const unsigned pp = static_cast<unsigned>(p);
        ref = w >= pp ? w - pp : w + kHistoryRows - pp;  // row r - p in the ring of 33
        kk = 0;
        st = D_LEVEL;
#ifndef __SYNTHESIS__
        ++stats.rows;
#endif
        break;
      }
      case D_LEVEL: {  // one level per iteration
#pragma HLS DEPENDENCE variable = hist inter false
        const unsigned a = static_cast<unsigned>(arr);
        const unsigned k = static_cast<unsigned>(kk);
        const int_t<19> r = ((to_u64(mask) >> k) & 1) ? static_cast<int64_t>(res[k]) : 0;
        const bool predicted = p > 0 && k < static_cast<unsigned>(f);
        const int_t<18> ref_level = predicted ? static_cast<int64_t>(hist[a][to_u64(ref)][k]) : 0;
        const int_t<20> level_w = static_cast<int64_t>(r) + static_cast<int64_t>(ref_level);
        const int64_t level = static_cast<int64_t>(level_w);
#ifndef __SYNTHESIS__
        ++stats.levels;
        if (predicted) ++stats.adds;
#endif
        if (level > kMaxAbsLevel || level < -kMaxAbsLevel) {
          fail(famc::ErrorId::level_delta, famc::ProcessId::delta);
          st = D_IDLE;
          break;
        }
        hist[a][to_u64(wr[a])][k] = level;
        emit(level_token(k, level));
        kk = kk + 1;
        if (kk == N) {
#ifndef __SYNTHESIS__
          if (probe) {
            int64_t lv[kMaxDct];
            for (unsigned i = 0; i < static_cast<unsigned>(N); ++i) lv[i] = static_cast<int64_t>(hist[a][to_u64(wr[a])][i]);
            probe->on_levels(probe_segments - 1, a, static_cast<unsigned>(rows[a]), static_cast<unsigned>(p), static_cast<unsigned>(f),
                             static_cast<unsigned>(N), lv);
          }
#endif
          wr[a] = wr[a] == kHistoryRows - 1 ? 0 : to_u64(wr[a]) + 1;
          rows[a] = rows[a] + 1;
          st = D_IDLE;
        }
        break;
      }
      default:
        break;
    }
    return true;
  }

 private:
  static constexpr int64_t kMaxAbsLevel = (1 << 17) - 1;

  uint_t<2> st;
  uint_t<7> N;
  uint_t<2> arr;
  uint_t<6> p;
  uint_t<7> f, cnt, kk;
  uint_t<64> mask;
  uint_t<6> ref;
  uint_t<6> wr[4];                                    // ring position of the next row, per array
  uint_t<kVertexCountBits> rows[4];                   // rows of each array in this segment
  int_t<19> res[kMaxDct];                             // residuals of the current row (valid where mask)
  int_t<18> hist[4][kHistoryRows][kMaxDct];           // levels of the last 33 rows, per array
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
