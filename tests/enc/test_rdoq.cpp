// Rate-distortion optimised quantisation of a row (enc/rdoq.h): the dynamic programme over the last
// position finds the same minimum as an exhaustive search over every candidate combination (all
// under its cost model: every context priced at its state), never does worse than rounding, and
// keeps the residuals within their bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "enc/rdoq.h"
#include "common/cabac_tables.h"
#include "enc/row_rate.h"
#include "random_contexts.h"
#include "test_seed.h"

namespace famc {
namespace {

// The cost model of rdoq_row, written out for a whole row: every context priced at its state.
double row_bits(const DctContexts& ctx, const LevelCoding& coding, const int32_t* r, uint32_t n) {
  double bits = 0;
  // Flags and levels priced directly from the states.
  auto b = [](const ContextModel& c, int bin) {
    return (bin == c.valMPS ? kCostMps[c.pStateIdx] : kCostLps[c.pStateIdx]) / 32768.0;
  };
  uint32_t last = n;
  for (uint32_t k = 0; k < n; ++k)
    if (r[k] != 0) last = k;
  bits += b(ctx.coded_block_flag, last != n);
  if (last == n) return bits;
  for (uint32_t k = 0; k <= last && k + 1 < n; ++k) {
    bits += b(ctx.significant_coeff_flag[k], r[k] != 0);
    if (r[k] != 0) bits += b(ctx.last_significant_coeff_flag[k], k == last);
  }
  const unsigned count = coding.two_prefix_ctx ? 2 : 1;
  for (uint32_t k = 0; k <= last; ++k) {
    if (r[k] == 0) continue;
    const uint32_t v = static_cast<uint32_t>(std::abs(r[k])) - 1;
    const uint32_t ones = std::min<uint32_t>(v, 16);
    for (uint32_t i = 0; i < ones; ++i) bits += b(ctx.abs_level_prefix[std::min(i, count - 1)], 1);
    if (v < 16) {
      bits += b(ctx.abs_level_prefix[std::min(ones, count - 1)], 0);
    } else {
      uint64_t rest = v - 16;
      unsigned k2 = coding.k, bins = 1;
      while (rest >= (uint64_t{1} << k2)) rest -= uint64_t{1} << k2, ++k2, ++bins;
      bits += bins + k2;
    }
    bits += 1;  // sign
  }
  return bits;
}

TEST(Rdoq, MatchesExhaustiveSearchAndBeatsRounding) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 3000; ++trial) {
    const uint32_t n = 1u << (rng() % 3);  // 1, 2, 4: 3^4 combinations at most
    const DctContexts ctx = test::random_contexts(rng);
    const LevelCoding coding{static_cast<uint8_t>(1 + rng() % 8), rng() % 2 == 1};
    const double mu = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    double target[4];
    int32_t lower[4], upper[4];
    for (uint32_t k = 0; k < n; ++k) {
      const double scale = rng() % 4 == 0 ? 40.0 : 2.5;
      target[k] = std::uniform_real_distribution<double>(-scale, scale)(rng);
      lower[k] = -(1 << 17), upper[k] = 1 << 17;
    }
    int32_t chosen[4];
    const RdoqResult res = rdoq_row(ctx, coding, n, mu, target, lower, upper, chosen);
    const std::string where = "trial " + std::to_string(trial) + " n " + std::to_string(n) + " " + test::seed_note(seed);

    double distortion = 0;
    for (uint32_t k = 0; k < n; ++k) distortion += (target[k] - chosen[k]) * (target[k] - chosen[k]);
    ASSERT_NEAR(res.distortion, distortion, 1e-9) << where;
    ASSERT_NEAR(res.bits, row_bits(ctx, coding, chosen, n), 1e-9) << where;

    // Every combination of {0, floor, ceil} per coefficient.
    double best = std::numeric_limits<double>::infinity();
    int32_t combo[4];
    uint32_t total = 1;
    for (uint32_t k = 0; k < n; ++k) total *= 3;
    for (uint32_t c = 0; c < total; ++c) {
      uint32_t code = c;
      for (uint32_t k = 0; k < n; ++k, code /= 3)
        combo[k] = code % 3 == 0 ? 0 : code % 3 == 1 ? static_cast<int32_t>(std::floor(target[k]))
                                                    : static_cast<int32_t>(std::ceil(target[k]));
      double d = 0;
      for (uint32_t k = 0; k < n; ++k) d += (target[k] - combo[k]) * (target[k] - combo[k]);
      best = std::min(best, d + mu * row_bits(ctx, coding, combo, n));
    }
    const double j = res.distortion + mu * res.bits;
    ASSERT_NEAR(j, best, 1e-9) << where << ": J " << j << ", exhaustive " << best;

    int32_t rounded[4];
    double d_round = 0;
    for (uint32_t k = 0; k < n; ++k) {
      rounded[k] = static_cast<int32_t>(std::nearbyint(target[k]));
      d_round += (target[k] - rounded[k]) * (target[k] - rounded[k]);
    }
    ASSERT_LE(j, d_round + mu * row_bits(ctx, coding, rounded, n) + 1e-9) << where;
  }
}

