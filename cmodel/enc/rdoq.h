// Rate-distortion optimised quantisation of one DCT row (after HM's RDOQ): given the real-valued
// target of each coefficient's residual and the contexts the row will be coded with, chooses every
// coded residual among rounding down, rounding up and zero, and the position of the last significant
// coefficient, minimising J = sum_k (target_k - residual_k)^2 + mu * bits. The bits are the row's
// coefficient bins (coded_block_flag, significance map, levels, signs) priced with the contexts'
// current states, each context taken as fixed over the row (the level prefixes adapt within a row;
// this is the approximation). The side information (p, f) is given.
#pragma once

#include <cstdint>

#include "common/stream_format.h"

namespace famc {

struct RdoqResult {
  double distortion = 0;  // sum_k (target_k - residual_k)^2
  double bits = 0;        // the estimated coefficient bits of the chosen residuals
};

// target[k] = X_k / step - prediction_k, the residual the rounding would code, in step units;
// `lower[k]`..`upper[k]` bound the residual (the profile's level range minus the prediction).
// Writes n residuals. Preconditions: n = 2^log2n <= 64; mu >= 0; lower[k] <= 0 <= upper[k];
// |target[k]| < 2^30.
RdoqResult rdoq_row(const DctContexts& ctx, const LevelCoding& coding, uint32_t n, double mu, const double* target,
                    const int32_t* lower, const int32_t* upper, int32_t* residual);

}  // namespace famc
