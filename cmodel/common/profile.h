// Profile limits of famc bitstream version 1: every size and range a decoder must support, in one place.
// A stream that declares anything outside them is rejected with StatusCode::profile_violation before
// any memory is sized from it. Hardware buffers are dimensioned from these numbers (docs/bitstream.md,
// "Profile").
#pragma once

#include <cstdint>

namespace famc::profile {

constexpr uint32_t kMaxVertices = 1u << 20;          // V: 20-bit vertex indices
constexpr uint32_t kMaxTriangles = 1u << 21;
constexpr uint32_t kMaxFrames = 1u << 20;            // P frames in a stream
constexpr int kMaxLog2DctLength = 6;                 // DCT length N = 2^log2N, 1..64
constexpr uint32_t kMaxDctLength = 1u << kMaxLog2DctLength;
constexpr uint32_t kMaxSegmentFrames = kMaxDctLength;  // P frames per segment, 1..64
constexpr uint32_t kMaxClusters = 64;                // K
constexpr uint32_t kMaxClusterNeighbours = 8;        // clusters adjacent to one cluster in the skinning model
constexpr int kMinGridBits = 4, kMaxGridBits = 16;   // G
constexpr int kMinWeightBits = 1, kMaxWeightBits = 12;  // Qw: weights sum to 2^Qw
constexpr uint32_t kMaxDeltaOffset = 32;             // p (delta prediction row offset)
constexpr int kMaxFShift = 5;                        // b: f - 1 is a multiple of 2^b
constexpr int kMinLevelK = 1, kMaxLevelK = 8;        // order k of the UEGk level binarization
constexpr uint32_t kLevelPrefixLength = 16;          // uCoff of the level binarization
constexpr int32_t kMaxAbsLevel = (1 << 17) - 1;      // quantised coefficient after inverse delta prediction
constexpr uint32_t kMaxStep = (1u << 24) - 1;        // dequantisation step (coefficient units)
constexpr int64_t kMaxAbsCoefficient = (int64_t{1} << 31) - 1;  // level * step
constexpr int kAffineParams = 12;                    // D (3x3, row-major) then b (3)

}  // namespace famc::profile
