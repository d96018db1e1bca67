// Compression sanity that can fail: the arithmetic coder against the entropy bound on a stationary
// source, and the rate estimator against the real coded size.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/cabac_encoder.h"
#include "test_seed.h"

namespace famc {
namespace {

TEST(CabacCompression, BernoulliSourceNearItsBoundsAndEstimatorWithinOnePercent) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution source(0.05);
  constexpr size_t kBins = 1000000;
  std::vector<uint8_t> bins(kBins);
  size_t ones = 0;
  for (auto& b : bins) ones += b = source(rng);

  std::vector<uint8_t> out;
  CabacWriter writer(out);
  CabacRateEstimator estimator;
  ContextModel wctx = ContextModel::from_init(kEquiprobableInit), ectx = wctx;
  // The ideal code length of the adaptive model: -log2 of the probability the context's state gives
  // each bin at coding time, in double precision from the state formula (not the Q15 cost table).
  const double alpha = std::pow(0.01875 / 0.5, 1.0 / 63.0);
  double model_bits = 0;
  for (uint8_t b : bins) {
    const double p_lps = 0.5 * std::pow(alpha, wctx.pStateIdx);
    model_bits -= std::log2(b == wctx.valMPS ? 1 - p_lps : p_lps);
    writer.encode_decision(wctx, b);
    estimator.encode_decision(ectx, b);
  }
  writer.encode_terminate(1);

  // The bound for this realisation: n * H(k/n), k the number of ones drawn.
  const double p = static_cast<double>(ones) / kBins;
  const double entropy_bits = kBins * (-p * std::log2(p) - (1 - p) * std::log2(1 - p));
  const double coded_bits = 8.0 * static_cast<double>(out.size());
  const double estimated_bits = std::ldexp(static_cast<double>(estimator.cost()), -kCostFracBits);
  std::cout << "entropy " << entropy_bits << " bits, adaptive-model ideal " << model_bits
            << " bits, coded " << coded_bits << " bits (" << 100.0 * (coded_bits / model_bits - 1)
            << " % above the model, " << 100.0 * (coded_bits / entropy_bits - 1)
            << " % above the entropy), estimated " << estimated_bits << " bits\n";
  // The arithmetic coder against the bound of the probabilities it was given: within 3 %.
  EXPECT_LE(coded_bits, model_bits * 1.03) << test::seed_note(seed);
  // Against the source entropy: the H.264 state machine adapts with a window of about 20 bins
  // (alpha = 0.949), so on p = 0.05 its estimates are noisy and cost about 5 % (docs/cabac.md);
  // 7 % would mean a broken estimator.
  EXPECT_GE(coded_bits, entropy_bits * 0.999) << test::seed_note(seed);
  EXPECT_LE(coded_bits, entropy_bits * 1.07) << test::seed_note(seed);
  EXPECT_NEAR(estimated_bits, coded_bits, 0.01 * coded_bits) << test::seed_note(seed);
  EXPECT_EQ(wctx, ectx);
}

TEST(CabacCompression, BypassBinsCostOneBitEach) {
  std::vector<uint8_t> out;
  CabacWriter writer(out);
  std::mt19937_64 rng(test::test_seed());
  for (int i = 0; i < 80000; ++i) writer.encode_bypass(static_cast<int>(rng() & 1));
  writer.encode_terminate(1);
  EXPECT_NEAR(static_cast<double>(out.size()), 10000.0, 3.0);
}

}  // namespace
}  // namespace famc
