// The segment syntax of coder1 (paper sec. 4.3; docs/bitstream.md, "coder1 segments"): per row p and
// f - 1 in UEG0 on one context each and a significance flag per coefficient on one context; then per
// array the magnitudes |r| - 1 of all its significant coefficients as bit planes, plane by plane over
// the whole array, on one context; then their signs in bypass.
// The magnitudes follow all the rows, so this source parses the whole segment in read_header and
// hands the rows out afterwards: memory grows with the segment (software only, as nary). A row source
// (dec/segment_row_source.h) on a section of dec/trace.h, which reports its syntax elements; an array's
// magnitudes and signs once its bit planes are decoded.
#pragma once

#include <vector>

#include "common/stream_format.h"
#include "dec/delta.h"
#include "dec/segment_row_source.h"

namespace famc {

template <class S>
class Coder1RowSource {
 public:
  // motion_rows = K * 12, vertices = V.
  Coder1RowSource(S& section, uint32_t motion_rows, uint32_t vertices)
      : section_(section), dec_(section.bins()), motion_rows_(motion_rows), vertices_(vertices) {}
  void read_header(SegmentHeaderFields& fields, uint32_t expected_frames);
  void next_row(int array, int32_t* levels, RowSideInfo& info);
  bool ok() const { return dec_.ok(); }
  void fail(ErrorId error) { dec_.fail(error); }

 private:
  struct Row {
    uint8_t p, f;
    uint64_t significant;  // bit k: coefficient k is non-zero
  };
  void parse_row(int array, Coder1Contexts& ctx);
  void element(SyntaxId id, int32_t i0, int32_t i1, int32_t i2, int64_t value);
  // fn(i, row, k) for the i-th significant coefficient of array a, in stream order.
  template <class Fn>
  void for_each_significant(int a, Fn fn) const {
    size_t i = 0;
    for (size_t r = 0; r < rows_[a].size(); ++r)
      for (uint32_t k = 0; k < n_; ++k)
        if ((rows_[a][r].significant >> k) & 1) fn(i++, static_cast<int32_t>(r), static_cast<int32_t>(k));
  }

  S& section_;
  typename S::Bins& dec_;
  uint32_t motion_rows_, vertices_;
  uint64_t mark_ = 0;  // bit position before the next element's first bin
  uint32_t n_ = 1;
  std::vector<Row> rows_[4];
  std::vector<uint32_t> magnitudes_[4];
  std::vector<uint8_t> negative_[4];
  size_t next_row_[4] = {}, next_value_[4] = {};
  DeltaHistory history_[4] = {DeltaHistory(1), DeltaHistory(1), DeltaHistory(1), DeltaHistory(1)};
};

}  // namespace famc
