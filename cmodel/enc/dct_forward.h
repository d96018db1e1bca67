// The encoder's forward DCT, the exact (floating-point) transform that the decoder's integer inverse
// DCT (common/idct.h) inverts: X[k] = (2/N) c_k sum_n x[n] cos(pi (2n + 1) k / (2N)),
// c_0 = 1/sqrt(2), c_k = 1, so that x[n] = sum_k c_k X[k] cos(...).
#pragma once

#include <cstdint>

namespace famc {

// x has 1 <= n_in <= 2^log2n samples; they are extended to 2^log2n by the smoothest continuation (the
// frames a short segment pads, which the decoder does not output; see dct_forward.cpp).
// Writes 2^log2n coefficients.
void forward_dct(const double* x, uint32_t n_in, int log2n, double* coeffs);

}  // namespace famc
