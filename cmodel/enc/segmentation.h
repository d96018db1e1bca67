// Motion-based segmentation (FAMC step 1, encoder only, double precision).
//
// Partitions the vertices of an animated mesh into K clusters whose motion from the rest pose
// (frame 0, the I mesh) to every frame is well described by one affine map per cluster and frame.
//
// Algorithm: split and refine (a bisecting Lloyd scheme with a spatial-coherence term).
//  1. Start with one cluster holding every vertex.
//  2. Refine: alternate, until no vertex changes cluster or `max_iterations` is reached,
//     a. a refit of the per-frame affines of every cluster by regularised least squares
//        (affine_fit.h) from per-cluster moments, which are built from per-vertex homogeneous outer
//        products precomputed once and updated incrementally when a vertex moves (O(F) per move);
//     b. one in-order sweep of iterated conditional modes on the energy
//          E(v, k) + beta * #{1-ring neighbours of v not in cluster k},
//        where E(v, k) = sum_f |A_k(f) x0_v + b_k(f) - x_f,v|^2 is the trajectory error of vertex v
//        under cluster k's affines and beta = smoothness * (mean per-vertex error of the current fit):
//        the coherence term is scale free and vanishes when the motion is fitted exactly. A vertex
//        may only move to the cluster of one of its 1-ring neighbours, so clusters grow and shrink
//        along their boundaries and never scatter into islands;
//     c. a cluster left empty is refilled by a split (step 3, without trials) of the worst cluster.
//  3. Split: the member of a cluster worst predicted by its affines seeds a region of at most
//     `split_region` nearby vertices with its own local affines; the member worst predicted by
//     those seeds a second region; each member joins the better of the two local models, and a few
//     two-cluster Lloyd iterations sharpen the cut. The `split_candidates` worst clusters are each
//     split, once as is and once with both parts made connected over the mesh; every trial is
//     refined (step 2) and the one with the lowest error is kept. Repeat until K clusters exist or
//     no cluster can be split.
//  4. Renumber the clusters 0..K'-1 in order of first appearance by increasing vertex index (long
//     runs of small symbols for the (symbol, run) coding of the partition) and refit the affines.
// A mesh of more than `max_direct_vertices` vertices is segmented coarse to fine: steps 1 to 3 run on
// one representative vertex per connected patch of about V / max_direct_vertices vertices, then every
// vertex takes its patch's cluster and the full mesh is refined (step 2). A boundary moves about one
// ring per sweep, so on the full mesh the refinement after each split would take more sweeps the more
// vertices a cluster spans, and the encoder would grow faster than V.
// Growing K one split at a time avoids the poor local minima of a random k-way initialisation (the
// error decreases steadily with K), needs no random numbers, and makes segment_motion(K) the
// prefix of segment_motion(K + 1), which choose_cluster_count exploits. The split trials are
// refined in parallel (options.threads), each on its own copy of the state, and the best is chosen
// in trial order; nothing uses unordered containers, so the result is a pure function of the input
// and the options other than the thread count.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "enc/affine_fit.h"

namespace famc {

using Triangle = std::array<uint32_t, 3>;
// frames[f][v]: position of vertex v in frame f; frames[0] is the rest pose (I mesh).
using FrameSequence = std::vector<std::vector<Point3>>;

// Vertex 1-ring adjacency of a triangle mesh (compressed rows).
class VertexAdjacency {
 public:
  struct Range {
    const uint32_t* first;
    const uint32_t* last;
    const uint32_t* begin() const { return first; }
    const uint32_t* end() const { return last; }
    uint32_t size() const { return static_cast<uint32_t>(last - first); }
  };

  // Precondition: every triangle index is < vertex_count. Degenerate triangles contribute only the
  // edges between distinct corners.
  VertexAdjacency(uint32_t vertex_count, const std::vector<Triangle>& triangles);
  // From undirected edges (either direction, repeats allowed). Precondition: every edge joins two
  // distinct vertices < vertex_count.
  VertexAdjacency(uint32_t vertex_count, std::vector<std::pair<uint32_t, uint32_t>> edges);

  uint32_t vertex_count() const { return static_cast<uint32_t>(offsets_.size() - 1); }
  // The distinct neighbours of v (v excluded), in increasing order. Precondition: v < vertex_count().
  Range neighbours(uint32_t v) const {
    return {neighbours_.data() + offsets_[v], neighbours_.data() + offsets_[v + 1]};
  }

