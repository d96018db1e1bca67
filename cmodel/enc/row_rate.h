// The rate of one DCT row (docs/bitstream.md, "DCT row") without coding it: the Q15 bits that
// CabacRateEstimator counts for DctRowWriter::write, computed straight from the cost tables
// (common/cabac_tables.h). No virtual call per bin, and no copy of the 136 contexts per candidate:
// only the prefix contexts a row codes more than once (p, |dimRes|, the levels) are adapted on local
// copies; every other context of a row codes at most one bin, so its cost is read from its state.
// The figures equal the estimator's bit for bit (tests/enc/test_row_rate.cpp), so a planner using
// them makes the same choices as one running the writer into the estimator.
#pragma once

#include <cstdint>

#include "common/stream_format.h"

namespace famc {

// Q15 cost of UEGk(k, ucoff) of `value` with the prefix contexts ctx[0..count-1] (bin i on
// ctx[min(i, count - 1)]), which are adapted as the writer adapts them. Preconditions: count >= 1,
// value < 2^31.
uint64_t uegk_rate(ContextModel* ctx, unsigned count, unsigned k, unsigned ucoff, uint32_t value);

// The side-information state of an array before a row (DctRowWriter keeps the same).
struct RowSideState {
  uint32_t p_prev = 0;
  uint32_t f_pred = 1;
};

class RowRate {
 public:
  // Preconditions: log2n <= 6, f_shift <= 5.
  RowRate(int log2n, int f_shift);

  // Q15 cost of the side information of a row with (p, f): the skip flag, and unless skipped p,
  // |dimRes| and its sign. Preconditions: f is admissible (f - 1 a multiple of 2^f_shift, f <= f_max);
  // for p = 0, f is ignored.
  uint64_t side_info(const DctContexts& ctx, RowSideState s, uint32_t p, uint32_t f) const;

  // Q15 cost of the coefficients of a row (coded_block_flag, significance map, levels, signs) with
  // level coding `coding`. Stops counting once the cost exceeds `budget` and then returns some value
  // above it, so a caller looking for a cost below `budget` may prune. Preconditions: residual has
  // 2^log2n values, each |value| <= 2^31 - 1.
  uint64_t coefficients(const DctContexts& ctx, const LevelCoding& coding, const int32_t* residual,
                        uint64_t budget = UINT64_MAX) const;

 private:
  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
};

}  // namespace famc
