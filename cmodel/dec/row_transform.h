// The inverse DCT stage of the golden decoder for one array of rows (common/idct.h): each row's exact
// sums, either from scratch (the recursive even/odd evaluation) or, for a delta-predicted row, as the
// sums of its reference row r - p plus the transform of the coefficients in which the two rows differ:
// whichever costs fewer multiplications (N/2 per changed coefficient, or idct_cost). Both give the same integers (the sums are exact
// and linear in the coefficients), so the outputs are those of docs/fixed_point.md.
#pragma once

#include <cstdint>

#include "common/idct.h"
#include "common/profile.h"

namespace famc {

class RowTransform {
 public:
  // Precondition: `basis` outlives the transform.
  explicit RowTransform(const IdctBasis& basis);
  // Dequantises row rows_done() of the array, X[k] = level[k] * step (common/quantisation.h), into the
  // stage's history; returns X[0..N-1], or nullptr when a coefficient exceeds the profile (the row and
  // the decode end there).
  const int32_t* dequantise(const int32_t* levels, uint32_t step);
  // Transforms that row, whose delta-prediction offset is p (0: none; else p <= min(rows_done(), 32)):
  // writes y[0..num_outputs-1], clipped to +-limit, and moves on to the next row.
  void transform(uint32_t p, uint32_t num_outputs, int64_t limit, int64_t* out);
  uint32_t rows_done() const { return rows_; }

 private:
  static constexpr uint32_t kHistory = profile::kMaxDeltaOffset + 1;
  const IdctBasis& basis_;
  uint32_t cost_[profile::kMaxDctLength];  // idct_cost of each coefficient
  uint32_t rows_ = 0;
  IdctSums sums_[kHistory];                          // of the last 33 rows, by row mod 33
  int32_t coeffs_[kHistory][profile::kMaxDctLength];
};

}  // namespace famc
