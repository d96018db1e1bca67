// The DCT stage of the decoder for one array of rows (the affine motion array, or one coordinate of
// the residuals): parses a row's syntax (paper sec. 5: predictor side information as in Fig. 2,
// coded_block_flag, significance map, UEGk levels, bypass signs) and inverts delta prediction.
#pragma once

#include <cstdint>

#include "common/cabac_decoder.h"
#include "common/delta_prediction.h"
#include "common/profile.h"
#include "common/stream_format.h"
#include "dec/decoder_observer.h"

namespace famc {
namespace detail {
class SectionTracer;
}

// The syntax elements of one row, as parsed (for traces and golden dumps).
struct DctRowSyntax {
  bool skip_flag = false;
  uint32_t p = 0;
  uint32_t f = 0;             // meaningful when p > 0
  bool coded_block_flag = false;
  int32_t residual[profile::kMaxDctLength] = {};  // after parsing, before inverse delta prediction
};

class DctArrayDecoder {
 public:
  // Preconditions: log2n <= 6, f_shift <= 5.
  DctArrayDecoder(int log2n, int f_shift, LevelCoding coding);

  // Parses row `rows_done()` and writes its quantised levels (after inverse delta prediction) to
  // `levels[0..N-1]`. On a syntax error the decoder's status is set and the row is left zero.
  void decode_row(CabacDecoder& dec, DctContexts& ctx, int32_t* levels, DctRowSyntax* syntax = nullptr);
  uint32_t rows_done() const { return history_.rows(); }
  // Reports the row's syntax elements to `tracer` (nullptr: none) as elements of array `array_id`
  // (DctArrayId).
  void set_tracer(detail::SectionTracer* tracer, int32_t array_id) {
    tracer_ = tracer;
    array_id_ = array_id;
  }

 private:
  void parse_side_info(CabacDecoder& dec, DctContexts& ctx, DctRowSyntax& s);
  void parse_coefficients(CabacDecoder& dec, DctContexts& ctx, DctRowSyntax& s);
  uint64_t mark() const;  // bit position for the tracer (0 without one)
  void report(SyntaxId id, int32_t k, int64_t value, uint64_t mark) const;

  uint32_t n_;
  int f_shift_;
  uint32_t f_max_;
  LevelCoding coding_;
  uint32_t p_prev_ = 0;
  uint32_t f_pred_;
  DeltaHistory history_;  // levels of the last 33 rows
  detail::SectionTracer* tracer_ = nullptr;
  int32_t array_id_ = 0;
};

}  // namespace famc
