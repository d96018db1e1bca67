// The words carried by the FIFOs of the famc HLS decoder, the status codes and the message numbers.
//
//   InByte    byte stream in (testbench -> parser): a data byte, or the end-of-stream marker
//   Token     the in-band command stream parser -> delta -> dequant/IDCT -> recon; each process acts on
//             the kinds it owns and forwards the others unchanged, so stream order (and with it the
//             order of errors) is kept along the whole chain
//   OutToken  decoder output (recon -> testbench): header echo, vertex order, triangles, positions,
//             and a final END word carrying the status
//
// Field widths are the widest any kind needs (docs/hls.md lists the bits each link really uses).
#pragma once

#include <cstdint>
#include <ostream>

#include "famc_hls_limits.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Status codes: the values of the C model's famc::StatusCode, plus hw_limit for streams that are
// inside the v1 profile but outside this decoder's hardware profile.
enum StatusCode : uint8_t {
  kOk = 0,
  kTruncated = 1,
  kBadMagic = 2,
  kUnsupportedVersion = 3,
  kProfileViolation = 4,
  kCorrupt = 5,
  kIoError = 6,
  kHwLimit = 7,
};

// Message numbers (the texts are in famc_hls_messages.cpp, outside the synthesizable part).
enum Msg : uint8_t {
  kMsgOk = 0,
  kMsgShortMagic,
  kMsgHeaderTruncated,
  kMsgBadMagic,
  kMsgVersion,
  kMsgCoder,
  kMsgReserved,
  kMsgGridBits,
  kMsgWeightBits,
  kMsgFShift,
  kMsgSegmentFrames,
  kMsgVertices,
  kMsgTriangles,
  kMsgFrames,
  kMsgHwVertices,
  kMsgHwTriangles,
  kMsgHwCoder,
  kMsgImeshTruncated,
  kMsgSkinningTruncated,
  kMsgSegmentTruncated,
  kMsgInitOffset,
  kMsgEgPrefix,
  kMsgUegMagnitude,
  kMsgPermutation,
  kMsgPosition,
  kMsgTriangle,
  kMsgSymbol,
  kMsgRun,
  kMsgNeighbourCount,
  kMsgNeighbourIndex,
  kMsgWeightSum,
  kMsgSegmentFrameCount,
  kMsgStepZero,
  kMsgDeltaOffset,
  kMsgDimResRange,
  kMsgDimResSign,
  kMsgLevelResidual,
  kMsgLevelDelta,
  kMsgCoefficient,
  kMsgTerminate,
  kMsgAlignment,
  kMsgByteCount,
  kMsgTrailing,
  kMsgDeadlock,   // testbench only: no process could make progress
  kMsgWatchdog,   // testbench only: the cycle budget ran out
  kNumMsgs
};

// Which process found an error.
enum Source : uint8_t { kSrcParser = 0, kSrcDelta = 1, kSrcIdct = 2, kSrcRecon = 3, kSrcTestbench = 4 };

const char* status_name(unsigned code);  // "ok", "truncated", ...
const char* message_text(unsigned msg);
const char* source_name(unsigned src);

// ---- byte stream in ------------------------------------------------------------------------------
struct InByte {
  uint_t<8> data;
  bool eos;  // end of stream (no data): sent once after the last byte
};

// ---- in-band command stream ----------------------------------------------------------------------
enum TokKind : uint8_t {
  TK_NONE = 0,
  TK_STREAM_HDR,  // a = G, idx = V, v0 = Qw, v1 = b, v2 = F, v3 = T
  TK_ORDER,       // v0 = vertex_order_present
  TK_PERM,        // idx = coded index c, v0 = coded_to_original[c]
  TK_X0,          // idx = c, v0..v2 = I-mesh grid position
  TK_TRI,         // idx = t, v0..v2 = coded vertex indices
  TK_SKIN_K,      // v0 = K
  TK_CENTRE,      // idx = k, v0..v2 = centre
  TK_NB_COUNT,    // idx = k, v0 = number of neighbours of cluster k
  TK_NB,          // idx = k, a = i, v0 = neighbour[k][i]
  TK_WEIGHT,      // v0 = next neighbour weight (vertex order, neighbour order)
  TK_VTX_SKIN,    // idx = v, a = cluster[v], v0 = eta[v], v1 = own weight
  TK_SEG_HDR,     // idx = first frame, a = log2 N, v0 = n, v1 = step_d, v2 = step_b, v3 = step_res
  TK_ROW,         // parser -> delta: a = array (0 motion, 1..3 residual x/y/z), v0 = p, v1 = f, v2 = coefficients
  TK_COEF,        // parser -> delta: a = frequency index, v0 = residual value
  TK_LROW,        // delta -> idct: a = array, idx = row of the array; N TK_LEVEL follow
  TK_LEVEL,       // delta -> idct: a = frequency index, v0 = quantised level
  TK_MSAMPLE,     // idct -> recon: a = param, idx = cluster, v0 = t, v1 = value (D Q24 / b Q12)
  TK_RSAMPLE,     // idct -> recon: a = axis, idx = vertex, v0 = t, v1 = residual (Q8)
  TK_END,         // a = status code, v0 = message, v1 = source; exactly one per stream on every link
};

struct Token {
  uint_t<5> kind;
  uint_t<8> a;
  uint_t<kFrameBits> idx;
  int_t<32> v0, v1, v2, v3;
};

// ---- decoder output ------------------------------------------------------------------------------
enum OutKind : uint8_t {
  OUT_NONE = 0,
  OUT_HDR,    // idx = V, frame = F, v0 = T, v1 = G
  OUT_ORDER,  // v0 = vertex_order_present (0: coded_to_original is the identity, no OUT_PERM follow)
  OUT_PERM,   // idx = c, v0 = coded_to_original[c]
  OUT_TRI,    // idx = t, v0..v2 = coded vertex indices
  OUT_POS,    // frame, idx = coded vertex, v0..v2 = grid position x y z
  OUT_END,    // v0 = status code, v1 = message, v2 = source
};

struct OutToken {
  uint_t<3> kind;
  uint_t<kFrameBits> frame;
  uint_t<kFrameBits> idx;
  uint_t<kFrameBits> v0, v1, v2;
};

// The status output of the decoder (also carried by the OUT_END word).
struct StatusOut {
  uint_t<3> code;
  uint_t<7> msg;
  uint_t<3> source;
};

// sc_fifo needs a stream operator for its print(); also handy in traces.
std::ostream& operator<<(std::ostream& o, const InByte& t);
std::ostream& operator<<(std::ostream& o, const Token& t);
std::ostream& operator<<(std::ostream& o, const OutToken& t);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
