// A temporal segment (docs/bitstream.md, "Segment" and "Decoding process", step 3): its section's
// entropy decoding through the row source of the stream's entropy_coder (dec/segment_row_source.h:
// coder2/coder3 and coder1 in CABAC framing, nary without), then per row the dequantisation and the
// inverse DCT (dec/row_transform.h), the affine motion of every cluster, and per vertex the skinned
// prediction and the reconstruction (common/skinning_prediction.h).
#pragma once

#include <cstdint>

#include "common/status.h"
#include "dec/decoder.h"

namespace famc::detail {

// Decodes segment `index` from its section `b` into `out`, with `buffers` for the segment's motion.
// T: a trace policy of dec/trace.h (instantiated for NoTrace, Trace, ParseTrace; ParseTrace parses
// only and leaves out.positions empty). Precondition: index < start.header.num_segments().
template <class T>
Status decode_segment(const StreamStart& start, SegmentDecoder::Buffers& buffers, const SectionBytes& b,
                      uint32_t index, SegmentOutput& out, T& trace);

}  // namespace famc::detail
