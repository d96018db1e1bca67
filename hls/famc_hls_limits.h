// The one header of compile-time maxima of the famc HLS model: every static array, every index width
// and every FIFO depth is derived from the numbers here.
//
// Two sets of limits:
//  - the normative version-1 profile (docs/bitstream.md, "Profile"), which the header checks apply
//    first, with the specified error codes;
//  - the HARDWARE PROFILE of this decoder, smaller than the C model's where memory would otherwise be
//    unreasonable on chip. A stream inside the v1 profile but outside the hardware profile is rejected
//    right after the header with StatusCode::hw_limit (docs/hls.md, "Hardware profile").
#pragma once

#include <cstdint>

namespace famc_hls {

// ---- Normative v1 profile (the header checks) ---------------------------------------------------
namespace v1 {
constexpr uint32_t kMaxVertices = 1u << 20;
constexpr uint32_t kMaxTriangles = 1u << 21;
constexpr uint32_t kMaxFrames = 1u << 20;
constexpr uint32_t kMaxSegmentFrames = 64;
constexpr int kMinGridBits = 4, kMaxGridBits = 16;
constexpr int kMinWeightBits = 1, kMaxWeightBits = 12;
constexpr int kMaxFShift = 5;
}  // namespace v1

// ---- Hardware profile of this decoder -------------------------------------------------------------
constexpr uint32_t kMaxVertices = 16384;   // V (v1: 2^20): on-chip x0, cluster, eta, own weight
constexpr int kVertexBits = 14;            // index 0 .. kMaxVertices - 1
constexpr int kVertexCountBits = 15;       // 0 .. kMaxVertices
constexpr uint32_t kMaxTriangles = 32768;  // T (v1: 2^21); triangles are streamed out, never stored
constexpr int kTriangleCountBits = 16;
constexpr uint32_t kMaxClusters = 64;      // K (= v1)
constexpr int kClusterBits = 6;
constexpr int kClusterCountBits = 7;
constexpr uint32_t kMaxNeighbours = 8;     // adjacent clusters per cluster (= v1)
constexpr int kMaxLog2Dct = 6;             // N = 2^log2N <= 64 (= v1)
constexpr uint32_t kMaxDct = 1u << kMaxLog2Dct;
constexpr uint32_t kMaxSegmentFrames = 64; // n (= v1)
constexpr uint32_t kAffineParams = 12;     // D (9) then b (3)
constexpr uint32_t kDParams = 9;           // params 0 .. 8: D (Q24); 9 .. 11: b (Q12)
constexpr uint32_t kMaxWeights = kMaxNeighbours * kMaxVertices;  // W, neighbour weights in a stream
constexpr int kWeightCountBits = 18;       // 0 .. 131072
constexpr uint32_t kHistoryRows = 33;      // delta prediction: p <= 32 rows back, plus the current row
constexpr uint32_t kMaxDeltaOffset = 32;
constexpr int kFrameBits = 21;             // frame numbers 0 .. 2^20

// Inverse DCT datapath: multiply-accumulate lanes (coefficients per cycle). One output sample of a
// row of length N takes ceil(N / kIdctLanes) cycles.
constexpr uint32_t kIdctLanes = 8;

// ---- FIFO depths (docs/hls.md, "FIFO depths") ------------------------------------------------------
// The processes form a chain (bytes -> parser -> delta -> dequant/IDCT -> recon -> out) with no
// reconvergent path, so any depth >= 1 is deadlock-free; these depths absorb the burstiness measured
// on the test streams (peak occupancies in docs/hls.md).
constexpr int kDepthBytes = 4;        // byte stream in
constexpr int kDepthParse = 32;       // parser -> inverse delta prediction (syntax tokens)
constexpr int kDepthLevels = 64;      // inverse delta prediction -> dequantisation + IDCT (one row)
constexpr int kDepthSamples = 64;     // dequantisation + IDCT -> reconstruction (one row of samples)
constexpr int kDepthOut = 4;          // vertex stream out

}  // namespace famc_hls
