// Properties of the H.264 tables that follow from the design of the state machine (Marpe et al. 2003,
// sec. III.C), and an independent re-derivation of the rate estimator's cost tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/cabac_tables.h"
#include "common/context_model.h"

namespace famc {
namespace {

double p_lps(int state) {
  const double alpha = std::pow(0.01875 / 0.5, 1.0 / 63.0);
  return 0.5 * std::pow(alpha, state);
}

TEST(CabacTables, TransIdxMpsStepsUpToState62) {
  for (int s = 0; s < 62; ++s) EXPECT_EQ(kTransIdxMps[s], s + 1) << s;
  EXPECT_EQ(kTransIdxMps[62], 62);
  EXPECT_EQ(kTransIdxMps[63], 63);
}

TEST(CabacTables, TransIdxLpsIsMonotoneAndFollowsTheProbabilityUpdate) {
  // After an LPS the LPS probability becomes alpha * p + (1 - alpha); the table holds a nearby state
  // (the standard's table was tuned, so allow one state of difference).
  const double alpha = std::pow(0.01875 / 0.5, 1.0 / 63.0);
  for (int s = 1; s < 63; ++s) {
    EXPECT_LE(kTransIdxLps[s - 1], kTransIdxLps[s]) << s;
    EXPECT_LT(kTransIdxLps[s], s) << s;
    const double next = std::log((alpha * p_lps(s) + 1 - alpha) / 0.5) / std::log(alpha);
    EXPECT_LE(std::fabs(next - kTransIdxLps[s]), 1.5) << s;
  }
  EXPECT_EQ(kTransIdxLps[0], 0);
  EXPECT_EQ(kTransIdxLps[63], 63);
}

TEST(CabacTables, RangeTabLpsApproximatesProbabilityTimesRange) {
  // rangeTabLPS[s][q] ~ p_LPS(s) * (quarter q's representative range 288 + 64 q), within 4 %,
  // monotone in both directions. In the first quarter the LPS range is clipped to 128, half the
  // smallest range of that quarter (states 0..2).
  for (int s = 0; s < 63; ++s) {
    for (int q = 0; q < 4; ++q) {
      if (s > 0) {
        const double ideal = q == 0 ? std::min(128.0, p_lps(s) * 288) : p_lps(s) * (288 + 64 * q);
        EXPECT_NEAR(kRangeTabLps[s][q], ideal, 0.04 * ideal + 1.0) << s << "," << q;
        EXPECT_LE(kRangeTabLps[s][q], kRangeTabLps[s - 1][q]) << s << "," << q;
      }
      if (q > 0) {
        EXPECT_GT(kRangeTabLps[s][q], kRangeTabLps[s][q - 1]) << s << "," << q;
      }
    }
  }
  for (int q = 0; q < 4; ++q) EXPECT_EQ(kRangeTabLps[63][q], 2);  // terminate: range - 2
}

TEST(CabacTables, CostTablesAreTheRoundedEntropyOfEachState) {
  for (int s = 0; s < 64; ++s) {
    const double p = p_lps(s < 63 ? s : 62);
    EXPECT_EQ(kCostLps[s], std::lround(-std::log2(p) * 32768.0)) << s;
    EXPECT_EQ(kCostMps[s], std::lround(-std::log2(1.0 - p) * 32768.0)) << s;
  }
}

TEST(ContextModel, InitRuleMapsPreCtxState) {
  EXPECT_EQ(ContextModel::from_init(64), (ContextModel{0, 1}));
  EXPECT_EQ(ContextModel::from_init(63), (ContextModel{0, 0}));
  EXPECT_EQ(ContextModel::from_init(1), (ContextModel{62, 0}));
  EXPECT_EQ(ContextModel::from_init(126), (ContextModel{62, 1}));
  EXPECT_EQ(ContextModel::from_init(100), (ContextModel{36, 1}));
}

}  // namespace
}  // namespace famc
