// The integer inverse DCT: the production routine (even/odd symmetric evaluation, zero skipping)
// against the normative definition written out directly, for every length and output count, on
// seeded random coefficients up to the profile's 32-bit bound; the ROM against round(2^14 cos).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/idct.h"
#include "test_seed.h"

namespace famc {
namespace {

// docs/fixed_point.md, "Inverse DCT", literally.
int64_t reference_idct_sample(const int32_t* x, int log2n, uint32_t n, int64_t limit) {
  int64_t acc = 0;
  for (uint32_t k = 0; k < (1u << log2n); ++k) acc += int64_t{x[k]} * idct_basis(log2n, k, n);
  const int64_t y = (acc + (int64_t{1} << 13)) >> 14;
  return y > limit ? limit : y < -limit ? -limit : y;
}

TEST(Idct, CosRomIsRoundedCosine) {
  for (int i = 0; i <= 64; ++i) EXPECT_EQ(kCosRom[i], std::lround(16384.0 * std::cos(i * std::acos(-1.0) / 128))) << i;
}

TEST(Idct, ProductionEqualsTheDirectDefinitionForEveryLength) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int log2n = 0; log2n <= 6; ++log2n) {
    const IdctBasis basis(log2n);
    const uint32_t len = 1u << log2n;
    for (int trial = 0; trial < 300; ++trial) {
      int32_t x[64] = {};
      const int mode = trial % 3;  // sparse small, dense large, extremes
      for (uint32_t k = 0; k < len; ++k) {
        if (mode == 0 && rng() % 4) continue;
        const int64_t bound = mode == 2 ? (int64_t{1} << 31) - 1 : (mode == 0 ? 1000 : 1 << 24);
        x[k] = static_cast<int32_t>(mode == 2 ? ((rng() & 1) ? bound : -bound)
                                              : static_cast<int64_t>(rng() % (2 * bound + 1)) - bound);
      }
      const int64_t limit = trial % 2 ? int64_t{1} << 25 : int64_t{1} << 40;
      for (uint32_t outputs = 1; outputs <= len; ++outputs) {
        int64_t y[64];
        inverse_dct(basis, x, outputs, limit, y);
        for (uint32_t n = 0; n < outputs; ++n)
          ASSERT_EQ(y[n], reference_idct_sample(x, log2n, n, limit))
              << "N " << len << ", " << outputs << " outputs, sample " << n << ", trial " << trial << " "
              << test::seed_note(seed);
      }
    }
  }
}

}  // namespace
}  // namespace famc
