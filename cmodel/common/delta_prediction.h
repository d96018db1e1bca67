// Delta prediction of the DCT stage (paper sec. 4.3 and 5.1), shared by the encoder and the decoder
// (the decoder's inverse prediction: dec/delta.h).
//
// Row v of quantised coefficients is predicted from row v - p over its first f coefficients:
//   level_v[k] = residual_v[k] + (p > 0 && k < f ? level_{v-p}[k] : 0).
// f - 1 is a multiple of 2^b, so f is one of 1, 1 + 2^b, 1 + 2 * 2^b, ... up to f_max.
#pragma once

#include <cstdint>

#include "common/profile.h"

namespace famc {

// The largest admissible f for a row of n coefficients: 1 + (((n - 1) >> b) << b).
constexpr uint32_t delta_f_max(uint32_t n, int b) { return 1 + (((n - 1) >> b) << b); }

// Fig. 2 of the paper: the sign of dimRes is coded only when both signs give an admissible f.
// dimPos = f_pred + (|dimRes| << b) must not exceed f_max; dimNeg = f_pred - (|dimRes| << b) must be > 0.
struct DimResSign {
  bool pos_admissible;
  bool neg_admissible;
};
constexpr DimResSign dimres_sign_options(uint32_t f_pred, uint32_t dimres_abs, int b, uint32_t f_max) {
  const uint64_t delta = uint64_t{dimres_abs} << b;
  return {f_pred + delta <= f_max, delta < f_pred};
}

}  // namespace famc
