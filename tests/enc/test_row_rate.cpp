// The encoder's table-driven row rate (enc/row_rate.h) against the CABAC rate estimator running the
// row writer (the reference it replaces): the same Q15 cost on random rows, contexts and states.
#include <gtest/gtest.h>

#include <random>

#include "common/cabac_encoder.h"
#include "common/delta_prediction.h"
#include "enc/dct_array_encoder.h"
#include "enc/row_rate.h"
#include "random_contexts.h"
#include "test_seed.h"

namespace famc {
namespace {

// A residual row: mostly zeros and small values, sometimes large ones (the EGk suffix), sometimes empty.
void random_residual(std::mt19937_64& rng, uint32_t n, int32_t* r) {
  const int density = static_cast<int>(rng() % 5);  // 0: all zero
  for (uint32_t k = 0; k < n; ++k) {
    r[k] = 0;
    if (density == 0 || static_cast<int>(rng() % 5) >= density) continue;
    const int32_t mag = rng() % 8 == 0 ? static_cast<int32_t>(rng() % 100000) + 1 : static_cast<int32_t>(rng() % 20) + 1;
    r[k] = rng() % 2 ? -mag : mag;
  }
}

TEST(RowRate, EqualsTheEstimatorRunningTheWriter) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 20000; ++trial) {
    const int log2n = static_cast<int>(rng() % 7);
    const uint32_t n = 1u << log2n;
    const int f_shift = static_cast<int>(rng() % 6);
    const uint32_t f_max = delta_f_max(n, f_shift);
    const uint32_t steps = (f_max - 1) >> f_shift;  // f = 1 + j * 2^b, j = 0..steps
    const auto random_f = [&] { return 1 + static_cast<uint32_t>(rng() % (steps + 1)) * (1u << f_shift); };
    const DctContexts ctx = test::random_contexts(rng);
    const LevelCoding coding{static_cast<uint8_t>(1 + rng() % 8), rng() % 2 == 1};

    // The writer's state before the row: after a row with (p_prev, f_pred).
    DctRowWriter writer(log2n, f_shift);
    RowSideState state{0, f_max};
    if (rng() % 4 != 0) {
      RowPlan before;
      before.p = static_cast<uint32_t>(rng() % 33);
      before.f = random_f();
      DctContexts scratch = ctx;
      CabacRateEstimator ignored;
      writer.write(ignored, scratch, coding, before);
      state = {writer.p_prev(), writer.f_pred()};
    }
    RowPlan row;
    row.p = rng() % 3 == 0 ? state.p_prev : static_cast<uint32_t>(rng() % 33);
    row.f = row.p == 0 ? state.f_pred : (rng() % 3 == 0 ? state.f_pred : random_f());
    random_residual(rng, n, row.residual);

    DctContexts written = ctx;
    CabacRateEstimator est;
    writer.write(est, written, coding, row);
    const RowRate rate(log2n, f_shift);
    const uint64_t side = rate.side_info(ctx, state, row.p, row.f);
    const uint64_t coefficients = rate.coefficients(ctx, coding, row.residual);
    ASSERT_EQ(side + coefficients, est.cost())
        << "trial " << trial << ": n " << n << ", b " << f_shift << ", p " << row.p << ", f " << row.f << " after ("
        << state.p_prev << ", " << state.f_pred << "), k " << int{coding.k} << (coding.two_prefix_ctx ? ", two" : ", one")
        << " prefix contexts; side " << side << " + coefficients " << coefficients << " " << test::seed_note(seed);

    // With a budget the cost is exact when within it, and above it otherwise.
    const uint64_t budget = coefficients == 0 ? 0 : static_cast<uint64_t>(rng() % (2 * coefficients));
    const uint64_t bounded = rate.coefficients(ctx, coding, row.residual, budget);
    if (coefficients <= budget) {
      ASSERT_EQ(bounded, coefficients) << "trial " << trial << " " << test::seed_note(seed);
    } else {
      ASSERT_GT(bounded, budget) << "trial " << trial << " " << test::seed_note(seed);
    }
  }
}

}  // namespace
}  // namespace famc
