// The DCT stage of the encoder for one array of rows: delta-prediction choices (the plan) and the row
// syntax writer (paper sec. 5, the mirror of dec/dct_array_decoder).
#pragma once

#include <cstdint>
#include <vector>

#include "common/cabac_encoder.h"
#include "common/profile.h"
#include "common/stream_format.h"

namespace famc {

// A row's delta-prediction parameters and the residual they leave: level - prediction.
struct RowPlan {
  uint32_t p = 0;
  uint32_t f = 1;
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

 private:
  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
  uint32_t p_prev_ = 0;
  uint32_t f_pred_;
};

}  // namespace famc
