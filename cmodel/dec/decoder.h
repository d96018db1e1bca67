// The famc golden decoder (C model): fixed point only, streaming, bounded memory.
//
// It reads a stream through a ByteSource, one section at a time (its byte count, then its bytes), and
// hands its output to a DecoderSink section by section: the header, the I mesh, then each temporal segment's reconstructed positions.
// Everything is in coded vertex order; the I mesh section carries the permutation back to the user's
// order (ImeshOutput::coded_to_original).
//
// Memory: O(V + T + K * 12 * 64 + V * 64 * 3) words, sized from the validated header (docs/bitstream.md,
// "Decoder memory"), and the bytes of the section being decoded; it does not grow with the number of
// segments.
// Errors: decode_stream() returns the first error (code and message); it never throws, never reads out of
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
#include "dec/recon_kernel.h"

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
// reconstructed vertex as it is decoded; it does not change the result, nor which code runs (the
// plain and the observed decode are one template, dec/trace.h).
Status decode_stream(ByteSource& src, DecoderSink& sink, DecoderObserver* observer = nullptr);

// --- The same decode in its parts, for a decoder that decodes the segments on several threads
// (codec/parallel_decode.h). decode_stream is decode_stream_start, then per segment read_section and
// SegmentDecoder::decode, then check_stream_end.

// One section as read from the stream: its 32-bit byte count and the bytes that follow it.
struct SectionBytes {
  uint64_t count_offset = 0;   // stream offset of the byte count
  uint32_t declared = 0;       // the byte count
  std::vector<uint8_t> data;   // the bytes present: `declared` of them unless the data ends early
};
// Reads a section's byte count and its bytes, stopping at the end of the data; returns false when the
// data ends inside the byte count (dec/section_framer.cpp). Memory: the bytes present, whatever the count declares.
bool read_section(ByteSource& src, SectionBytes& section);

// What the segments are decoded from: the stream header and the I mesh and skinning sections.
struct StreamStart {
  StreamHeader header;
  ImeshOutput imesh;
  SkinningOutput skinning;
};
// Decodes the header, the I mesh and the skinning section, telling the sink about each: the three
// functions below, with read_section before each section.
Status decode_stream_start(ByteSource& src, DecoderSink& sink, StreamStart& start, DecoderObserver* observer = nullptr);
// The stream header (the observer is told its fields as syntax elements of SectionKind::header).
Status decode_stream_header(ByteSource& src, StreamHeader& header, DecoderObserver* observer = nullptr);
// The I mesh section and the skinning section; each needs only the header, so the two may be decoded
// at the same time. A segment decoded with a parse observer (DecoderObserver::bin_log) reads only
// start.header and start.skinning, so it may be decoded while the I mesh is.
Status decode_imesh_section(const SectionBytes& section, const StreamHeader& header, ImeshOutput& out,
                            DecoderObserver* observer = nullptr);
Status decode_skinning_section(const SectionBytes& section, const StreamHeader& header, SkinningOutput& out,
                               DecoderObserver* observer = nullptr);

// Decodes segments. Segments are independent (docs/bitstream.md, "Random access"): decoders of
// different segments may run at the same time on one StreamStart, which they only read.
class SegmentDecoder {
 public:
  // Precondition: `start` outlives the decoder and is not changed while it is used.
  explicit SegmentDecoder(const StreamStart& start) : start_(start) {}
  // Decodes segment `index` (< header.num_segments()) from its section into `out`.
  Status decode(const SectionBytes& section, uint32_t index, SegmentOutput& out, DecoderObserver* observer = nullptr);

  // The motion of the current segment, [t * K + cluster], as decoded and as the prediction uses it.
  // `tracks`: the same motion laid out for the fast reconstruction kernel (dec/recon_kernel.h).
  struct Buffers {
    std::vector<ClusterMotion> motion;
    std::vector<ClusterAffine> affine;
    ClusterTracks tracks;
  };

 private:
  const StreamStart& start_;
  Buffers buffers_;
};

// After the last segment: no byte may follow (corrupt).
Status check_stream_end(ByteSource& src);

}  // namespace famc
