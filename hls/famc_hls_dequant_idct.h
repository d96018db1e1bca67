// Process 3 of the famc HLS decoder: dequantisation and the integer inverse DCT
// (docs/fixed_point.md, "Dequantisation" and "Inverse DCT").
//
// Per row (lrow + N x level tokens from the delta prediction):
//   X[k] = level[k] * step   (step_d for motion params 0..8, step_b for 9..11, step_res for residuals)
//   |X[k]| > 2^31 - 1 is profile_violation, checked for the whole row once it is received;
//   y[t] = clip((sum_k X[k] T(k, t) + 2^13) >> 14, +-L),  t < n,
// T from the 65-word cosine ROM by the quarter-wave rule, L = 2^26 (D), 2^30 (b), 2^25 (residual).
// The sum is computed kIdctLanes coefficients per iteration (kIdctLanes multipliers), so an output
// takes ceil(N / kIdctLanes) iterations. Motion rows go out as msample tokens (param, cluster, t),
// residual rows as rsample tokens (axis, vertex, t). Every other token is forwarded unchanged.
#pragma once

#include "famc_hls_limits.h"
#include "famc_hls_probe.h"
#include "famc_hls_process.h"
#include "famc_hls_tables.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
struct DequantIdctStats : ProcessStats {
  uint64_t rows = 0, dequant_mults = 0, idct_macs = 0, idct_macs_nonzero = 0, samples = 0;
};
#endif

// Basis T(k, t) of a length-2^log2n inverse DCT, Q14 (16-bit signed).
inline int64_t idct_basis(unsigned log2n, unsigned k, unsigned t) {
  if (k == 0) return kCos[32];
  const unsigned a = (((2 * t + 1) * k) << (6 - log2n)) & 255;
  if (a <= 64) return kCos[a];
  if (a <= 128) return -static_cast<int64_t>(kCos[128 - a]);
  if (a <= 192) return -static_cast<int64_t>(kCos[a - 128]);
  return kCos[256 - a];
}

class DequantIdct : public ChainProcess<DequantIdct, DequantIdctStats> {
 public:
  enum State : uint8_t { Q_IDLE, Q_LEVEL, Q_IDCT };

