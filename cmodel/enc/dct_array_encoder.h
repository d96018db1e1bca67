// The DCT stage of the encoder for one array of rows: delta-prediction choices (the plan) and the row
// syntax writer (paper sec. 5, the mirror of dec/dct_row).
#pragma once

#include <cstdint>
#include <vector>

#include "common/cabac_encoder.h"
#include "common/profile.h"
#include "common/stream_format.h"
#include "enc/row_rate.h"

namespace famc {

// A row's delta-prediction parameters and the residual they leave: level - prediction.
struct RowPlan {
  uint32_t p = 0;
  uint32_t f = 1;
  // Code the row with skip_flag = 0 even when it repeats the skip candidate (legal syntax the encoder
  // never writes; the conformance stress generator does).
  bool explicit_skip = false;
  int32_t residual[profile::kMaxDctLength] = {};
};

// Chooses (p, f) for every row by the sum of absolute residuals (the original FAMC encoder's rule):
// p in 0..min(row, max_p), f - 1 a multiple of 2^b; on a tie the skip candidate (the previous row's
// parameters), then smaller p, then smaller f. `levels` holds rows * 2^log2n quantised levels.
// Preconditions: max_p <= profile::kMaxDeltaOffset, log2n <= 6, f_shift <= 5.
std::vector<RowPlan> plan_rows_sad(const std::vector<int32_t>& levels, uint32_t rows, int log2n, int f_shift,
                                   uint32_t max_p);

// The coding parameters of an array's levels with the fewest estimated bits: k in 1..8 and one or
// two prefix contexts (paper sec. 5.3), estimated with the CABAC rate estimator on fresh contexts.
LevelCoding choose_level_coding(const std::vector<RowPlan>& rows, int log2n);

// Writes rows one by one, keeping the side-information state (p_prev, f_pred) the decoder keeps.
class DctRowWriter {
 public:
  DctRowWriter(int log2n, int f_shift);
  void write(BinEncoder& enc, DctContexts& ctx, const LevelCoding& coding, const RowPlan& row);
  uint32_t f_pred() const { return f_pred_; }
  uint32_t p_prev() const { return p_prev_; }

 private:
  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
  uint32_t p_prev_ = 0;
  uint32_t f_pred_;
};

// Paper sec. 6 (coder3): chooses (p, f) per row by the estimated bits of the whole row (side
// information, coded_block_flag, significance map, levels, signs) under the current context states,
// over a restricted candidate set: the skip candidate (previous row's p and f), p = 0, and for every
// p in 1..min(row, max_p) two values of f: the predicted f_pred (dimRes = 0, the cheapest side
// information) and the f with the smallest sum of absolute residuals for that p; with p_candidates
// > 0 only for the p_candidates values of p with the smallest such sums. Costs come from
// RowRate (the estimator's exact figures); a candidate is abandoned as soon as it cannot be cheaper
// than the best so far. The chosen row is then "coded" into the estimator, so the contexts evolve
// exactly as the writer's will: rows must be planned in the writer's order.
class RateRowPlanner {
 public:
  RateRowPlanner(int log2n, int f_shift, uint32_t max_p, LevelCoding coding, uint32_t p_candidates = 0);
  // Plans row `row` of `levels` (rows * 2^log2n, row-major) and updates `ctx` as writing it would:
  // choose() then commit().
  RowPlan plan(const std::vector<int32_t>& levels, uint32_t row, DctContexts& ctx);
  // The cheapest candidate for row `row` (the contexts and the state unchanged). Precondition: the
  // rows before it were committed in order.
  RowPlan choose(const std::vector<int32_t>& levels, uint32_t row, const DctContexts& ctx) const;
  // Codes `row` (a choice, possibly with its residual changed, e.g. by rdoq_row) into `ctx` and the
  // side-information state.
  void commit(const RowPlan& row, DctContexts& ctx);

 private:
  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
  uint32_t max_p_;
  uint32_t p_candidates_;
  LevelCoding coding_;
  RowRate rate_;
  DctRowWriter writer_;  // the side-information state the writer will have
};

}  // namespace famc
