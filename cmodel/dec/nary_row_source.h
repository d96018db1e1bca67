// The segment syntax of the nary configuration (docs/bitstream.md, "nary segments"): the whole segment
// coded with the N-ary adaptive arithmetic coder of common/range_coder.h: the header fields as
// equiprobable bits, then per row p, f - 1 (when p > 0) and the 2^log2N coefficient residuals, each a
// symbol of an adaptive model (one set of models for the motion rows, one for the residual rows).
#pragma once

#include "common/range_coder.h"
#include "common/stream_format.h"
#include "dec/delta.h"
#include "dec/segment_row_source.h"

namespace famc {

// A row source (dec/segment_row_source.h).
class NaryRowSource {
 public:
  explicit NaryRowSource(RangeDecoder& dec) : dec_(dec) {}
  void read_header(SegmentHeaderFields& fields, uint32_t expected_frames);
  void next_row(int array, int32_t* levels, RowSideInfo& info);
  bool ok() const { return dec_.ok(); }
  Status status() const { return dec_.status(); }
  void fail(ErrorId error) { dec_.fail(error); }

 private:
  RangeDecoder& dec_;
  uint32_t n_ = 1;
  NaryModels models_[2];  // motion, residual
  DeltaHistory history_[4] = {DeltaHistory(1), DeltaHistory(1), DeltaHistory(1), DeltaHistory(1)};
};

}  // namespace famc