TEST(Rdoq, RespectsTheResidualBounds) {
  const uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 500; ++trial) {
    const uint32_t n = 16;
    const DctContexts ctx = test::random_contexts(rng);
    double target[16];
    int32_t lower[16], upper[16], chosen[16];
    for (uint32_t k = 0; k < n; ++k) {
      target[k] = std::uniform_real_distribution<double>(-30, 30)(rng);
      lower[k] = -static_cast<int32_t>(rng() % 20), upper[k] = static_cast<int32_t>(rng() % 20);
    }
    rdoq_row(ctx, {2, true}, n, 0.2, target, lower, upper, chosen);
    for (uint32_t k = 0; k < n; ++k) {
      ASSERT_GE(chosen[k], lower[k]) << "trial " << trial << " k " << k << " " << test::seed_note(seed);
      ASSERT_LE(chosen[k], upper[k]) << "trial " << trial << " k " << k << " " << test::seed_note(seed);
    }
  }
}

// The exact J of a padded row: the error on the n kept samples, (2 / n) sum_t E_t^2, plus mu times
// the row's exact bits.
double kept_samples_j(const DctContexts& ctx, const LevelCoding& coding, const KeptSamples& kept, double mu,
                      const double* target, const int32_t* residual) {
  double d = 0;
  for (uint32_t t = 0; t < kept.n(); ++t) {
    double e = 0;
    for (uint32_t k = 0; k < kept.N(); ++k) e += kept.at(t, k) * (target[k] - residual[k]);
    d += e * e;
  }
  int log2n = 0;
  while ((1u << log2n) < kept.N()) ++log2n;
  return 2.0 / kept.n() * d + mu * double(RowRate(log2n, 0).coefficients(ctx, coding, residual)) / 32768.0;
}

TEST(Rdoq, RefinementForKeptSamplesLowersTheExactCostAndIsExactWithoutPadding) {
  const uint64_t seed = test::test_seed(11);
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 300; ++trial) {
    const uint32_t N = 1u << (2 + rng() % 4);  // 4..32
    const uint32_t n = 1 + static_cast<uint32_t>(rng() % N);
    const DctContexts ctx = test::random_contexts(rng);
    const LevelCoding coding{static_cast<uint8_t>(1 + rng() % 8), rng() % 2 == 1};
    const double mu = std::uniform_real_distribution<double>(0.01, 0.3)(rng);
    double target[64];
    int32_t lower[64], upper[64], residual[64];
    for (uint32_t k = 0; k < N; ++k) {
      target[k] = std::uniform_real_distribution<double>(-6, 6)(rng) / (1.0 + k);
      lower[k] = -(1 << 17), upper[k] = 1 << 17;
    }
    const KeptSamples kept(n, N);
    rdoq_row(ctx, coding, N, mu, target, lower, upper, residual);
    const double before = kept_samples_j(ctx, coding, kept, mu, target, residual);
    const double after = refine_for_kept_samples(ctx, coding, kept, mu, target, lower, upper, residual);
    const std::string where = "trial " + std::to_string(trial) + " n " + std::to_string(n) + " N " +
                              std::to_string(N) + " " + test::seed_note(seed);
    ASSERT_NEAR(after, kept_samples_j(ctx, coding, kept, mu, target, residual), 1e-6) << where;
    ASSERT_LE(after, before + 1e-9) << where;
    if (n == N) {  // no padding: the kept-sample error is the coefficient error (Parseval)
      double d = 0;
      for (uint32_t k = 0; k < N; ++k) d += (target[k] - residual[k]) * (target[k] - residual[k]);
      double e = 0;
      for (uint32_t t = 0; t < n; ++t) {
        double s = 0;
        for (uint32_t k = 0; k < N; ++k) s += kept.at(t, k) * (target[k] - residual[k]);
        e += s * s;
      }
      ASSERT_NEAR(2.0 / n * e, d, 1e-9 * (1 + d)) << where;
    }
  }
}

}  // namespace
}  // namespace famc
