// The DCT row of coder2/coder3 (docs/bitstream.md, "DCT row"; paper sec. 5) for one array of rows (the
// affine motion array, or one coordinate of the residuals): parses a row's syntax (the delta-prediction
// side information as in Fig. 2, coded_block_flag, significance map, UEGk levels, bypass signs) and
// hands its residual to the inverse delta prediction (dec/delta.h).
#pragma once

#include <cstdint>

#include "common/profile.h"
#include "common/stream_format.h"
#include "dec/delta.h"
#include "dec/segment_row_source.h"

namespace famc {

class DctRowDecoder {
 public:
  // Preconditions: log2n <= 6, f_shift <= 5. array_id (DctArrayId) names the array in reports.
  DctRowDecoder(int log2n, int f_shift, LevelCoding coding, int32_t array_id);

  // Parses row `rows_done()` from `section` (a section of dec/trace.h: NoTrace::Section, or
  // Trace::Section or ParseTrace::Section, which report the row's syntax elements) and writes its quantised levels (after
  // inverse delta prediction) to `levels[0..N-1]` and its (p, f) to `info`. On a syntax error the
  // engine's status is set and the row is left zero.
  template <class S>
  void decode_row(S& section, DctContexts& ctx, int32_t* levels, RowSideInfo& info);
  uint32_t rows_done() const { return history_.rows(); }

 private:
  template <class S>
  void parse_side_info(S& section, typename S::Bins& dec, DctContexts& ctx, RowSideInfo& info);
  template <class S>
  void parse_coefficients(S& section, typename S::Bins& dec, DctContexts& ctx, int32_t* residual);

  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
  LevelCoding coding_;
  int32_t array_id_;
  uint32_t p_prev_ = 0;
  uint32_t f_pred_;
  DeltaHistory history_;  // levels of the last 33 rows
};

}  // namespace famc
