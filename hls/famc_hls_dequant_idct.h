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
  enum State : uint8_t {
    AWAIT_ROW,    // forwarding tokens up to the next lrow token
    DEQUANTISE,   // the row's N level tokens, one multiply each
    INVERSE_DCT,  // kIdctLanes multiply-accumulates per iteration, one output sample every ceil(N / lanes)
  };

  void reset() {
    state = AWAIT_ROW;
    reset_chain();
  }

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#pragma HLS ARRAY_PARTITION variable = coeff cyclic factor = 8
    switch (static_cast<unsigned>(state)) {
      case AWAIT_ROW:
      case DEQUANTISE: {
        Token tk;
        const Input got = next_token(in, tk);
        if (got == Input::empty) return false;
        if (got == Input::handled) break;  // an end token (possibly inside a row), or after an own error
        const famc::TokenKind kind = kind_of(tk);
        if (state == DEQUANTISE && kind == famc::TokenKind::level) {
          const unsigned k = get(tk, token::level::coeff_index);
          const int_t<42> prodw = get(tk, token::level::level) * static_cast<int64_t>(to_u64(row_step));
          const int64_t prod = static_cast<int64_t>(prodw);
#ifndef __SYNTHESIS__
          ++stats.dequant_mults;
#endif
          if (prod > kMaxAbsCoef || prod < -kMaxAbsCoef) overflow = true;
          coeff[k] = overflow ? 0 : prod;
          if (k + 1 == static_cast<unsigned>(dct_length)) {
            if (overflow) {
              fail(famc::ErrorId::coefficient, famc::ProcessId::dequant_idct);
              state = AWAIT_ROW;
            } else {
              frame = 0;
              lane_block = 0;
              accumulator = 0;
              state = INVERSE_DCT;
            }
          }
          break;
        }
        if (kind == famc::TokenKind::lrow) {
          array = get(tk, token::lrow::array);
#ifndef __SYNTHESIS__
          probe_row = get(tk, token::lrow::row);
#endif
          if (array == 0) {
            const bool is_d = motion_param < kDParams;
            row_step = is_d ? quant_step[0] : quant_step[1];
            clip_limit = is_d ? kClipD : kClipB;
          } else {
            row_step = quant_step[2];
            clip_limit = kClipResidual;
            vertex = get(tk, token::lrow::row);
          }
          overflow = false;
          state = DEQUANTISE;
#ifndef __SYNTHESIS__
          ++stats.rows;
#endif
          break;
        }
        if (kind == famc::TokenKind::skin_k) num_clusters = get(tk, token::skin_k::num_clusters);
        if (kind == famc::TokenKind::seg_hdr) {
#ifndef __SYNTHESIS__
          ++probe_segments;
#endif
          log2_dct_length = get(tk, token::seg_hdr::log2_dct_length);
          dct_length = uint64_t{1} << get(tk, token::seg_hdr::log2_dct_length);
          num_frames = get(tk, token::seg_hdr::num_frames);
          quant_step[0] = get(tk, token::seg_hdr::step_d);
          quant_step[1] = get(tk, token::seg_hdr::step_b);
          quant_step[2] = get(tk, token::seg_hdr::step_residual);
          motion_param = 0;
          cluster = 0;
        }
        emit(tk);  // forwarded unchanged
        break;
      }
      case INVERSE_DCT: {
        const unsigned log2n = static_cast<unsigned>(log2_dct_length);
        const unsigned t = static_cast<unsigned>(frame);
        const unsigned base = static_cast<unsigned>(lane_block) * kIdctLanes;
        int_t<52> sum = accumulator;
      idct_lanes:
        for (unsigned l = 0; l < kIdctLanes; ++l) {
#pragma HLS UNROLL
          const unsigned k = base + l;
          if (k < static_cast<unsigned>(dct_length)) {
            const int_t<16> basis = idct_basis(log2n, k, t);
            const int_t<46> prod = static_cast<int64_t>(coeff[k]) * static_cast<int64_t>(basis);  // 32 x 16 bits
            sum = static_cast<int64_t>(sum) + static_cast<int64_t>(prod);
#ifndef __SYNTHESIS__
            ++stats.idct_macs;
            if (coeff[k] != 0) ++stats.idct_macs_nonzero;
#endif
          }
        }
        accumulator = sum;
        lane_block = lane_block + 1;
        if (to_u64(lane_block) * kIdctLanes < to_u64(dct_length)) break;
        // output t complete
        const int_t<38> yw = (static_cast<int64_t>(sum) + (int64_t{1} << 13)) >> 14;  // arithmetic shift: floor
        const int64_t y = static_cast<int64_t>(yw);
        const int64_t lim = static_cast<int64_t>(clip_limit);
        const int64_t v = y > lim ? lim : y < -lim ? -lim : y;
#ifndef __SYNTHESIS__
        probe_samples[t] = v;
#endif
        if (array == 0)
          emit(msample_token(to_u64(motion_param), to_u64(cluster), t, v));
        else
          emit(rsample_token(to_u64(array) - 1, to_u64(vertex), t, v));
#ifndef __SYNTHESIS__
        ++stats.samples;
#endif
        accumulator = 0;
        lane_block = 0;
        frame = frame + 1;
        if (frame == num_frames) {
#ifndef __SYNTHESIS__
          if (probe) {
            int64_t coeffs[kMaxDct];
            for (unsigned i = 0; i < static_cast<unsigned>(dct_length); ++i) coeffs[i] = static_cast<int64_t>(coeff[i]);
            probe->on_idct(probe_segments - 1, static_cast<unsigned>(array), probe_row,
                           static_cast<unsigned>(dct_length), static_cast<unsigned>(num_frames), coeffs, probe_samples);
          }
#endif
          if (array == 0) {
            cluster = cluster + 1;
            if (cluster == num_clusters) {
              cluster = 0;
              motion_param = motion_param + 1;
            }
          }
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
  static constexpr int64_t kMaxAbsCoef = v1::kMaxAbsCoefficient;
  static constexpr int64_t kClipD = int64_t{1} << 26, kClipB = int64_t{1} << 30, kClipResidual = int64_t{1} << 25;

  uint_t<2> state;
  bool overflow;                                  // a coefficient of the current row beyond 32 bits
  uint_t<kClusterCountBits> num_clusters;         // K
  uint_t<3> log2_dct_length;
  uint_t<7> dct_length, num_frames, frame;        // N, n of the segment; t of the next output sample
  uint_t<4> lane_block;                           // the kIdctLanes coefficients of this iteration
  uint_t<kStepBits> quant_step[3], row_step;            // step_d, step_b, step_residual; the current row's
  int_t<32> clip_limit;                           // L of the current row
  uint_t<2> array;                                // of the current row: 0 motion, 1..3 residual x, y, z
  uint_t<4> motion_param;                         // of the current motion row: 0..8 D, 9..11 b
  uint_t<kClusterCountBits> cluster;              // of the current motion row
  uint_t<kVertexBits> vertex;                     // of the current residual row
  int_t<32> coeff[kMaxDct];                       // X[k], the row's dequantised coefficients
  int_t<52> accumulator;
#ifndef __SYNTHESIS__
  unsigned probe_row = 0;
  int64_t probe_samples[kMaxDct] = {};
#endif
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
