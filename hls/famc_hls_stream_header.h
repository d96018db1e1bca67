// The parser's stream header (docs/bitstream.md, "Stream header"): 40 raw bytes, one per iteration. As
// in the C model only the magic number is checked as it arrives; the other fields once the header is
// complete, in the order of docs/bitstream.md (so that a truncated header is reported as truncated):
// version, entropy_coder, reserved bits, grid_bits, weight_bits, f_shift, segment_frames, num_vertices,
// num_triangles, num_p_frames, then this decoder's hardware profile. A valid header gives the stream's
// parameters to the later sections and its stream_hdr token to the chain.
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_limits.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// The header fields the sections use (valid once the header is done).
struct StreamParams {
  uint_t<kGBits> grid_bits;                     // G
  uint_t<kQwBits> weight_bits;                  // Qw
  uint_t<kFShiftBits> f_shift;                  // b
  uint_t<kSegmentFramesBits> segment_frames;    // S
  uint_t<kVertexCountBits> num_vertices;        // V
  uint_t<kTriangleCountBits> num_triangles;     // T
  uint_t<kFrameBits> num_p_frames;                  // F
  uint_t<kIndexBitsBits> vertex_index_bits;     // index_bits(V)
};

// The layout of the stream header: its raw fields in the order and with the sizes of spec/syntax.def
// (the offset of each field, kHeaderBytes in all).
namespace header_layout {
constexpr unsigned bytes_of(famc::SyntaxId id) { return famc::syntax_spec(id).bits / 8; }
inline constexpr unsigned kMagicBytes = bytes_of(famc::SyntaxId::magic);
inline constexpr unsigned kVersionAt = kMagicBytes;
inline constexpr unsigned kEntropyCoderAt = kVersionAt + bytes_of(famc::SyntaxId::version);
inline constexpr unsigned kGridBitsAt = kEntropyCoderAt + bytes_of(famc::SyntaxId::entropy_coder);
inline constexpr unsigned kWeightBitsAt = kGridBitsAt + bytes_of(famc::SyntaxId::grid_bits);
inline constexpr unsigned kFShiftAt = kWeightBitsAt + bytes_of(famc::SyntaxId::weight_bits);
inline constexpr unsigned kSegmentFramesAt = kFShiftAt + bytes_of(famc::SyntaxId::f_shift);
inline constexpr unsigned kReservedAt = kSegmentFramesAt + bytes_of(famc::SyntaxId::segment_frames);
inline constexpr unsigned kNumVerticesAt = kReservedAt + bytes_of(famc::SyntaxId::reserved_zero_16bits);
inline constexpr unsigned kNumTrianglesAt = kNumVerticesAt + bytes_of(famc::SyntaxId::num_vertices);
inline constexpr unsigned kNumPFramesAt = kNumTrianglesAt + bytes_of(famc::SyntaxId::num_triangles);
inline constexpr unsigned kBboxAt = kNumPFramesAt + bytes_of(famc::SyntaxId::num_p_frames);
inline constexpr unsigned kHeaderBytes =  // the bounding box and grid step are not used by this decoder
    kBboxAt + bytes_of(famc::SyntaxId::bbox_min_x) + bytes_of(famc::SyntaxId::bbox_min_y) +
    bytes_of(famc::SyntaxId::bbox_min_z) + bytes_of(famc::SyntaxId::grid_step);
}  // namespace header_layout

class StreamHeader {
 public:
  void reset() { byte_index = 0; }

  // done: the header is complete and valid (its token produced).
  template <class In>
  Step step(In& in, ParserDatapath& dp) {
    unsigned b = 0;
    bool end = false;
    if (!dp.engine.read_byte(in, b, end)) return Step::stall;
    if (end) {
      dp.fail(byte_index < header_layout::kMagicBytes ? famc::ErrorId::short_magic
                                                     : famc::ErrorId::header_truncated);
      return Step::busy;
    }
    header_byte(static_cast<unsigned>(byte_index), b, dp);
    byte_index = byte_index + 1;
    if (!dp.ok() || byte_index != header_layout::kHeaderBytes) return Step::busy;
    check(dp);
    if (!dp.ok()) return Step::busy;
    dp.emit(stream_hdr_token(to_u64(params.grid_bits), to_u64(params.num_vertices), to_u64(params.weight_bits),
                             to_u64(params.f_shift), to_u64(params.num_p_frames), to_u64(params.num_triangles)));
    return Step::done;
  }