  void reset() {
    st = Q_IDLE;
    reset_chain();
  }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#pragma HLS ARRAY_PARTITION variable = X cyclic factor = 8
    switch (static_cast<unsigned>(st)) {
      case Q_IDLE:
      case Q_LEVEL: {
        Token tk;
        const Input got = next_token(in, tk);
        if (got == Input::empty) return false;
        if (got == Input::handled) break;  // an end token (possibly inside a row), or after an own error
        const famc::TokenKind kind = kind_of(tk);
        if (st == Q_LEVEL && kind == famc::TokenKind::level) {
          const unsigned k = get(tk, token::level::coeff_index);
          const int_t<42> prodw = get(tk, token::level::level) * static_cast<int64_t>(to_u64(step_row));
          const int64_t prod = static_cast<int64_t>(prodw);
#ifndef __SYNTHESIS__
          ++stats.dequant_mults;
#endif
          if (prod > kMaxAbsCoef || prod < -kMaxAbsCoef) ovf = true;
          X[k] = ovf ? 0 : prod;
          if (k + 1 == static_cast<unsigned>(N)) {
            if (ovf) {
              fail(famc::ErrorId::coefficient, famc::ProcessId::dequant_idct);
              st = Q_IDLE;
            } else {
              t = 0;
              kb = 0;
              acc = 0;
              st = Q_IDCT;
            }
          }
          break;
        }
        if (kind == famc::TokenKind::lrow) {
          arr = get(tk, token::lrow::array);
#ifndef __SYNTHESIS__
          probe_row = get(tk, token::lrow::row);
#endif
          if (arr == 0) {
            step_row = param < 9 ? step_q[0] : step_q[1];
            limit = param < 9 ? (int64_t{1} << 26) : (int64_t{1} << 30);
          } else {
            step_row = step_q[2];
            limit = int64_t{1} << 25;
            vtx = get(tk, token::lrow::row);
          }
          ovf = false;
          st = Q_LEVEL;
#ifndef __SYNTHESIS__
          ++stats.rows;
#endif
          break;
        }
        if (kind == famc::TokenKind::skin_k) K = get(tk, token::skin_k::num_clusters);
        if (kind == famc::TokenKind::seg_hdr) {
#ifndef __SYNTHESIS__
          ++probe_segments;
#endif
          log2N = get(tk, token::seg_hdr::log2_dct_length);
          N = uint64_t{1} << get(tk, token::seg_hdr::log2_dct_length);
          n = get(tk, token::seg_hdr::num_frames);
          step_q[0] = get(tk, token::seg_hdr::step_d);
          step_q[1] = get(tk, token::seg_hdr::step_b);
          step_q[2] = get(tk, token::seg_hdr::step_residual);
          param = 0;
          clus = 0;
        }
        emit(tk);  // forwarded unchanged
        break;
      }
      case Q_IDCT: {  // kIdctLanes multiply-accumulates per iteration
        const unsigned L = static_cast<unsigned>(log2N);
        const unsigned tt = static_cast<unsigned>(t);
        const unsigned base = static_cast<unsigned>(kb) * kIdctLanes;
        int_t<52> sum = acc;
      idct_lanes:
        for (unsigned l = 0; l < kIdctLanes; ++l) {
#pragma HLS UNROLL
          const unsigned k = base + l;
          if (k < static_cast<unsigned>(N)) {
            const int_t<16> T = idct_basis(L, k, tt);
            const int_t<46> prod = static_cast<int64_t>(X[k]) * static_cast<int64_t>(T);  // 32 x 16 bits
            sum = static_cast<int64_t>(sum) + static_cast<int64_t>(prod);
#ifndef __SYNTHESIS__
            ++stats.idct_macs;
            if (X[k] != 0) ++stats.idct_macs_nonzero;
#endif
          }
        }
        acc = sum;
        kb = kb + 1;
        if (to_u64(kb) * kIdctLanes < to_u64(N)) break;
        // output t complete
        const int_t<38> yw = (static_cast<int64_t>(sum) + (int64_t{1} << 13)) >> 14;  // arithmetic shift: floor
        const int64_t y = static_cast<int64_t>(yw);
        const int64_t lim = static_cast<int64_t>(limit);
        const int64_t v = y > lim ? lim : y < -lim ? -lim : y;
#ifndef __SYNTHESIS__
        probe_samples[tt] = v;
#endif
        if (arr == 0)
          emit(msample_token(to_u64(param), to_u64(clus), tt, v));
        else
          emit(rsample_token(to_u64(arr) - 1, to_u64(vtx), tt, v));
#ifndef __SYNTHESIS__
        ++stats.samples;
#endif
        acc = 0;
        kb = 0;
        t = t + 1;
        if (t == n) {
#ifndef __SYNTHESIS__
          if (probe) {
            int64_t cf[kMaxDct];
            for (unsigned i = 0; i < static_cast<unsigned>(N); ++i) cf[i] = static_cast<int64_t>(X[i]);
            probe->on_idct(probe_segments - 1, static_cast<unsigned>(arr), probe_row, static_cast<unsigned>(N), static_cast<unsigned>(n),
                           cf, probe_samples);
          }
#endif
          if (arr == 0) {
            clus = clus + 1;
            if (clus == K) {
              clus = 0;
              param = param + 1;
            }
          }
          st = Q_IDLE;
        }
        break;
      }
      default:
        break;
    }
    return true;
  }

 private:
  static constexpr int64_t kMaxAbsCoef = (int64_t{1} << 31) - 1;

  uint_t<2> st;
  bool ovf;
  uint_t<kClusterCountBits> K;
  uint_t<3> log2N;
  uint_t<7> N, n, t;
  uint_t<4> kb;
  uint_t<24> step_q[3], step_row;
  int_t<32> limit;
  uint_t<2> arr;
  uint_t<4> param;
  uint_t<kClusterCountBits> clus;
  uint_t<kVertexBits> vtx;
  int_t<32> X[kMaxDct];
  int_t<52> acc;
#ifndef __SYNTHESIS__
  unsigned probe_row = 0;
  int64_t probe_samples[kMaxDct] = {};
#endif
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
