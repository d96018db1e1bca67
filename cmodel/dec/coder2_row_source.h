// The segment syntax of coder2/coder3 (paper sec. 5; docs/bitstream.md, "Segment" and "DCT row"): the
// header fields and four level codings in bypass, then the rows through one DctArrayDecoder per array,
// on two context sets (motion rows, residual rows). Reports its syntax elements to a tracer if given.
#pragma once

#include <memory>

#include "common/cabac_decoder.h"
#include "common/stream_format.h"
#include "dec/dct_array_decoder.h"
#include "dec/segment_row_source.h"

namespace famc {

class Coder2RowSource final : public SegmentRowSource {
 public:
  Coder2RowSource(CabacDecoder& dec, int f_shift, detail::SectionTracer* tracer) : dec_(dec), f_shift_(f_shift), tracer_(tracer) {}
  void read_header(SegmentHeaderFields& fields, uint32_t expected_frames) override;
  void next_row(int array, int32_t* levels, RowSideInfo& info) override;
  Status status() const override { return dec_.status(); }
  void fail(ErrorId error) override { dec_.fail(error); }

 private:
  CabacDecoder& dec_;
  int f_shift_;
  detail::SectionTracer* tracer_;
  DctContexts ctx_[2];  // motion, residual
  std::unique_ptr<DctArrayDecoder> arrays_[4];
};

}  // namespace famc
