// The segment syntax of coder2/coder3 (paper sec. 5; docs/bitstream.md, "Segment" and "DCT row"): the
// segment header (dec/segment_header.h), then the rows through one DctRowDecoder (dec/dct_row.h) per array,
// on two context sets (motion rows, residual rows). A row source (dec/segment_row_source.h) on a
// section of dec/trace.h, which reports its syntax elements.
#pragma once

#include <memory>

#include "common/stream_format.h"
#include "dec/dct_row.h"
#include "dec/segment_row_source.h"

namespace famc {

template <class S>
class Coder2RowSource {
 public:
  Coder2RowSource(S& section, int f_shift) : section_(section), f_shift_(f_shift) {}
  void read_header(SegmentHeaderFields& fields, uint32_t expected_frames);
  void next_row(int array, int32_t* levels, RowSideInfo& info) {
    arrays_[array]->decode_row(section_, ctx_[array == 0 ? 0 : 1], levels, info);
  }
  bool ok() const { return section_.bins().ok(); }
  void fail(ErrorId error) { section_.bins().fail(error); }

 private:
  S& section_;
  int f_shift_;
  DctContexts ctx_[2];  // motion, residual
  std::unique_ptr<DctRowDecoder> arrays_[4];
};

}  // namespace famc
