// A segment's entropy decoding, as the reconstruction sees it: the segment header fields, then the
// quantised levels of every row (after inverse delta prediction) in stream order: the K * 12 motion
// rows (array 0), then x, y, z (arrays 1..3) of each coded vertex. One row source per entropy_coder:
// coder2/coder3 (CABAC, paper sec. 5), coder1 (CABAC, sec. 4), nary (N-ary coder). Each has
//
//   void read_header(SegmentHeaderFields& fields, uint32_t expected_frames);
//     Reads the header fields, making the checks of docs/bitstream.md where the specification puts
//     them (the frame count and DCT length right after log2_dct_length, each step as it is read), so
//     that the first error is the same whatever comes after. expected_frames: min(S, frames left).
//   void next_row(int array, int32_t* levels, RowSideInfo& info);
//     Precondition: read_header was called. On an error the status is set and the row is zero.
//   bool ok() const; void fail(ErrorId error);  // the first error wins
//
// and the segment decoder (dec/segment_decoder.cpp) is a template on it: no virtual call per row.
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

// The checks of the segment header, on the row source's decoder `dec`.
template <class D>
void check_segment_frames(D& dec, uint32_t n, int log2n, uint32_t expected) {
  if (dec.ok() && (n != expected || log2n > profile::kMaxLog2DctLength || (1u << log2n) < n))
    dec.fail(ErrorId::segment_frame_count);
}
template <class D>
void check_segment_step(D& dec, uint32_t step) {
  if (dec.ok() && step == 0) dec.fail(ErrorId::step_zero);
}

}  // namespace famc
