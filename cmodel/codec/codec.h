// Whole-stream operations built on the golden decoder, for tools: decoding a stream into an animated
// mesh in the user's vertex order, and listing a stream's sections without decoding them.
//
// The golden decoder (dec/decoder.h) streams its output section by section in coded vertex order and
// never leaves the grid; this layer collects it, undoes the vertex permutation and maps the grid to
// float coordinates with the mapping the stream header carries.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/byte_source.h"
#include "common/status.h"
#include "common/stream_format.h"
#include "io/mesh.h"

namespace famc {

// The parts of a stream, in stream order, for saying where a stream is damaged.
enum class StreamPart : uint8_t { header, imesh, skinning, segment, trailer };

// Where decoding (or walking the byte counts) stopped on an error.
struct StreamDamage {
  Status status;                          // the first error; ok when the stream is whole
  StreamPart part = StreamPart::header;   // the section it is in (trailer: bytes after the last segment)
  uint32_t segment = 0;                   // the segment's index, when part == segment
  uint64_t part_offset = 0;               // stream offset where that section (its byte count) starts
  uint64_t stop_offset = 0;               // bytes read when decoding stopped (on one thread: the same
                                          // for a decode on several, which reads sections ahead)
};

// Where, for a person: "segment 3 of 4 (P frames 25..32) at byte 1234, stopped at byte 1300" (the
// section, the offset of its byte count, and the bytes read); `h` gives the frame numbers.
std::string describe_damage(const StreamDamage& d, const StreamHeader& h);

// A decoded stream as the decoder gives it: every frame's grid positions in one buffer, in coded
// vertex order (what the raw output and the conformance suite's output.bin hold), with the
// permutation to the user's order and the triangles in user indices.
struct DecodedFrames {
  StreamHeader header;
  std::vector<uint32_t> coded_to_original;  // from the I mesh section: user index of coded vertex c
  std::vector<Triangle> triangles;          // user vertex indices
  std::vector<std::array<uint16_t, 3>> coded;  // coded[f * V + c]: frame f (0: the I mesh), coded vertex c
  uint32_t frames = 0;                      // frames decoded: coded.size() / V
  uint32_t segments = 0;                    // segments decoded
  StreamDamage damage;                      // status ok when the whole stream decoded

  uint32_t num_vertices() const { return static_cast<uint32_t>(coded_to_original.size()); }
  const std::array<uint16_t, 3>* frame(uint32_t f) const { return coded.data() + size_t{f} * num_vertices(); }
};

// Decodes a whole stream into `out` as decode_animation does (the same threads, status, damage and
// frames kept on failure), without the copies in the user's order and in floats.
Status decode_frames(ByteSource& src, DecodedFrames& out, unsigned threads = 1);

struct DecodedAnimation {
  StreamHeader header;
  GridFrames grid;    // frames[f][v] in the user's vertex order; f = 0 is the I mesh
  AnimatedMesh mesh;  // the same positions as floats (grid_position_to_float), triangles in user indices
  std::vector<uint32_t> coded_to_original;  // from the I mesh section: user index of coded vertex c
  uint32_t segments = 0;                    // segments decoded
  StreamDamage damage;                      // status ok when the whole stream decoded
};

// Coordinate a of grid point q: float32(bbox_min[a]) + q[a] * float32(grid_step), evaluated in double
// from the binary32 bit patterns in the header (exact: a 16-bit integer times a float32 fits a double's
// mantissa, so only the final addition rounds).
std::array<double, 3> grid_position_to_float(const StreamHeader& h, const std::array<uint16_t, 3>& q);

// The frames of `d` in the user's vertex order: frames[f][coded_to_original[c]] = coded position c.
GridFrames user_order_frames(const DecodedFrames& d);

// Maps every frame of `grid` to floats; the result has `triangles` as its connectivity.
AnimatedMesh grid_frames_to_mesh(const StreamHeader& h, const GridFrames& grid, std::vector<Triangle> triangles);

// Decodes a whole stream with decode_stream_parallel on `threads` threads (codec/parallel_decode.h;
// 1: decode_stream, 0: every core). On failure returns the decoder's status, says in out.damage where
// decoding stopped, and leaves in `out` what decoded before the error: the I mesh and the whole
// segments before the failing one (frames 0 .. k, every one of them correct), or no frame when the I
// mesh did not decode; the same for any thread count (the offsets are those decode_stream reaches,
// not those of the sections read ahead). Memory grows with the frames actually decoded, not with the
// sizes the header declares.
Status decode_animation(ByteSource& src, DecodedAnimation& out, unsigned threads = 1);

// The decoded positions in the conformance suite's output.bin layout (docs/conformance.md): frames
// 0 .. F, coded vertex order, x y z as u16 little-endian.
std::vector<uint8_t> output_bytes(const DecodedAnimation& decoded);

// A stream's layout as its byte counts describe it.
struct StreamInfo {
  StreamHeader header;
  uint64_t total_bytes = 0;
  // Payload bytes of each section: the value of its 32-bit byte count, which itself (4 bytes) is not
  // included. total_bytes = kStreamHeaderBytes + 4 * (2 + segments) + the sum of the payloads.
  uint32_t imesh_bytes = 0, skinning_bytes = 0;
  std::vector<uint32_t> segment_bytes;  // header.num_segments() entries (fewer when damaged)
  // Stream offset of each section's byte count (the I mesh's is kStreamHeaderBytes).
  uint64_t skinning_offset = 0;
  std::vector<uint64_t> segment_offsets;  // as segment_bytes
  StreamDamage damage;                    // status ok when the byte counts add up to the stream
};

// Reads and validates the header, then walks the section byte counts, skipping each section's bytes
// without decoding them. Fails with `truncated` when a count runs past the end of the data and with
// `corrupt` when bytes follow the last segment. Says nothing about whether the sections decode.
// On failure `info` keeps what was read before the error (the header, if it was valid, and the
// sections whose bytes are all there), `info.damage` says where it stopped, and total_bytes counts
// the bytes read.
Status read_stream_info(ByteSource& src, StreamInfo& info);

}  // namespace famc