 private:
  std::vector<uint32_t> offsets_;
  std::vector<uint32_t> neighbours_;
};

struct SegmentationOptions {
  uint32_t max_iterations = 50;  // cap on refit/sweep iterations per refinement
  double smoothness = 0.5;       // weight of the spatial-coherence term, relative to the mean error
  double ridge = kDefaultAffineRidge;  // relative ridge of the affine fits
  uint32_t split_region = 32;     // vertices of the regions that seed a split (>= 1)
  uint32_t split_iterations = 8;  // cap on the two-cluster Lloyd iterations of a split
  uint32_t split_candidates = 2;  // clusters tried (worst first) when adding a cluster (>= 1)
  // 0: every split trial is refined to convergence; else each only this many iterations, and the best
  // of them is then refined to convergence (a fraction of the work, nearly the same choice).
  uint32_t trial_iterations = 0;
  // 0: the splits and their refinement see every frame; else frame 0 and every stride-th frame, at
  // most this many (the motion that tells clusters apart shows in far fewer frames than long
  // sequences have). The affines of the result are fitted on every frame.
  uint32_t max_frames = 0;
  // Larger meshes are split and refined on patches first (coarse to fine, see the file comment) (>= 1).
  uint32_t max_direct_vertices = 10000;
  uint32_t threads = 1;  // the split trials are refined on this many threads (>= 1; same result for any)
};

struct Segmentation {
  uint32_t cluster_count = 0;                 // K' <= requested K
  std::vector<uint32_t> cluster_of_vertex;    // size V, ids 0..K'-1, first appearances increasing
  std::vector<std::vector<Affine>> affines;   // affines[k][f] maps the rest pose to frame f (all f)
  std::vector<std::vector<uint32_t>> adjacency;  // adjacency[k]: adjacent clusters, increasing
  double error = 0;       // sum over frames and vertices of |A_k(v)(f) x0_v + b_k(v)(f) - x_f,v|^2
  uint32_t iterations = 0;  // refit/sweep iterations performed in total
};

// The split-and-refine sequence (see the file comment) as a state that grows one cluster at a time:
// after grow_to(K), segmentation() equals segment_motion(frames, triangles, K, options).
// Preconditions: as segment_motion, and V >= 1; `triangles` outlives the object.
class ClusterSequence {
 public:
  ClusterSequence(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                  const SegmentationOptions& options = {});
  ~ClusterSequence();
  ClusterSequence(const ClusterSequence&) = delete;
  ClusterSequence& operator=(const ClusterSequence&) = delete;

  uint32_t clusters() const;
  // Adds clusters up to cluster_count; false when no cluster can be split before it is reached.
  bool grow_to(uint32_t cluster_count);
  // The segmentation of the current cluster count (refined on the full mesh, renumbered).
  Segmentation segmentation() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Segments the vertices into at most `cluster_count` clusters (see the file comment).
// Preconditions: frames is non-empty, every frame has the same vertex count V as frames[0], every
// triangle index is < V, cluster_count >= 1. Fewer clusters result when no cluster can be split
// any further (e.g. when cluster_count > V).
Segmentation segment_motion(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                            uint32_t cluster_count, const SegmentationOptions& options = {});

// Regularised least-squares affines of every cluster for every frame: result[k][f].
// Preconditions: as segment_motion; every id in cluster_of_vertex is < cluster_count. An empty
// cluster gets identity affines.
std::vector<std::vector<Affine>> fit_cluster_affines(const FrameSequence& frames,
                                                     const std::vector<uint32_t>& cluster_of_vertex,
                                                     uint32_t cluster_count,
                                                     double ridge = kDefaultAffineRidge);

// Sum over frames and vertices of the squared error of the hard-assignment affine prediction.
// Preconditions: affines[k] has frames.size() entries for every cluster id k used.
double affine_prediction_error(const FrameSequence& frames,
                               const std::vector<uint32_t>& cluster_of_vertex,
                               const std::vector<std::vector<Affine>>& affines);

// Clusters k != l are adjacent when a mesh edge joins a vertex of k and a vertex of l.
// Returns result[k], the clusters adjacent to k in increasing order (a symmetric relation).
std::vector<std::vector<uint32_t>> cluster_adjacency(const std::vector<uint32_t>& cluster_of_vertex,
                                                     uint32_t cluster_count,
                                                     const std::vector<Triangle>& triangles);

struct ClusterCountOptions {
  uint32_t max_clusters = 64;       // upper bound on K (the profile maximum is 64)
  double min_relative_gain = 0.1;   // stop once one step reduces the error by less than this
  SegmentationOptions segmentation;
};

struct ClusterCountChoice {
  Segmentation segmentation;                    // the segmentation of the chosen count
  std::vector<std::pair<uint32_t, double>> trials;  // (requested K, resulting error), in trial order
};

// Chooses the cluster count when the user does not set it. Rule: segment with K = 1, 2, 3, 4, 6, 8,
// 12, 16, 24, 32, 48, 64, ... (each step grows K by a factor 4/3 or 3/2; the list is cut at
// max_clusters, which is itself tried last if it is not in the list) and stop at the first step whose
// relative error reduction (E_prev - E) / E_prev is below min_relative_gain, keeping the previous
// count; a zero error also stops. Since each extra cluster costs 12 affine parameters per frame, a
// step that hardly improves the prediction is not worth its side information. All counts are
// visited in one split-and-refine run, so this costs about one segment_motion with the largest count
// tried, and the returned segmentation equals segment_motion(frames, triangles, chosen K, options).
// Preconditions: as segment_motion; max_clusters >= 1.
ClusterCountChoice choose_cluster_count(const FrameSequence& frames,
                                        const std::vector<Triangle>& triangles,
                                        const ClusterCountOptions& options = {});

}  // namespace famc
