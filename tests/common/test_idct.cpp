// The integer inverse DCT: the fast evaluations (the recursive even/odd one from scratch, and the
// incremental one from an earlier row's sums plus the transform of the differences) against the
// literal matrix form (inverse_dct_matrix) and against the normative definition written out here from
// the ROM, for every length and output count, on seeded random coefficients up to the profile's
// 32-bit bound; the ROM against round(2^14 cos).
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

// A random row: sparse small, dense large, or every coefficient at the 32-bit bound.
void random_row(std::mt19937_64& rng, uint32_t len, int mode, int32_t* x) {
  for (uint32_t k = 0; k < len; ++k) {
    x[k] = 0;
    if (mode == 0 && rng() % 4) continue;
    const int64_t bound = mode == 2 ? (int64_t{1} << 31) - 1 : (mode == 0 ? 1000 : 1 << 24);
    x[k] = static_cast<int32_t>(mode == 2 ? ((rng() & 1) ? bound : -bound)
                                          : static_cast<int64_t>(rng() % (2 * bound + 1)) - bound);
  }
}

// Compares outputs field by field: the first sample that differs.
::testing::AssertionResult same_outputs(const int64_t* got, const int64_t* want, uint32_t outputs) {
  for (uint32_t n = 0; n < outputs; ++n)
    if (got[n] != want[n])
      return ::testing::AssertionFailure() << "sample " << n << ": " << got[n] << " vs " << want[n];
  return ::testing::AssertionSuccess();
}

TEST(Idct, MatrixFormEqualsTheDefinitionAndTheEvenOddEvaluationEqualsTheMatrixForm) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int log2n = 0; log2n <= 6; ++log2n) {
    const IdctBasis basis(log2n);
    const uint32_t len = 1u << log2n;
    for (int trial = 0; trial < 300; ++trial) {
      int32_t x[64];
      random_row(rng, len, trial % 3, x);
      const int64_t limit = trial % 2 ? int64_t{1} << 25 : int64_t{1} << 40;
      for (uint32_t outputs = 1; outputs <= len; ++outputs) {
        int64_t matrix[64], fast[64];
        inverse_dct_matrix(basis, x, outputs, limit, matrix);
        inverse_dct(basis, x, outputs, limit, fast);
        for (uint32_t n = 0; n < outputs; ++n)
          ASSERT_EQ(matrix[n], reference_idct_sample(x, log2n, n, limit))
              << "matrix form, N " << len << ", " << outputs << " outputs, sample " << n << ", trial " << trial << " "
              << test::seed_note(seed);
        ASSERT_TRUE(same_outputs(fast, matrix, outputs))
            << "even/odd vs matrix form, N " << len << ", " << outputs << " outputs, trial " << trial << " "
            << test::seed_note(seed);
      }
    }
  }
}

// idct_cost counts the multiplications of idct_sums: N/2 for odd k, halving for each factor 2 of k.
TEST(Idct, CostOfACoefficientIsItsMultiplications) {
  EXPECT_EQ(idct_cost(6, 0), 1u);
  EXPECT_EQ(idct_cost(6, 1), 32u);
  EXPECT_EQ(idct_cost(6, 63), 32u);
  EXPECT_EQ(idct_cost(6, 2), 16u);
  EXPECT_EQ(idct_cost(6, 12), 8u);
  EXPECT_EQ(idct_cost(6, 32), 1u);
  EXPECT_EQ(idct_cost(3, 4), 1u);
  EXPECT_EQ(idct_cost(1, 1), 1u);
  // A dense row: N/2 per odd coefficient at every stage, 1 for k = 0 and for k = N/2.
  uint32_t dense = 0;
  for (uint32_t k = 0; k < 64; ++k) dense += idct_cost(6, k);
  EXPECT_EQ(dense, 32u * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1 * 1 + 1);
}

// A chain of rows, each the previous one changed in a few coefficients (as delta prediction gives
// them): the incremental sums equal the sums from scratch and the matrix form's outputs at every row.
TEST(Idct, IncrementalSumsEqualTheSumsFromScratch) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int log2n = 0; log2n <= 6; ++log2n) {
    const IdctBasis basis(log2n);
    const uint32_t len = 1u << log2n;
    for (int chain = 0; chain < 30; ++chain) {
      int32_t x[64];
      random_row(rng, len, chain % 3, x);
      IdctSums running;
      idct_sums(basis, x, running);
      for (int step = 0; step < 20; ++step) {
        int64_t delta[64] = {};
        const int changes = 1 + static_cast<int>(rng() % 6);
        for (int c = 0; c < changes; ++c) {  // a coefficient anywhere in the 32-bit range
          const uint32_t k = static_cast<uint32_t>(rng() % len);
          delta[k] = static_cast<int64_t>(rng() % ((uint64_t{1} << 32) - 1)) - ((int64_t{1} << 31) - 1) - x[k];
        }
        idct_add(basis, delta, running);
        for (uint32_t k = 0; k < len; ++k) x[k] = static_cast<int32_t>(x[k] + delta[k]);
        IdctSums scratch;
        idct_sums(basis, x, scratch);
        const uint32_t half = len > 1 ? len / 2 : 1;
        for (uint32_t n = 0; n < half; ++n)
          ASSERT_TRUE(running.even[n] == scratch.even[n] && running.odd[n] == scratch.odd[n])
              << "N " << len << ", chain " << chain << ", row " << step << ", n " << n << ": even " << running.even[n]
              << " vs " << scratch.even[n] << ", odd " << running.odd[n] << " vs " << scratch.odd[n] << " "
              << test::seed_note(seed);
        int64_t incremental[64], matrix[64];
        idct_outputs(running, log2n, len, int64_t{1} << 30, incremental);
        inverse_dct_matrix(basis, x, len, int64_t{1} << 30, matrix);
        ASSERT_TRUE(same_outputs(incremental, matrix, len))
            << "incremental vs matrix form, N " << len << ", chain " << chain << ", row " << step << " "
            << test::seed_note(seed);
      }
    }
  }
}

}  // namespace
}  // namespace famc
