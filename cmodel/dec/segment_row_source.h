// A segment's entropy decoding, as the reconstruction sees it: the segment header fields, then the
// quantised levels of every row (after inverse delta prediction) in stream order: the K * 12 motion
// rows (array 0), then x, y, z (arrays 1..3) of each coded vertex. One implementation per
// entropy_coder: coder2/coder3 (CABAC, paper sec. 5), coder1 (CABAC, sec. 4), nary (N-ary coder).
#pragma once

#include <cstdint>

#include "common/profile.h"
#include "common/status.h"

namespace famc {

struct SegmentHeaderFields {
  uint32_t num_frames = 0;
  int log2_dct_length = 0;
  uint32_t step[3] = {0, 0, 0};  // D rows, b rows, residual rows
};

// The delta-prediction parameters a row was coded with (for the observer).
struct RowSideInfo {
  uint32_t p = 0;
  uint32_t f = 0;
};

class SegmentRowSource {
 public:
  virtual ~SegmentRowSource() = default;
  // Reads the header fields, making the checks of docs/bitstream.md where the specification puts them
  // (the frame count and DCT length right after log2_dct_length, each step as it is read), so that the
  // first error is the same whatever comes after. expected_frames: min(segment_frames, frames left).
  virtual void read_header(SegmentHeaderFields& fields, uint32_t expected_frames) = 0;
  // Precondition: read_header was called. On an error the status is set and the row is zero.
  virtual void next_row(int array, int32_t* levels, RowSideInfo& info) = 0;
  virtual Status status() const = 0;
  virtual void fail(ErrorId error) = 0;  // the first error wins
  bool ok() const { return status().ok(); }

 protected:
  void check_frames(uint32_t n, int log2n, uint32_t expected) {
    if (ok() && (n != expected || log2n > profile::kMaxLog2DctLength || (1u << log2n) < n))
      fail(ErrorId::segment_frame_count);
  }
  void check_step(uint32_t step) {
    if (ok() && step == 0) fail(ErrorId::step_zero);
  }
};

}  // namespace famc
