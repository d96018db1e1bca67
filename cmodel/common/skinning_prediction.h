// Weighted affine (skinning) prediction and reconstruction in fixed point, shared by the encoder and
// the decoder (docs/fixed_point.md, "Prediction"), with the per-vertex list of clusters and weights
// and the motion rows' layout that both use.
//
// Units: positions on the G-bit grid (integers 0..2^G-1); D = A - I in Q24 (|D| <= 2^26, i.e. < 4.0);
// b in Q12 grid units (|b| <= 2^30); weights in units of 2^-Qw, non-negative, summing to 2^Qw;
// prediction in Q24 grid units; reconstructed residual in Q8 grid units (|r| <= 2^25).
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/profile.h"

namespace famc {

// The units: D is in Q24, b in Q12 and the residuals in Q8 (value * 2^-24, 2^-12, 2^-8).
constexpr int64_t kOneQ24 = int64_t{1} << 24;
constexpr int64_t kOneQ12 = int64_t{1} << 12;
constexpr int64_t kOneQ8 = int64_t{1} << 8;

constexpr int64_t kMaxAbsD = int64_t{1} << 26;          // D entries (Q24)
constexpr int64_t kMaxAbsB = int64_t{1} << 30;          // b entries (Q12)
constexpr int64_t kMaxAbsResidualQ8 = int64_t{1} << 25; // reconstructed residual (Q8)

// One cluster's motion at one frame: x' = x + D (x - c) + b, around the cluster centre c.
struct ClusterMotion {
  int64_t d[9];  // row-major, Q24
  int64_t b[3];  // Q12
};

// Motion row `row` of a segment (row = param * K + cluster; params 0..8 are D, row-major, 9..11 are b):
// its n samples into motion[t * K + cluster], t < n. Preconditions: row < 12 K, motion has n K entries.
inline void set_motion_row(uint32_t row, uint32_t num_clusters, const int64_t* samples, uint32_t n,
                           ClusterMotion* motion) {
  const uint32_t param = row / num_clusters, cluster = row % num_clusters;
  for (uint32_t t = 0; t < n; ++t) {
    ClusterMotion& m = motion[size_t{t} * num_clusters + cluster];
    (param < 9 ? m.d[param] : m.b[param - 9]) = samples[t];
  }
}

// The clusters and weights that predict one vertex: its own cluster first, with 2^Qw minus the other
// weights, then, when eta = 1, each neighbour of its cluster with its coded weight (docs/bitstream.md,
// "Skinning section").
struct VertexSkin {
  uint32_t count = 1;
  uint32_t cluster[1 + profile::kMaxClusterNeighbours];
  uint32_t weight[1 + profile::kMaxClusterNeighbours];
};
// `neighbours`: the neighbour list of cluster `own`; `weights`: the vertex's weights, one per
// neighbour (read only when eta). Precondition: at most 8 neighbours, weights summing to <= 2^Qw.
template <class Neighbours, class Weights>
VertexSkin vertex_skin(uint32_t own, bool eta, const Neighbours& neighbours, const Weights& weights, int weight_bits) {
  VertexSkin s;
  s.cluster[0] = own;
  s.weight[0] = 1u << weight_bits;
  if (!eta) return s;
  for (size_t i = 0; i < neighbours.size(); ++i, ++s.count) {
    s.cluster[s.count] = neighbours[i];
    s.weight[s.count] = weights[i];
    s.weight[0] -= s.weight[s.count];
  }
  return s;
}

// One cluster's motion at one frame as the prediction evaluates it: q = A x0 + t with A = 2^24 I + D
// (Q24) and t = b 2^12 - D c (Q24 grid units). These are the integers of x0 2^24 + D (x0 - c) + b 2^12
// (the sum is exact and regrouped), with the centre folded in once per cluster and frame instead of
// once per vertex. |A| <= 2^26 + 2^24, |t| < 2^44.1.
struct ClusterAffine {
  int64_t a[9];
  int64_t t[3];
};
ClusterAffine cluster_affine(const ClusterMotion& m, const int32_t centre[3]);

// q = x0 2^24 + D (x0 - c) + b 2^12 = A x0 + t, per axis, in Q24 (|q| < 2^44.1).
inline void cluster_predict_q24(const int32_t x0[3], const ClusterAffine& m, int64_t q[3]) {
  for (int i = 0; i < 3; ++i) q[i] = m.a[3 * i] * x0[0] + m.a[3 * i + 1] * x0[1] + m.a[3 * i + 2] * x0[2] + m.t[i];
}

// Weighted prediction p = (sum_j w_j q_j + 2^(Qw-1)) >> Qw over the pairs of `skin`, with q_j the
// prediction of cluster j from affines[j's cluster] (the clusters' motions at one frame). A single
// pair (eta = 0, w = 2^Qw) gives q exactly. Preconditions: 1 <= weight_bits <= 12, the weights of
// `skin` sum to 2^weight_bits. Inline: it runs once per vertex and frame.
inline void skinned_predict_q24(const int32_t x0[3], const VertexSkin& skin, const ClusterAffine* affines,
                                int weight_bits, int64_t p[3]) {
  if (skin.count == 1) {  // w = 2^Qw: (2^Qw q + 2^(Qw-1)) >> Qw = q
    cluster_predict_q24(x0, affines[skin.cluster[0]], p);
    return;
  }
  int64_t acc[3] = {0, 0, 0};  // weights sum to 2^Qw <= 2^12 and |q| < 2^44.1: |acc| < 2^56.1
  for (uint32_t j = 0; j < skin.count; ++j) {
    if (skin.weight[j] == 0) continue;
    int64_t q[3];
    cluster_predict_q24(x0, affines[skin.cluster[j]], q);
    for (int i = 0; i < 3; ++i) acc[i] += int64_t{skin.weight[j]} * q[i];
  }
  for (int i = 0; i < 3; ++i) p[i] = (acc[i] + (int64_t{1} << (weight_bits - 1))) >> weight_bits;
}

// Reconstructed grid coordinate: clip((p + r * 2^16 + 2^23) >> 24, 0, 2^G - 1).
inline uint32_t reconstruct_coordinate(int64_t p_q24, int64_t r_q8, int grid_bits) {
  const int64_t v = (p_q24 + r_q8 * (kOneQ24 / kOneQ8) + kOneQ24 / 2) >> 24;
  const int64_t max = (int64_t{1} << grid_bits) - 1;
  return static_cast<uint32_t>(v < 0 ? 0 : v > max ? max : v);
}

}  // namespace famc
