#include "common/idct.h"

namespace famc {

const int16_t kCosRom[65] = {
    16384, 16379, 16364, 16340, 16305, 16261, 16207, 16143, 16069, 15986, 15893, 15791, 15679,
    15557, 15426, 15286, 15137, 14978, 14811, 14635, 14449, 14256, 14053, 13842, 13623, 13395,
    13160, 12916, 12665, 12406, 12140, 11866, 11585, 11297, 11003, 10702, 10394, 10080, 9760,
    9434,  9102,  8765,  8423,  8076,  7723,  7366,  7005,  6639,  6270,  5897,  5520,  5139,
    4756,  4370,  3981,  3590,  3196,  2801,  2404,  2006,  1606,  1205,  804,   402,   0,
};

int32_t cos_q14(uint32_t a) {
  a &= 255;
  if (a <= 64) return kCosRom[a];
  if (a <= 128) return -kCosRom[128 - a];
  if (a <= 192) return -kCosRom[a - 128];
  return kCosRom[256 - a];
}

int32_t idct_basis(int log2n, uint32_t k, uint32_t n) {
  if (k == 0) return kCosRom[32];
  return cos_q14((2 * n + 1) * k << (6 - log2n));
}

IdctBasis::IdctBasis(int log2n_in) : log2n(log2n_in), t{} {
  const uint32_t len = 1u << log2n;
  for (uint32_t k = 0; k < len; ++k)
    for (uint32_t n = 0; n < len; ++n) t[k][n] = idct_basis(log2n, k, n);
}

void inverse_dct(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit, int64_t* out) {
  const uint32_t len = 1u << basis.log2n;
  // T(k, N-1-n) = (-1)^k T(k, n) holds exactly for the ROM basis (the lookup is symmetric), so the
  // even and odd frequencies are summed once for the first half of the outputs and combined for both
  // halves: the same integer sums as the direct formula, with half the multiplications.
  const uint32_t half = len > 1 ? len / 2 : 1;
  int64_t even[32] = {}, odd[32] = {};  // |sums| < 2^51
  for (uint32_t k = 0; k < len; ++k) {
    if (coeffs[k] == 0) continue;
    const int64_t x = coeffs[k];
    int64_t* acc = (k & 1) ? odd : even;
    for (uint32_t n = 0; n < half; ++n) acc[n] += x * basis.t[k][n];
  }
  for (uint32_t n = 0; n < num_outputs; ++n) {
    const uint32_t m = n < half ? n : len - 1 - n;
    const int64_t sum = len == 1 ? even[0] : n < half ? even[m] + odd[m] : even[m] - odd[m];
    const int64_t y = (sum + (int64_t{1} << 13)) >> 14;
    out[n] = y > limit ? limit : y < -limit ? -limit : y;
  }
}

}  // namespace famc