  StreamParams params;

 private:
  static constexpr unsigned kVersion = famc::kBitstreamVersion;  // the bitstream version this decoder reads
  static constexpr unsigned kCoder2 = 2, kLastCoder = 3;  // entropy_coder: nary 0, coder1 1, coder2 2, coder3 3

  static bool in_field(unsigned i, unsigned at, famc::SyntaxId id) {
    return i >= at && i < at + header_layout::bytes_of(id);
  }
  void header_byte(unsigned i, unsigned b, ParserDatapath& dp) {
    using namespace header_layout;
    static const uint8_t kMagic[kMagicBytes] = {'F', 'A', 'M', 'C'};
    if (i == 0) {
      num_vertices = 0;
      num_triangles = 0;
      num_p_frames = 0;
      reserved = 0;
    }
    if (i < kMagicBytes) {
      if (b != kMagic[i]) dp.fail(famc::ErrorId::bad_magic);
      return;
    }
    if (i == kVersionAt) version = b;
    if (i == kEntropyCoderAt) entropy_coder = b;
    if (in_field(i, kReservedAt, famc::SyntaxId::reserved_zero_16bits)) reserved = reserved | b;
    if (i == kGridBitsAt) grid_bits = b;
    if (i == kWeightBitsAt) weight_bits = b;
    if (i == kFShiftAt) f_shift = b;
    if (i == kSegmentFramesAt) segment_frames = b;
    if (in_field(i, kNumVerticesAt, famc::SyntaxId::num_vertices))
      num_vertices = to_u64(num_vertices) | (uint64_t{b} << (8 * (i - kNumVerticesAt)));
    if (in_field(i, kNumTrianglesAt, famc::SyntaxId::num_triangles))
      num_triangles = to_u64(num_triangles) | (uint64_t{b} << (8 * (i - kNumTrianglesAt)));
    if (in_field(i, kNumPFramesAt, famc::SyntaxId::num_p_frames))
      num_p_frames = to_u64(num_p_frames) | (uint64_t{b} << (8 * (i - kNumPFramesAt)));
  }

  void check(ParserDatapath& dp) {
    if (version != kVersion) return dp.fail(famc::ErrorId::version);
    if (entropy_coder > kLastCoder) return dp.fail(famc::ErrorId::entropy_coder);
    if (entropy_coder < kCoder2) return dp.fail(famc::ErrorId::hw_entropy_coder);  // nary and coder1: C model only
    if (reserved != 0) return dp.fail(famc::ErrorId::reserved_bits);
    if (grid_bits < v1::kMinGridBits || grid_bits > v1::kMaxGridBits) return dp.fail(famc::ErrorId::grid_bits);
    if (weight_bits < v1::kMinWeightBits || weight_bits > v1::kMaxWeightBits)
      return dp.fail(famc::ErrorId::weight_bits);
    if (f_shift > v1::kMaxFShift) return dp.fail(famc::ErrorId::f_shift);
    if (segment_frames < 1 || segment_frames > v1::kMaxSegmentFrames) return dp.fail(famc::ErrorId::segment_frames);
    if (num_vertices < 1 || num_vertices > v1::kMaxVertices) return dp.fail(famc::ErrorId::num_vertices);
    if (num_triangles > v1::kMaxTriangles) return dp.fail(famc::ErrorId::num_triangles);
    if (num_p_frames > v1::kMaxFrames) return dp.fail(famc::ErrorId::num_p_frames);
    if (num_vertices > kMaxVertices) return dp.fail(famc::ErrorId::hw_num_vertices);
    if (num_triangles > kMaxTriangles) return dp.fail(famc::ErrorId::hw_num_triangles);
    params.grid_bits = grid_bits;
    params.weight_bits = weight_bits;
    params.f_shift = f_shift;
    params.segment_frames = segment_frames;
    params.num_vertices = to_u64(num_vertices);
    params.num_triangles = to_u64(num_triangles);
    params.num_p_frames = to_u64(num_p_frames);
    params.vertex_index_bits = index_bits(to_u64(params.num_vertices));
  }

  uint_t<6> byte_index;  // of the next header byte
  // the raw fields, checked once the header is complete
  uint_t<8> version, entropy_coder, reserved, grid_bits, weight_bits, f_shift, segment_frames;
  uint_t<32> num_vertices, num_triangles, num_p_frames;
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
