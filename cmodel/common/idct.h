// The integer inverse DCT of famc: length N = 2^log2N (1..64), one 65-entry cosine ROM for every length.
//
// Normative definition (docs/fixed_point.md):
//   T(k, n) = kCosRom[32]                   for k = 0      (2^14 / sqrt(2): the DC weight c_0)
//           = cos_q14(((2n + 1) * k * (64 / N)) mod 256)   for k >= 1
//   cos_q14(a), a in 0..255 (angle a * pi / 128): quarter-wave lookup in kCosRom[0..64] with the sign
//   of the quadrant;
//   y[n] = (sum_k X[k] * T(k, n) + (1 << 13)) >> 14     (64-bit accumulator, arithmetic shift)
//   then clipped to [-limit, limit].
// inverse_dct_matrix is that definition written out; the other functions compute the same integers
// faster (tests/common/test_idct.cpp checks them against it):
//   - even/odd halves: T(k, N-1-n) = (-1)^k T(k, n) exactly, so the sums of the even and of the odd
//     frequencies are formed for n < N/2 only and combined for both halves; and the even half is
//     itself the length-N/2 transform of the even coefficients (T_N(2j, n) = T_{N/2}(j, n)), so it is
//     evaluated the same way, recursively. Zero coefficients cost nothing.
//   - incremental: the sums are linear in X, so a row that differs from an earlier row in a few
//     coefficients is that row's sums plus the transform of the differences (the golden decoder does
//     this for delta-predicted rows).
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

// The exact sums of one row, acc[n] = sum_k X[k] * T(k, n), as even/odd halves: for n < N/2,
// even[n] = sum over even k and odd[n] over odd k, so acc[n] = even[n] + odd[n] and
// acc[N-1-n] = even[n] - odd[n]; for N = 1, even[0] = acc[0] and odd[0] = 0.
// |X| < 2^31 gives |acc| < 2^51.
struct IdctSums {
  int64_t even[32];
  int64_t odd[32];
};

// The sums of coeffs[0..N-1] (N = 2^basis.log2n), by the recursive even/odd evaluation.
void idct_sums(const IdctBasis& basis, const int32_t* coeffs, IdctSums& sums);
// Adds the sums of `delta[0..N-1]` to `sums` (the sums of X + delta from those of X): N/2
// multiplications per non-zero difference. Preconditions: |delta| < 2^32 and the entries of the
// result stay within the profile (|X + delta| < 2^31), so that no sum leaves 2^53.
void idct_add(const IdctBasis& basis, const int64_t* delta, IdctSums& sums);
// The multiplications a non-zero coefficient k costs in idct_sums: N/2 for odd k, N/4 for
// k = 2 (mod 4), ... (k is an odd frequency of the length-(N >> s) stage), 1 for k = 0; besides them
// idct_sums makes about N additions.
uint32_t idct_cost(int log2n, uint32_t k);
// y[n] = clip((acc[n] + (1 << 13)) >> 14, -limit, limit) for n < num_outputs (a short last segment
// drops the padded frames). Preconditions: 1 <= num_outputs <= 2^log2n, limit >= 0.
void idct_outputs(const IdctSums& sums, int log2n, uint32_t num_outputs, int64_t limit, int64_t* out);

// Both steps for one row: idct_sums, then idct_outputs.
void inverse_dct(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit, int64_t* out);
// The definition written out, one sum of N products per output: the reference of the tests.
void inverse_dct_matrix(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit,
                        int64_t* out);

}  // namespace famc
