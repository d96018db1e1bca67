// The integer inverse DCT of famc: length N = 2^log2N (1..64), one 65-entry cosine ROM for every length.
//
// Normative definition (docs/fixed_point.md):
//   T(k, n) = kCosRom[32]                   for k = 0      (2^14 / sqrt(2): the DC weight c_0)
//           = cos_q14(((2n + 1) * k * (64 / N)) mod 256)   for k >= 1
//   cos_q14(a), a in 0..255 (angle a * pi / 128): quarter-wave lookup in kCosRom[0..64] with the sign
//   of the quadrant;
//   y[n] = (sum_k X[k] * T(k, n) + (1 << 13)) >> 14     (64-bit accumulator, arithmetic shift)
//   then clipped to [-limit, limit].
// The matching forward transform (encoder, enc/dct_forward.h) is X[k] = (2/N) c_k sum_n x[n] cos(...),
// c_0 = 1/sqrt(2), c_k = 1: an orthogonal basis where every coefficient carries the same energy.
#pragma once

#include <cstdint>

namespace famc {

// kCosRom[i] = round(2^14 * cos(i * pi / 128)), i = 0..64: 65 words of 15 bits.
extern const int16_t kCosRom[65];

// cos(a * pi / 128) in Q14 for any a (taken mod 256).
int32_t cos_q14(uint32_t a);

// Basis value T(k, n) of a length-2^log2n inverse DCT. Preconditions: log2n <= 6, k, n < 2^log2n.
int32_t idct_basis(int log2n, uint32_t k, uint32_t n);

// The basis of one length expanded from the ROM: T(k, n) for k, n < 2^log2n (what a hardware
// implementation would address in the ROM directly; the C model tabulates it once per segment).
struct IdctBasis {
  explicit IdctBasis(int log2n);
  int log2n;
  int32_t t[64][64];  // [k][n]
};

// y[n] for n < num_outputs from coefficients X[0..2^log2n - 1]; |X| < 2^31 gives |sum| < 2^51.
// Only the first num_outputs samples are produced (a short last segment drops the padded frames).
// Zero coefficients are skipped, which does not change the result.
// Preconditions: num_outputs <= 2^basis.log2n, limit >= 0.
void inverse_dct(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit, int64_t* out);

}  // namespace famc
