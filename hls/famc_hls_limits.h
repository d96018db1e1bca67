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

#include "spec/famc_knobs.h"
#include "spec/famc_profile.h"

namespace famc_hls {

// ---- Normative v1 profile (the header checks): spec/profile.def ----------------------------------
namespace v1 = famc::profile;

// Bits that hold the values 0 .. n - 1.
constexpr int bits_below(uint64_t n) {
  int w = 1;
  while ((uint64_t{1} << w) < n) ++w;
  return w;
}

// ---- Hardware profile of this decoder: its level of spec/profile.def -------------------------------
constexpr famc::profile::Level kLevel = famc::profile::level(famc::profile::decoder_level::hls);
static_assert(kLevel.vertex_memory == famc::profile::VertexMemory::on_chip, "the HLS model keeps every vertex on chip");
constexpr uint32_t kMaxVertices = kLevel.max_vertices;    // V: on-chip x0, cluster, eta, own weight
constexpr int kVertexBits = bits_below(kMaxVertices);       // index 0 .. kMaxVertices - 1
constexpr int kVertexCountBits = bits_below(kMaxVertices + 1);  // 0 .. kMaxVertices
constexpr uint32_t kMaxTriangles = kLevel.max_triangles;  // T: triangles are streamed out, never stored
constexpr int kTriangleCountBits = bits_below(kMaxTriangles + 1);
constexpr uint32_t kMaxClusters = v1::kMaxClusters;       // K
constexpr int kClusterBits = bits_below(kMaxClusters);
constexpr int kClusterCountBits = bits_below(kMaxClusters + 1);
constexpr uint32_t kMaxNeighbours = v1::kMaxClusterNeighbours;  // adjacent clusters per cluster
constexpr int kMaxLog2Dct = v1::kMaxLog2DctLength;        // N = 2^log2N
constexpr uint32_t kMaxDct = v1::kMaxDctLength;
constexpr uint32_t kMaxSegmentFrames = v1::kMaxSegmentFrames;  // n
constexpr uint32_t kAffineParams = v1::kAffineParams;     // D (9) then b (3)
constexpr uint32_t kDParams = 9;                          // params 0 .. 8: D (Q24); 9 .. 11: b (Q12)
constexpr uint32_t kMaxWeights = kLevel.max_weights;      // W, neighbour weights in a stream
constexpr int kWeightCountBits = bits_below(kMaxWeights + 1);
constexpr uint32_t kMaxDeltaOffset = v1::kMaxDeltaOffset;
constexpr uint32_t kHistoryRows = kMaxDeltaOffset + 1;    // delta prediction: p rows back, plus the current row
constexpr int kFrameBits = bits_below(v1::kMaxFrames + 1);  // frame numbers 0 .. kMaxFrames
// P frames of the segments so far: a segment's S frames are added before the sum is checked against F.
constexpr int kFramesDoneBits = kFrameBits + 1;
// The stream header's parameters once checked: G, Qw, b, S, and index_bits(V) (at most
// ceil(log2(MaxVertices))).
constexpr int kGBits = bits_below(uint64_t{v1::kMaxGridBits} + 1);
constexpr int kQwBits = bits_below(uint64_t{v1::kMaxWeightBits} + 1);
constexpr int kFShiftBits = bits_below(uint64_t{v1::kMaxFShift} + 1);
constexpr int kSegmentFramesBits = bits_below(uint64_t{v1::kMaxSegmentFrames} + 1);
constexpr int kIndexBitsBits = bits_below(static_cast<uint64_t>(bits_below(v1::kMaxVertices)) + 1);

// Coefficient levels (docs/fixed_point.md, "Delta prediction"), signed: a quantised level after the
// inverse delta prediction (|level| <= MaxAbsLevel), a coded residual (|residual| <= 2 MaxAbsLevel:
// abs_level_minus1's profile check) and their sum before the level's check. A dequantisation step,
// 1 .. MaxStep, unsigned.
constexpr int kLevelBits = bits_below(uint64_t{v1::kMaxAbsLevel} + 1) + 1;
constexpr int kResidualBits = bits_below(2 * uint64_t{v1::kMaxAbsLevel} + 1) + 1;
constexpr int kLevelSumBits = bits_below(3 * uint64_t{v1::kMaxAbsLevel} + 1) + 1;
constexpr int kStepBits = bits_below(uint64_t{v1::kMaxStep} + 1);

// ---- Architecture: the standard configuration of spec/knobs.def -----------------------------------
constexpr famc::knobs::Values kArch{};
static_assert(kArch.bypass_per_cycle == 0, "the HLS model's parser decodes one bin per cycle");

// Inverse DCT datapath: multiply-accumulate lanes (coefficients per cycle). One output sample of a
// row of length N takes ceil(N / kIdctLanes) cycles.
constexpr uint32_t kIdctLanes = kArch.idct_lanes;

// ---- FIFO depths (docs/hls.md, "FIFO depths") ------------------------------------------------------
// The processes form a chain (bytes -> parser -> delta -> dequant/IDCT -> recon -> out) with no
// reconvergent path, so any depth >= 1 is deadlock-free; these depths absorb the burstiness measured
// on the test streams (peak occupancies in docs/hls.md).
constexpr int kDepthBytes = kArch.depth_bytes;      // byte stream in
constexpr int kDepthParse = kArch.depth_parse;      // parser -> inverse delta prediction (syntax tokens)
constexpr int kDepthLevels = kArch.depth_levels;    // inverse delta prediction -> dequantisation + IDCT (one row)
constexpr int kDepthSamples = kArch.depth_samples;  // dequantisation + IDCT -> reconstruction (one row of samples)
constexpr int kDepthOut = kArch.depth_out;          // vertex stream out

}  // namespace famc_hls
