#include "dec/row_transform.h"

#include "common/quantisation.h"

namespace famc {

RowTransform::RowTransform(const IdctBasis& basis) : basis_(basis) {
  for (uint32_t k = 0; k < (1u << basis.log2n); ++k) cost_[k] = idct_cost(basis.log2n, k);
}

const int32_t* RowTransform::dequantise(const int32_t* levels, uint32_t step) {
  int32_t* coeffs = coeffs_[rows_ % kHistory];
  return dequantise_row(levels, 1u << basis_.log2n, step, coeffs) ? coeffs : nullptr;
}

void RowTransform::transform(uint32_t p, uint32_t num_outputs, int64_t limit, int64_t* out) {
  const uint32_t len = 1u << basis_.log2n;
  const uint32_t slot = rows_ % kHistory;
  const int32_t* coeffs = coeffs_[slot];
  IdctSums& sums = sums_[slot];
  bool from_reference = false;
  if (p > 0) {
    const uint32_t ref = (rows_ + kHistory - p) % kHistory;
    int64_t delta[profile::kMaxDctLength];
    uint32_t changed = 0, scratch = len;  // changed coefficients; the multiplications from scratch
    for (uint32_t k = 0; k < len; ++k) {
      delta[k] = int64_t{coeffs[k]} - coeffs_[ref][k];
      changed += delta[k] != 0;
      scratch += coeffs[k] != 0 ? cost_[k] : 0;
    }
    if (changed * (len / 2) < scratch) {
      sums = sums_[ref];
      idct_add(basis_, delta, sums);
      from_reference = true;
    }
  }
  if (!from_reference) idct_sums(basis_, coeffs, sums);
  ++rows_;
  idct_outputs(sums, basis_.log2n, num_outputs, limit, out);
}

}  // namespace famc
