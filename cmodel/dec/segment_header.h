// The segment header of coder2/coder3 (docs/bitstream.md, "Segment"): n_frames_minus1,
// log2_dct_length, the three quantisation steps and the four arrays' level codings, all in bypass,
// each checked where the specification checks it (dec/segment_row_source.h).
#pragma once

#include <cstdint>

#include "common/stream_format.h"
#include "dec/segment_row_source.h"

namespace famc::detail {

// Reads the header from `section` (a section of dec/trace.h, which reports its syntax elements) into
// `fields` and `coding` (per array: motion, x, y, z residuals). expected_frames: min(S, frames left).
// On an error the engine's status is set (the first error wins) and the fields read so far are kept.
template <class S>
void read_segment_header(S& section, uint32_t expected_frames, SegmentHeaderFields& fields, LevelCoding (&coding)[4]);

}  // namespace famc::detail
