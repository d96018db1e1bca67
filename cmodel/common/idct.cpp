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

namespace {

// The odd frequencies of the length-M transform (M = N >> s) of x[0], x[2^s], x[2 * 2^s], ...: for
// n < M/2, odd[n] = sum over odd j < M of x[j * 2^s] * T_M(j, n), with T_M(j, n) = T_N(j * 2^s, n).
void odd_sums(const IdctBasis& b, const int32_t* x, int s, uint32_t half, int64_t* odd) {
  for (uint32_t n = 0; n < half; ++n) odd[n] = 0;
  for (uint32_t j = 1; j < 2 * half; j += 2) {
    const int64_t v = x[j << s];
    if (v == 0) continue;
    const int32_t* t = b.t[j << s];
    for (uint32_t n = 0; n < half; ++n) odd[n] += v * t[n];
  }
}

// acc[n], n < M = N >> s, of the length-M transform of x[0], x[2^s], ...: its even half is the
// length-M/2 transform of the even ones, recursively.
void full_sums(const IdctBasis& b, const int32_t* x, int s, int64_t* acc) {
  const uint32_t m = (1u << b.log2n) >> s;
  if (m == 1) {
    acc[0] = int64_t{x[0]} * b.t[0][0];
    return;
  }
  const uint32_t half = m / 2;
  int64_t even[32], odd[32];
  full_sums(b, x, s + 1, even);
  odd_sums(b, x, s, half, odd);
  for (uint32_t n = 0; n < half; ++n) {
    acc[n] = even[n] + odd[n];
    acc[m - 1 - n] = even[n] - odd[n];
  }
}

int64_t round_and_clip(int64_t acc, int64_t limit) {
  const int64_t y = (acc + (int64_t{1} << 13)) >> 14;
  return y > limit ? limit : y < -limit ? -limit : y;
}

}  // namespace

void idct_sums(const IdctBasis& basis, const int32_t* coeffs, IdctSums& sums) {
  if (basis.log2n == 0) {
    sums.even[0] = int64_t{coeffs[0]} * basis.t[0][0];
    sums.odd[0] = 0;
    return;
  }
  full_sums(basis, coeffs, 1, sums.even);
  odd_sums(basis, coeffs, 0, (1u << basis.log2n) / 2, sums.odd);
}

void idct_add(const IdctBasis& basis, const int64_t* delta, IdctSums& sums) {
  const uint32_t len = 1u << basis.log2n;
  const uint32_t half = len > 1 ? len / 2 : 1;
  for (uint32_t k = 0; k < len; ++k) {
    if (delta[k] == 0) continue;
    const int64_t v = delta[k];
    const int32_t* t = basis.t[k];
    int64_t* acc = (k & 1) ? sums.odd : sums.even;
    for (uint32_t n = 0; n < half; ++n) acc[n] += v * t[n];
  }
}

uint32_t idct_cost(int log2n, uint32_t k) {
  if (k == 0) return 1;
  uint32_t m = 1u << log2n;  // k = odd * 2^s is an odd frequency of the length-(N >> s) stage
  for (; (k & 1) == 0; k >>= 1) m >>= 1;
  return m / 2;
}

void idct_outputs(const IdctSums& sums, int log2n, uint32_t num_outputs, int64_t limit, int64_t* out) {
  const uint32_t len = 1u << log2n;
  if (len == 1) {
    out[0] = round_and_clip(sums.even[0], limit);
    return;
  }
  const uint32_t half = len / 2;
  const uint32_t first = num_outputs < half ? num_outputs : half;
  for (uint32_t n = 0; n < first; ++n) out[n] = round_and_clip(sums.even[n] + sums.odd[n], limit);
  for (uint32_t n = half; n < num_outputs; ++n) {
    const uint32_t m = len - 1 - n;
    out[n] = round_and_clip(sums.even[m] - sums.odd[m], limit);
  }
}

void inverse_dct(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit, int64_t* out) {
  IdctSums sums;
  idct_sums(basis, coeffs, sums);
  idct_outputs(sums, basis.log2n, num_outputs, limit, out);
}

void inverse_dct_matrix(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit,
                        int64_t* out) {
  const uint32_t len = 1u << basis.log2n;
  for (uint32_t n = 0; n < num_outputs; ++n) {
    int64_t acc = 0;
    for (uint32_t k = 0; k < len; ++k) acc += int64_t{coeffs[k]} * basis.t[k][n];
    out[n] = round_and_clip(acc, limit);
  }
}

}  // namespace famc
