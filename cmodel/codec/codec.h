// Whole-stream operations built on the golden decoder, for tools: decoding a stream into an animated
// mesh in the user's vertex order, and listing a stream's sections without decoding them.
//
// The golden decoder (dec/decoder.h) streams its output section by section in coded vertex order and
// never leaves the grid; this layer collects it, undoes the vertex permutation and maps the grid to
// float coordinates with the mapping the stream header carries.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/byte_source.h"
#include "common/status.h"
#include "common/stream_format.h"
#include "io/mesh.h"

namespace famc {

struct DecodedAnimation {
  StreamHeader header;
  GridFrames grid;    // frames[f][v] in the user's vertex order; f = 0 is the I mesh
  AnimatedMesh mesh;  // the same positions as floats (grid_position_to_float), triangles in user indices
};

// Coordinate a of grid point q: float32(bbox_min[a]) + q[a] * float32(grid_step), evaluated in double
// from the binary32 bit patterns in the header (exact: a 16-bit integer times a float32 fits a double's
// mantissa, so only the final addition rounds).
std::array<double, 3> grid_position_to_float(const StreamHeader& h, const std::array<uint16_t, 3>& q);

// Maps every frame of `grid` to floats; the result has `triangles` as its connectivity.
AnimatedMesh grid_frames_to_mesh(const StreamHeader& h, const GridFrames& grid, std::vector<Triangle> triangles);

// Decodes a whole stream with decode_stream_parallel on `threads` threads (codec/parallel_decode.h;
// 1: decode_stream, 0: every core). On failure returns the decoder's status and leaves `out` empty.
// Memory grows with the frames actually decoded, not with the sizes the header declares.
Status decode_animation(ByteSource& src, DecodedAnimation& out, unsigned threads = 1);

// A stream's layout as its byte counts describe it.
struct StreamInfo {
  StreamHeader header;
  uint64_t total_bytes = 0;
  // Payload bytes of each section: the value of its 32-bit byte count, which itself (4 bytes) is not
  // included. total_bytes = kStreamHeaderBytes + 4 * (2 + segments) + the sum of the payloads.
  uint32_t imesh_bytes = 0, skinning_bytes = 0;
  std::vector<uint32_t> segment_bytes;  // header.num_segments() entries
};

// Reads and validates the header, then walks the section byte counts, skipping each section's bytes
// without decoding them. Fails with `truncated` when a count runs past the end of the data and with
// `corrupt` when bytes follow the last segment. Says nothing about whether the sections decode.
// On failure `info` keeps what was read before the error, and total_bytes counts the bytes read.
Status read_stream_info(ByteSource& src, StreamInfo& info);

}  // namespace famc
