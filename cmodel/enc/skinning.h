// Skinning weights (FAMC step 2, encoder only, double precision).
//
// The hard partition predicts vertex v by the affine of its own cluster k(v) only, which leaves
// large errors along cluster boundaries. Skinning predicts v by a convex combination of the affines
// of k(v) and of nearby adjacent clusters:
//
//   x^_f,v = sum_k w_k (A_k(f) x0_v + b_k(f)),   w_k >= 0,   sum_k w_k = 1,
//
// with the weights chosen per vertex by least squares over all frames. Only the weights of vertices
// whose eta(v) flag is 1 are transmitted; eta(v) = 0 means w = Kronecker delta of k(v).
//
// Candidates of vertex v: k(v) and the clusters adjacent to k(v) that own a vertex in the 1-ring or
// 2-ring of v; when there are more than max_neighbours of them, the ones whose own affines predict
// v's trajectory best are kept (they are the ones that can reduce the error most).
//
// The weights minimise w^T G w over the probability simplex, where G is the Gram matrix of the
// per-candidate trajectory residuals r_k(f) = A_k(f) x0_v + b_k(f) - x_f,v (with sum w = 1 the
// prediction error is exactly |sum_k w_k r_k|^2 = w^T G w; this form has no large coordinate offsets).
// It is solved by a primal active-set method started from the delta weights. The weights are kept
// non-negative because they are coded as unsigned bit planes, and a convex combination never
// extrapolates a neighbour's motion beyond the region it was fitted to.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "enc/affine_fit.h"
#include "enc/segmentation.h"

namespace famc {

struct SkinningOptions {
  uint32_t max_neighbours = 8;  // candidate clusters per vertex besides its own (profile max 8)
  // Relative ridge on the weights: the Gram matrix is regularised by ridge * tr(G) / n * I, which
  // makes the solution unique when two candidates move alike. Must be > 0.
  double ridge = 1e-9;
};

// Unquantised skinning of one vertex.
struct VertexSkinning {
  std::vector<uint32_t> clusters;  // clusters[0] = k(v), then the other candidates in increasing order
  std::vector<double> weights;     // one per cluster, >= 0, summing to 1
  // gram(i, j) = sum_f r_i(f) . r_j(f) (unregularised): the squared trajectory error of any weights
  // u with sum u = 1 is u^T gram u; gram(0, 0) is the hard-assignment error of the vertex.
  Eigen::MatrixXd gram;
};

// Least-squares skinning weights of every vertex (see the file comment).
// Preconditions: frames and triangles as given to segment_motion, `segmentation` computed from them
// (affines for every frame, adjacency filled in).
std::vector<VertexSkinning> compute_skinning_weights(const FrameSequence& frames,
                                                     const std::vector<Triangle>& triangles,
                                                     const Segmentation& segmentation,
                                                     const SkinningOptions& options = {});

// Largest-remainder rounding of `weights` to integers summing exactly to 2^weight_bits: each weight
// is scaled by 2^weight_bits / sum(weights) and floored, and the missing units go to the largest
// fractional parts (ties to the lower index). Preconditions: weights non-empty, all >= 0, with a
// positive sum; 1 <= weight_bits <= 30.
std::vector<uint32_t> quantise_weights(const std::vector<double>& weights, uint32_t weight_bits);

struct QuantisedWeight {
  uint32_t cluster;
  uint32_t weight;  // in units of 2^-weight_bits
};

struct SkinnedVertex {
  bool eta = false;  // false: the weights are the delta of the own cluster
  // The own cluster first (possibly with weight 0 when eta is true), then the other clusters with a
  // non-zero weight in increasing order; the weights sum exactly to 2^weight_bits. When eta is false
  // this is the single entry (k(v), 2^weight_bits).
  std::vector<QuantisedWeight> weights;
};

// Quantises the weights of every vertex to weight_bits bits (quantise_weights) and decides eta(v):
// eta(v) = 0 when the quantised weights equal the delta of k(v), and also unless the quantised
// skinned prediction reduces the vertex's squared trajectory error by more than min_relative_gain
// relative to the hard assignment (each eta = 1 vertex costs weight bits).
// Preconditions: 1 <= weight_bits <= 30, 0 <= min_relative_gain < 1.
std::vector<SkinnedVertex> quantise_skinning(const std::vector<VertexSkinning>& skinning,
                                             uint32_t weight_bits, double min_relative_gain = 0.02);

// Double-precision skinned prediction of every vertex in frame `frame` from the rest pose, the
// cluster affines (affines[k][frame]) and quantised weights. Preconditions: frame < affines[k].size()
// for every referenced cluster k; skinning.size() == rest.size().
std::vector<Point3> predict_frame(const std::vector<Point3>& rest,
                                  const std::vector<std::vector<Affine>>& affines,
                                  const std::vector<SkinnedVertex>& skinning, uint32_t weight_bits,
                                  uint32_t frame);

// The same with unquantised weights.
std::vector<Point3> predict_frame(const std::vector<Point3>& rest,
                                  const std::vector<std::vector<Affine>>& affines,
                                  const std::vector<VertexSkinning>& skinning, uint32_t frame);

// Sum over all frames and vertices of the squared error of the quantised skinned prediction.
double skinned_prediction_error(const FrameSequence& frames,
                                const std::vector<std::vector<Affine>>& affines,
                                const std::vector<SkinnedVertex>& skinning, uint32_t weight_bits);

}  // namespace famc
