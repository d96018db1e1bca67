// Weighted affine (skinning) prediction and reconstruction in fixed point, shared by the encoder and
// the decoder (docs/fixed_point.md, "Prediction").
//
// Units: positions on the G-bit grid (integers 0..2^G-1); D = A - I in Q24 (|D| <= 2^26, i.e. < 4.0);
// b in Q12 grid units (|b| <= 2^30); weights in units of 2^-Qw, non-negative, summing to 2^Qw;
// prediction in Q24 grid units; reconstructed residual in Q8 grid units (|r| <= 2^25).
#pragma once

#include <cstdint>

namespace famc {

constexpr int64_t kMaxAbsD = int64_t{1} << 26;          // D entries (Q24)
constexpr int64_t kMaxAbsB = int64_t{1} << 30;          // b entries (Q12)
constexpr int64_t kMaxAbsResidualQ8 = int64_t{1} << 25; // reconstructed residual (Q8)

// One cluster's motion at one frame: x' = x + D (x - c) + b, around the cluster centre c.
struct ClusterMotion {
  int64_t d[9];  // row-major, Q24
  int64_t b[3];  // Q12
};

// q = x0 * 2^24 + D (x0 - c) + b * 2^12, per axis, in Q24 (|q| < 2^45).
void cluster_predict_q24(const int32_t x0[3], const int32_t centre[3], const ClusterMotion& m,
                         int64_t q[3]);

// Weighted prediction: (sum_j w_j q_j + 2^(Qw-1)) >> Qw, with q_j the prediction of cluster j.
// Preconditions: 1 <= weight_bits <= 12, weights non-negative, summing to 2^weight_bits.
void skinned_predict_q24(const int32_t x0[3], const int32_t* const* centres,
                         const ClusterMotion* const* motions, const uint32_t* weights, uint32_t count,
                         int weight_bits, int64_t p[3]);

// Reconstructed grid coordinate: clip((p + r * 2^16 + 2^23) >> 24, 0, 2^G - 1).
inline uint32_t reconstruct_coordinate(int64_t p_q24, int64_t r_q8, int grid_bits) {
  const int64_t v = (p_q24 + r_q8 * (int64_t{1} << 16) + (int64_t{1} << 23)) >> 24;
  const int64_t max = (int64_t{1} << grid_bits) - 1;
  return static_cast<uint32_t>(v < 0 ? 0 : v > max ? max : v);
}

}  // namespace famc
