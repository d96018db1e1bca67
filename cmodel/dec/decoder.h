// The famc golden decoder (C model): fixed point only, streaming, bounded memory.
//
// It reads a stream through a ByteSource, byte by byte, and hands its output to a DecoderSink
// section by section: the header, the I mesh, then each temporal segment's reconstructed positions.
// Everything is in coded vertex order; the I mesh section carries the permutation back to the user's
// order (ImeshOutput::coded_to_original).
//
// Memory: O(V + T + K * 12 * 64 + V * 64 * 3) words, sized from the validated header (docs/bitstream.md,
// "Decoder memory"); it does not grow with the number of segments.
// Errors: decode() returns the first error (code and message); it never throws, never reads out of
// bounds and always terminates, for any input bytes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/byte_source.h"
#include "common/skinning_prediction.h"
#include "common/status.h"
#include "common/stream_format.h"
#include "dec/decoder_observer.h"

namespace famc {

struct ImeshOutput {
  std::vector<uint32_t> coded_to_original;    // V entries: a permutation (identity when not coded)
  std::vector<std::array<uint16_t, 3>> positions;  // V grid positions, coded order
  std::vector<std::array<uint32_t, 3>> triangles;  // coded vertex indices
};

struct SkinningOutput {
  uint32_t num_clusters = 1;
  std::vector<uint8_t> cluster_of_vertex;           // coded order
  std::vector<std::array<int32_t, 3>> centres;      // per cluster, grid units
  std::vector<std::vector<uint8_t>> neighbours;     // per cluster, adjacent cluster indices
  std::vector<uint8_t> eta;                         // per vertex
  // Per vertex: the weight of each neighbour of its cluster (empty when eta = 0); the own cluster's
  // weight is 2^Qw minus their sum.
  std::vector<std::vector<uint16_t>> neighbour_weights;
};

struct SegmentOutput {
  uint32_t index = 0;
  uint32_t first_frame = 1;  // P frame number of the segment's first frame (the I mesh is frame 0)
  uint32_t num_frames = 0;
  int log2_dct_length = 0;
  // positions[t * V + v]: grid position of coded vertex v at frame first_frame + t.
  std::vector<std::array<uint16_t, 3>> positions;
};

class DecoderSink {
 public:
  virtual ~DecoderSink() = default;
  virtual void on_header(const StreamHeader&) {}
  virtual void on_imesh(const ImeshOutput&) {}
  virtual void on_skinning(const SkinningOutput&) {}
  virtual void on_segment(const SegmentOutput&) {}
};

// Decodes a whole stream. The sink's data references are valid only during each call.
// `observer` (optional, dec/decoder_observer.h) is told every syntax element, bin, DCT row and
// reconstructed vertex as it is decoded; it does not change the result.
Status decode_stream(ByteSource& src, DecoderSink& sink, DecoderObserver* observer = nullptr);

}  // namespace famc
