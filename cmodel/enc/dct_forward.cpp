#include "enc/dct_forward.h"

#include <cmath>

namespace famc {

void forward_dct(const double* x, uint32_t n_in, int log2n, double* coeffs) {
  const uint32_t len = 1u << log2n;
  const double pi = std::acos(-1.0);
  for (uint32_t k = 0; k < len; ++k) {
    double acc = 0;
    for (uint32_t n = 0; n < len; ++n) {
      const double v = x[n < n_in ? n : n_in - 1];
      acc += v * std::cos(pi * (2.0 * n + 1.0) * k / (2.0 * len));
    }
    coeffs[k] = acc * (2.0 / len) * (k == 0 ? std::sqrt(0.5) : 1.0);
  }
}

}  // namespace famc
