// Rate-distortion optimised quantisation of one DCT row (after HM's RDOQ): given the real-valued
// target of each coefficient's residual and the contexts the row will be coded with, chooses every
// coded residual among rounding down, rounding up and zero, and the position of the last significant
// coefficient, minimising J = sum_k (target_k - residual_k)^2 + mu * bits. The bits are the row's
// coefficient bins (coded_block_flag, significance map, levels, signs) priced with the contexts'
// current states, each context taken as fixed over the row (the level prefixes adapt within a row;
// this is the approximation). The side information (p, f) is given.
#pragma once

#include <cstdint>
#include <vector>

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

namespace famc {

// The first n rows of the inverse DCT of length N (x[t] = sum_k c_k X_k cos(pi (2t + 1) k / 2N),
// c_0 = 1/sqrt(2), c_k = 1): how a coefficient error shows in the n samples a decoder keeps of a
// segment of n < N frames (the other N - n are padding it drops).
class KeptSamples {
 public:
  // Preconditions: 1 <= n <= N <= 64.
  KeptSamples(uint32_t n, uint32_t N);
  uint32_t n() const { return n_; }
  uint32_t N() const { return N_; }
  double at(uint32_t t, uint32_t k) const { return basis_[t * N_ + k]; }

 private:
  uint32_t n_, N_;
  std::vector<double> basis_;
};

// For a padded segment: refines rdoq_row's residuals by coordinate descent on the exact J: the error
// measured on the kept samples only, (2 / n) * sum_t (sum_k B[t][k] (target_k - residual_k))^2 (equal
// to rdoq_row's distortion when n = N), plus mu times the row's exact coefficient bits (RowRate), so
// that an error the padding absorbs costs nothing. Each coefficient in turn, from the highest, may move
// by one up or down or to zero, while J falls (at most 4 passes). Returns the refined J.
// Preconditions: as rdoq_row, with kept.N() = the row's length.
double refine_for_kept_samples(const DctContexts& ctx, const LevelCoding& coding, const KeptSamples& kept, double mu,
                               const double* target, const int32_t* lower, const int32_t* upper, int32_t* residual);

}  // namespace famc
