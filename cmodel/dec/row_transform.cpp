#include "dec/row_transform.h"

namespace famc {

void RowTransform::transform(const int32_t* coeffs, uint32_t p, uint32_t num_outputs, int64_t limit, int64_t* out) {
  const uint32_t len = 1u << basis_.log2n;
  const uint32_t slot = rows_ % kHistory;
  IdctSums& sums = sums_[slot];
  bool from_reference = false;
  if (p > 0) {
    const uint32_t ref = (rows_ + kHistory - p) % kHistory;
    int64_t delta[profile::kMaxDctLength];
    uint32_t changed = 0, nonzero = 0;
    for (uint32_t k = 0; k < len; ++k) {
      delta[k] = int64_t{coeffs[k]} - coeffs_[ref][k];
      changed += delta[k] != 0;
      nonzero += coeffs[k] != 0;
    }
    if (changed < nonzero) {
      sums = sums_[ref];
      idct_add(basis_, delta, sums);
      from_reference = true;
    }
  }
  if (!from_reference) idct_sums(basis_, coeffs, sums);
  for (uint32_t k = 0; k < len; ++k) coeffs_[slot][k] = coeffs[k];
  ++rows_;
  idct_outputs(sums, basis_.log2n, num_outputs, limit, out);
}

}  // namespace famc
