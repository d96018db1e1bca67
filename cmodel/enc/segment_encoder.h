// One temporal segment of the stream (docs/bitstream.md, "Segment"): the affine motion rows and the
// residual rows of its frames, quantised, delta predicted and written, with the decoder's own
// reconstruction (closed loop). Segments share nothing but the stream-wide model, so they are
// encoded independently (and in parallel, enc/parallel.h).
#pragma once

#include <cstdint>
#include <vector>

#include "common/stream_format.h"
#include "enc/affine_fit.h"
#include "enc/encoder.h"
#include "enc/section_writer.h"

namespace famc {

// What the segments of one stream share, all in coded vertex order.
struct SegmentSource {
  const StreamHeader* header = nullptr;
  const EncoderConfig* config = nullptr;
  const SkinningSyntax* skinning = nullptr;               // K, centres, neighbours, weights
  const std::vector<std::vector<Affine>>* affines = nullptr;  // affines[k][frame], every frame
  const GridFrames* target = nullptr;                     // the input on the grid, frames 0..F
};

struct EncodedSegment {
  std::vector<uint8_t> payload;  // the section, without its byte count
  SectionBits bits;
  GridFrames reconstruction;  // its n frames, as every decoder outputs them
  double distortion = 0;      // squared error of the reconstruction against the target, grid units
};

// Encodes segment s. Preconditions: s < header->num_segments(); the source's pointers are set and
// consistent with the header (V vertices, F + 1 frames, K = skinning->num_clusters clusters).
EncodedSegment encode_segment(const SegmentSource& source, uint32_t s);

}  // namespace famc
