#include "enc/segmentation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include "enc/parallel.h"

namespace famc {

namespace {

std::vector<std::pair<uint32_t, uint32_t>> triangle_edges(uint32_t vertex_count, const std::vector<Triangle>& triangles) {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = t[static_cast<size_t>(i)];
      const uint32_t b = t[static_cast<size_t>((i + 1) % 3)];
      assert(a < vertex_count && b < vertex_count);
      (void)vertex_count;
      if (a != b) edges.emplace_back(a, b);
    }
  }
  return edges;
}

}  // namespace

VertexAdjacency::VertexAdjacency(uint32_t vertex_count, const std::vector<Triangle>& triangles)
    : VertexAdjacency(vertex_count, triangle_edges(vertex_count, triangles)) {}

VertexAdjacency::VertexAdjacency(uint32_t vertex_count, std::vector<std::pair<uint32_t, uint32_t>> edges) {
  const size_t one_way = edges.size();
  for (size_t i = 0; i < one_way; ++i) edges.emplace_back(edges[i].second, edges[i].first);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  offsets_.assign(static_cast<size_t>(vertex_count) + 1, 0);
  neighbours_.reserve(edges.size());
  for (const auto& [a, b] : edges) {
    assert(a < vertex_count && b < vertex_count && a != b);
    ++offsets_[a + 1];
    neighbours_.push_back(b);
  }
  for (size_t v = 0; v < vertex_count; ++v) offsets_[v + 1] += offsets_[v];
}

namespace {

constexpr size_t kAffineCoefficients = 12;  // [A | b] row-major, as Affine::parameters()

// Vertex trajectories in vertex-major order (all frames of a vertex are contiguous, which is the
// access pattern of both the refit and the error evaluation), relative to the rest-pose centroid so
// that the moments do not suffer from cancellation when the mesh lies far from the origin.
class Trajectories {
 public:
  explicit Trajectories(const FrameSequence& frames)
      : vertices_(static_cast<uint32_t>(frames[0].size())),
        frames_(static_cast<uint32_t>(frames.size())) {
    for (const Point3& p : frames[0]) origin_ += Eigen::Vector3d(p[0], p[1], p[2]);
    if (vertices_ > 0) origin_ /= static_cast<double>(vertices_);
    positions_.resize(static_cast<size_t>(vertices_) * frames_ * 3);
    for (uint32_t f = 0; f < frames_; ++f) {
      assert(frames[f].size() == vertices_);
      for (uint32_t v = 0; v < vertices_; ++v) {
        double* p = &positions_[(static_cast<size_t>(v) * frames_ + f) * 3];
        for (size_t c = 0; c < 3; ++c) p[c] = frames[f][v][c] - origin_[static_cast<Eigen::Index>(c)];
      }
    }
  }

  uint32_t vertices() const { return vertices_; }
  uint32_t frames() const { return frames_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  // The 3 * frames() coordinates of vertex v, frame by frame; the first three are the rest position.
  const double* trajectory(uint32_t v) const {
    return &positions_[static_cast<size_t>(v) * frames_ * 3];
  }
  Eigen::Vector3d rest(uint32_t v) const { return Eigen::Vector3d(trajectory(v)); }

 private:
  uint32_t vertices_;
  uint32_t frames_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<double> positions_;
};

// Per-cluster, per-frame affines (in the centred coordinates of Trajectories), flat:
// coefficients[(k * frames + f) * 12 + i].
struct ClusterMotion {
  uint32_t frames = 0;
  std::vector<double> coefficients;

  const double* at(uint32_t k, uint32_t f) const {
    return &coefficients[(static_cast<size_t>(k) * frames + f) * kAffineCoefficients];
  }
};

std::vector<RestMoments> vertex_rest_moments(const Trajectories& traj) {
  std::vector<RestMoments> moments(traj.vertices(), RestMoments::Zero());
  for (uint32_t v = 0; v < traj.vertices(); ++v) accumulate_rest_moments(moments[v], traj.rest(v));
  return moments;
}

// Least-squares moments of the vertex sets of several clusters, updatable vertex by vertex: moving
// a vertex costs O(F) instead of the O(V F) of a refit from scratch.
class ClusterMoments {
 public:
  ClusterMoments(uint32_t frames, uint32_t clusters) : frames_(frames) { resize(clusters); }

  // Adds empty clusters up to `clusters`.
  void resize(uint32_t clusters) {
    rest_.resize(clusters, RestMoments::Zero());
    cross_.resize(static_cast<size_t>(clusters) * frames_, CrossMoments::Zero());
    energy_.resize(clusters, 0.0);
  }

  // Adds (sign = 1) or removes (sign = -1) vertex v, whose homogeneous outer product is `outer`, to
  // or from cluster k.
  void add(const Trajectories& traj, uint32_t v, const RestMoments& outer, uint32_t k, double sign) {
    rest_[k] += sign * outer;
    const double* t = traj.trajectory(v);
    const Eigen::Vector4d h = sign * Eigen::Vector4d(t[0], t[1], t[2], 1.0);
    CrossMoments* c = &cross_[static_cast<size_t>(k) * frames_];
    double energy = 0;
    for (uint32_t f = 0; f < frames_; ++f) {
      const Eigen::Map<const Eigen::Vector3d> y(t + 3 * f);
      c[f].noalias() += h * y.transpose();
      energy += y.squaredNorm();
    }
    energy_[k] += sign * energy;
  }

  // Solves the affines of every cluster and frame into `motion` and returns the squared error of
  // each cluster, evaluated from the moments: for one cluster and frame with P = [A | b]^T (4x3),
  //   sum_v |P^T x~_v - y_v|^2 = tr(P^T M P) - 2 tr(P^T N) + sum_v |y_v|^2.
  // This cancels down to about eps * sum_v |y_v|^2: accurate enough to compare clusters and trials
  // and to scale the coherence term, not for reporting near-zero errors.
  std::vector<double> solve(double ridge, ClusterMotion& motion) const {
    const uint32_t clusters = static_cast<uint32_t>(rest_.size());
    motion.frames = frames_;
    motion.coefficients.resize(static_cast<size_t>(clusters) * frames_ * kAffineCoefficients);
    std::vector<double> error(clusters);
    for (uint32_t k = 0; k < clusters; ++k) {
      const AffineSolver solver(rest_[k], ridge);
      double e = energy_[k];
      for (uint32_t f = 0; f < frames_; ++f) {
        const CrossMoments& n = cross_[static_cast<size_t>(k) * frames_ + f];
        const Affine a = solver.solve(n);
        Eigen::Matrix<double, 4, 3> p;
        p.topRows<3>() = a.A.transpose();
        p.row(3) = a.b.transpose();
        e += (p.transpose() * rest_[k] * p).trace() - 2.0 * (p.transpose() * n).trace();
        const std::array<double, 12> q = a.parameters();
        std::copy(q.begin(), q.end(), &motion.coefficients[(static_cast<size_t>(k) * frames_ + f) * kAffineCoefficients]);
      }
      error[k] = std::max(e, 0.0);
    }
    return error;
  }

 private:
  uint32_t frames_;
  std::vector<RestMoments> rest_;      // per cluster
  std::vector<CrossMoments> cross_;    // per cluster and frame
  std::vector<double> energy_;         // per cluster: sum over frames and vertices of |y|^2
};

// Fits the affines of `clusters` clusters, the vertices members[i] belonging to cluster
// member_labels[i].
void fit_motion(const Trajectories& traj, const std::vector<RestMoments>& outer,
                const std::vector<uint32_t>& members, const std::vector<uint32_t>& member_labels,
                uint32_t clusters, double ridge, ClusterMotion& motion) {
  ClusterMoments moments(traj.frames(), clusters);
  for (size_t i = 0; i < members.size(); ++i) moments.add(traj, members[i], outer[members[i]], member_labels[i], 1.0);
  moments.solve(ridge, motion);
}

// Trajectory error of vertex v under the affines of cluster k. The summation stops early once the
// partial sum exceeds `bound` (the result is then some value > bound): callers that only compare
// against a bound skip most of the work for clearly worse candidates.
double vertex_error(const Trajectories& traj, const ClusterMotion& motion, uint32_t v, uint32_t k,
                    double bound = std::numeric_limits<double>::infinity()) {
  const double* t = traj.trajectory(v);
  const double x = t[0], y = t[1], z = t[2];
  const double* a = motion.at(k, 0);
  double error = 0;
  for (uint32_t f = 0; f < traj.frames(); ++f, a += kAffineCoefficients) {
    const double* p = t + 3 * f;
    const double dx = a[0] * x + a[1] * y + a[2] * z + a[3] - p[0];
    const double dy = a[4] * x + a[5] * y + a[6] * z + a[7] - p[1];
    const double dz = a[8] * x + a[9] * y + a[10] * z + a[11] - p[2];
    error += dx * dx + dy * dy + dz * dz;
    if (error > bound) break;
  }
  return error;
}

// Two-means clustering of the rows of `features` (rows x dim, row-major), seeded by the farthest
// pair heuristic: the row of largest norm, then the row farthest from it. Returns per-row labels
// 0/1, or nothing when all rows coincide.
std::vector<uint32_t> two_means(const std::vector<double>& features, size_t dim, uint32_t iterations) {
  const size_t rows = features.size() / dim;
  const auto row = [&](size_t i) { return &features[i * dim]; };
  const auto distance = [&](const double* a, const double* b) {
    double d = 0;
    for (size_t j = 0; j < dim; ++j) d += (a[j] - b[j]) * (a[j] - b[j]);
    return d;
  };
  const std::vector<double> zero(dim, 0.0);
  size_t first = 0, second = 0;
  double best = -1;
  for (size_t i = 0; i < rows; ++i) {
    const double d = distance(row(i), zero.data());
    if (d > best) best = d, first = i;
  }
  best = 0;
  for (size_t i = 0; i < rows; ++i) {
    const double d = distance(row(i), row(first));
    if (d > best) best = d, second = i;
  }
  if (!(best > 0)) return {};
  std::vector<double> centres(row(first), row(first) + dim);
  centres.insert(centres.end(), row(second), row(second) + dim);
  std::vector<uint32_t> labels(rows, 0);
  for (uint32_t it = 0; it <= iterations; ++it) {
    bool changed = false;
    std::array<size_t, 2> counts{};
    for (size_t i = 0; i < rows; ++i) {
      const uint32_t l = distance(row(i), &centres[dim]) < distance(row(i), centres.data()) ? 1 : 0;
      changed |= l != labels[i];
      labels[i] = l;
      ++counts[l];
    }
    if ((it > 0 && !changed) || it == iterations) break;
    std::fill(centres.begin(), centres.end(), 0.0);
    for (size_t i = 0; i < rows; ++i) {
      for (size_t j = 0; j < dim; ++j) centres[labels[i] * dim + j] += row(i)[j] / static_cast<double>(counts[labels[i]]);
    }
  }
  return labels;
}

// What all stages of the segmentation of one sequence share.
struct Problem {
  Problem(const FrameSequence& frames, VertexAdjacency mesh_adjacency, const SegmentationOptions& o)
      : traj(frames),
        adjacency(std::move(mesh_adjacency)),
        options(o),
        vertex_moments(vertex_rest_moments(traj)),
        all_vertices(traj.vertices()) {
    std::iota(all_vertices.begin(), all_vertices.end(), 0u);
  }

  const Trajectories traj;
  const VertexAdjacency adjacency;
  const SegmentationOptions& options;
  const std::vector<RestMoments> vertex_moments;  // per-vertex homogeneous outer products
  std::vector<uint32_t> all_vertices;             // 0..V-1
};

// State of the split-and-refine minimisation (see the header). Copyable, so that alternative
// splits can be tried on copies.
class Segmenter {
 public:
  // One cluster holding every vertex.
  explicit Segmenter(const Problem& problem) : Segmenter(problem, std::vector<uint32_t>(problem.traj.vertices(), 0), 1) {}

  // The partition `labels` into `clusters` clusters. Precondition: every label < clusters.
  Segmenter(const Problem& problem, std::vector<uint32_t> labels, uint32_t clusters)
      : p_(&problem), labels_(std::move(labels)), counts_(clusters, 0), moments_(problem.traj.frames(), clusters) {
    for (uint32_t k : labels_) ++counts_[k];
    rebuild_moments();
  }

  uint32_t clusters() const { return static_cast<uint32_t>(counts_.size()); }
  const std::vector<uint32_t>& labels() const { return labels_; }
  // Refit/sweep iterations performed so far, including those of rejected split trials.
  uint32_t iterations() const { return iterations_; }

  // Alternates refits and coherent reassignment sweeps until no vertex moves or max_iterations is
  // reached; a cluster that becomes empty is refilled by splitting the worst one (at most once per
  // cluster and call, so the loop terminates).
  void refine() { refine(p_->options.max_iterations); }
  void refine(uint32_t max_iterations) {
    rebuild_moments();  // drops the rounding drift of the incremental updates
    uint32_t refills_left = clusters();
    for (uint32_t it = 0; it < max_iterations; ++it) {
      ++iterations_;
      const std::vector<double> error = solve();
      const double total = std::accumulate(error.begin(), error.end(), 0.0);
      const uint32_t changes = sweep(p_->options.smoothness * total / p_->traj.vertices());
      bool refilled = false;
      for (uint32_t k = 0; k < clusters() && refills_left > 0; ++k) {
        if (counts_[k] != 0) continue;
        --refills_left;
        refilled |= split_worst_into(k);
      }
      if (changes == 0 && !refilled) break;
    }
  }

  // Adds one cluster. Each of the `split_candidates` worst-predicted clusters is split, in two
  // variants: as split, and with both parts made connected (connect_pieces). Every trial is refined
  // and the one with the lowest error is kept. A split followed by refinement is a greedy step that
  // may settle in a poor local minimum, and which variant avoids it depends on the mesh: a part made
  // of distant regions is right when they truly move alike (e.g. separate mesh components of one
  // rigid piece), but a trap when they only happen to suit the same local model, since boundary
  // moves cannot repair it. Returns false when no cluster can be split.
  bool add_cluster() {
    const std::vector<double> error = solve();
    const uint32_t target = clusters();
    uint32_t spent = 0;
    uint32_t split_clusters = 0;
    std::vector<Segmenter> trials;
    for (uint32_t k : worst_first(error)) {
      if (split_clusters == p_->options.split_candidates) break;
      if (counts_[k] < 2) continue;
      Segmenter as_split(*this);
      as_split.add_empty_cluster();
      if (!as_split.split(k, target)) continue;
      ++split_clusters;
      Segmenter connected(as_split);
      const bool distinct = connected.connect_pieces(k, target) != 0;
      trials.push_back(std::move(as_split));
      if (distinct) trials.push_back(std::move(connected));
    }
    if (trials.empty()) return false;
    // Each trial refined (with trial_iterations, only that far: its rank is settled early), in parallel.
    const uint32_t cap = p_->options.trial_iterations > 0 ? p_->options.trial_iterations : p_->options.max_iterations;
    std::vector<double> trial_error(trials.size());
    parallel_for(static_cast<uint32_t>(trials.size()), p_->options.threads, [&](uint32_t i) {
      trials[i].refine(cap);
      trial_error[i] = trials[i].total_error();
    });
    size_t best = 0;
    double best_error = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < trials.size(); ++i) {
      spent += trials[i].iterations_ - iterations_;
      if (trial_error[i] < best_error) best_error = trial_error[i], best = i;
    }
    const uint32_t iterations = iterations_ + spent;
    *this = std::move(trials[best]);
    iterations_ = iterations;
    if (cap < p_->options.max_iterations) refine(p_->options.max_iterations);
    return true;
  }

  // Total error of the current partition under freshly fitted affines.
  double total_error() {
    const std::vector<double> error = solve();
    return std::accumulate(error.begin(), error.end(), 0.0);
  }

 private:
  void move(uint32_t v, uint32_t k) {
    moments_.add(p_->traj, v, p_->vertex_moments[v], labels_[v], -1.0);
    moments_.add(p_->traj, v, p_->vertex_moments[v], k, 1.0);
    --counts_[labels_[v]];
    ++counts_[k];
    labels_[v] = k;
  }

  void add_empty_cluster() {
    counts_.push_back(0);
    moments_.resize(clusters());
  }

  void rebuild_moments() {
    moments_ = ClusterMoments(p_->traj.frames(), clusters());
    for (uint32_t v = 0; v < p_->traj.vertices(); ++v) moments_.add(p_->traj, v, p_->vertex_moments[v], labels_[v], 1.0);
  }

  // Refits motion_ to the current labels and returns the error of every cluster.
  std::vector<double> solve() { return moments_.solve(p_->options.ridge, motion_); }

  // One in-order sweep of iterated conditional modes (see the header). Ties keep the current
  // cluster, so a sweep never increases the energy and the iteration settles.
  uint32_t sweep(double beta) {
    uint32_t changes = 0;
    std::vector<std::pair<uint32_t, uint32_t>> candidates;  // (cluster, neighbours in it)
    for (uint32_t v = 0; v < p_->traj.vertices(); ++v) {
      const uint32_t own = labels_[v];
      const VertexAdjacency::Range ring = p_->adjacency.neighbours(v);
      candidates.clear();
      uint32_t own_neighbours = 0;
      for (uint32_t u : ring) {
        const uint32_t k = labels_[u];
        if (k == own) {
          ++own_neighbours;
          continue;
        }
        auto it = std::find_if(candidates.begin(), candidates.end(),
                               [k](const auto& c) { return c.first == k; });
        if (it == candidates.end()) {
          candidates.emplace_back(k, 1);
        } else {
          ++it->second;
        }
      }
      if (candidates.empty()) continue;  // interior vertex: nothing to decide
      uint32_t best = own;
      double best_cost = vertex_error(p_->traj, motion_, v, own) + beta * (ring.size() - own_neighbours);
      for (const auto& [k, n] : candidates) {
        const double penalty = beta * (ring.size() - n);
        if (penalty >= best_cost) continue;
        const double cost = vertex_error(p_->traj, motion_, v, k, best_cost - penalty) + penalty;
        if (cost < best_cost) {
          best_cost = cost;
          best = k;
        }
      }
      if (best != own) {
        move(v, best);
        ++changes;
      }
    }
    return changes;
  }

  // Cluster ids by decreasing error (ties: lower id first).
  static std::vector<uint32_t> worst_first(const std::vector<double>& error) {
    std::vector<uint32_t> order(error.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return error[a] > error[b]; });
    return order;
  }

  // Splits the cluster with the largest error (the next one if it cannot be split) so that part of
  // it becomes cluster `target`, which must be empty. Returns whether a split happened.
  bool split_worst_into(uint32_t target) {
    const std::vector<double> error = solve();
    for (uint32_t k : worst_first(error)) {
      if (counts_[k] >= 2 && split(k, target)) return true;
    }
    return false;
  }

  // Splits cluster `source` in two, the second part going to cluster `target`, following the
  // motion: the member worst predicted by the source affines seeds a small region (its nearest
  // members along the mesh) with its own local affines, the member worst predicted by those seeds a
  // second region, every member goes to the better of the two local models, and a few two-cluster
  // Lloyd iterations sharpen the result. Local models are not biased by the compromise the single
  // source affine makes between the sub-motions. When the source error is at rounding-noise level
  // (the motion is already exact), the split is made by rest position instead, which keeps both
  // parts compact. Precondition: motion_ fits the current labels.
  bool split(uint32_t source, uint32_t target) {
    const Trajectories& traj = p_->traj;
    std::vector<uint32_t> members;
    for (uint32_t v = 0; v < traj.vertices(); ++v) {
      if (labels_[v] == source) members.push_back(v);
    }
    const size_t n = members.size();
    std::vector<double> error(n), rest(3 * n);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < n; ++i) {
      error[i] = vertex_error(traj, motion_, members[i], source);
      std::copy_n(traj.trajectory(members[i]), 3, &rest[3 * i]);
      mean += traj.rest(members[i]);
    }
    mean /= static_cast<double>(n);
    double spread = 0;
    for (uint32_t v : members) spread += (traj.rest(v) - mean).squaredNorm();
    // Exactly fitted motion leaves rounding noise, far below 1e-10 of the cluster size per frame.
    const double worst = *std::max_element(error.begin(), error.end());
    const bool by_motion = worst > 1e-20 * traj.frames() * spread / static_cast<double>(n);
    std::vector<uint32_t> part =
        by_motion ? split_by_local_motion(members, error) : two_means(rest, 3, p_->options.split_iterations);
    const auto splits = [](const std::vector<uint32_t>& labels) {
      const size_t second = static_cast<size_t>(std::count(labels.begin(), labels.end(), 1u));
      return second != 0 && second != labels.size();
    };
    if (!splits(part)) return false;
    if (by_motion) {
      ClusterMotion pair;
      for (uint32_t it = 0; it < p_->options.split_iterations; ++it) {
        fit_motion(traj, p_->vertex_moments, members, part, 2, p_->options.ridge, pair);
        std::vector<uint32_t> next(n);
        for (size_t i = 0; i < n; ++i) {
          const double e0 = vertex_error(traj, pair, members[i], 0);
          next[i] = vertex_error(traj, pair, members[i], 1, e0) < e0 ? 1 : 0;
        }
        if (next == part || !splits(next)) break;
        part = std::move(next);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      if (part[i] != part[0]) move(members[i], target);
    }
    return true;
  }

  // Two local motion models for split(): labels 0/1 of `members` (error: their source errors).
  std::vector<uint32_t> split_by_local_motion(const std::vector<uint32_t>& members,
                                              const std::vector<double>& error) const {
    constexpr uint32_t kOutside = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> index(p_->traj.vertices(), kOutside);  // member index of each vertex
    for (size_t i = 0; i < members.size(); ++i) index[members[i]] = static_cast<uint32_t>(i);
    // Affines of the members nearest to members[seed] (breadth first on the mesh). A region is at
    // most a quarter of the cluster, so that it stays local also in a small cluster.
    const size_t region_size = std::clamp<size_t>(members.size() / 4, 1, p_->options.split_region);
    const auto local_model = [&](size_t seed) {
      std::vector<uint32_t> region{members[seed]};
      std::vector<bool> taken(members.size(), false);
      taken[seed] = true;
      for (size_t head = 0; head < region.size() && region.size() < region_size; ++head) {
        for (uint32_t u : p_->adjacency.neighbours(region[head])) {
          const uint32_t j = index[u];
          if (j == kOutside || taken[j] || region.size() >= region_size) continue;
          taken[j] = true;
          region.push_back(u);
        }
      }
      ClusterMotion model;
      fit_motion(p_->traj, p_->vertex_moments, region, std::vector<uint32_t>(region.size(), 0), 1,
                 p_->options.ridge, model);
      return model;
    };
    const auto argmax = [](const std::vector<double>& values) {
      return static_cast<size_t>(std::max_element(values.begin(), values.end()) - values.begin());
    };
    const ClusterMotion first = local_model(argmax(error));
    std::vector<double> first_error(members.size());
    for (size_t i = 0; i < members.size(); ++i) first_error[i] = vertex_error(p_->traj, first, members[i], 0);
    const ClusterMotion second = local_model(argmax(first_error));
    std::vector<uint32_t> part(members.size());
    for (size_t i = 0; i < members.size(); ++i) {
      part[i] = vertex_error(p_->traj, second, members[i], 0, first_error[i]) < first_error[i] ? 1 : 0;
    }
    return part;
  }

  // Makes clusters a and b connected: each keeps its largest connected piece, and every other
  // piece joins the adjacent cluster it shares the most mesh edges with (a piece without any, e.g. a
  // separate mesh component, stays). Returns the number of vertices moved.
  uint32_t connect_pieces(uint32_t a, uint32_t b) {
    const uint32_t vertex_count = p_->traj.vertices();
    std::vector<uint32_t> piece_of(vertex_count, std::numeric_limits<uint32_t>::max());
    std::vector<std::vector<uint32_t>> pieces;
    std::vector<uint32_t> largest(clusters(), std::numeric_limits<uint32_t>::max());
    for (uint32_t start = 0; start < vertex_count; ++start) {
      if (piece_of[start] != std::numeric_limits<uint32_t>::max() || (labels_[start] != a && labels_[start] != b)) continue;
      const uint32_t id = static_cast<uint32_t>(pieces.size());
      std::vector<uint32_t> piece{start};
      piece_of[start] = id;
      for (size_t head = 0; head < piece.size(); ++head) {
        for (uint32_t u : p_->adjacency.neighbours(piece[head])) {
          if (piece_of[u] == std::numeric_limits<uint32_t>::max() && labels_[u] == labels_[start]) {
            piece_of[u] = id;
            piece.push_back(u);
          }
        }
      }
      uint32_t& best = largest[labels_[start]];
      if (best == std::numeric_limits<uint32_t>::max() || piece.size() > pieces[best].size()) best = id;
      pieces.push_back(std::move(piece));
    }
    std::vector<uint32_t> shared(clusters(), 0);
    uint32_t moved = 0;
    for (uint32_t id = 0; id < pieces.size(); ++id) {
      const uint32_t own = labels_[pieces[id][0]];
      if (largest[own] == id) continue;
      std::fill(shared.begin(), shared.end(), 0u);
      for (uint32_t v : pieces[id]) {
        for (uint32_t u : p_->adjacency.neighbours(v)) {
          if (labels_[u] != own) ++shared[labels_[u]];
        }
      }
      const uint32_t to = static_cast<uint32_t>(std::max_element(shared.begin(), shared.end()) - shared.begin());
      if (shared[to] == 0) continue;
      for (uint32_t v : pieces[id]) move(v, to);
      moved += static_cast<uint32_t>(pieces[id].size());
    }
    return moved;
  }

  const Problem* p_;
  std::vector<uint32_t> labels_;
  std::vector<uint32_t> counts_;
  ClusterMoments moments_;  // of the current labels, updated by move()
  ClusterMotion motion_;    // affines solved from moments_ at some recent state of the labels
  uint32_t iterations_ = 0;
};

// Drops unused ids and renumbers the rest in order of first appearance; returns the new count.
uint32_t renumber_by_first_appearance(std::vector<uint32_t>& labels, uint32_t clusters) {
  constexpr uint32_t kUnset = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> map(clusters, kUnset);
  uint32_t next = 0;
  for (uint32_t& k : labels) {
    if (map[k] == kUnset) map[k] = next++;
    k = map[k];
  }
  return next;
}

// Converts centred-coordinate affines to affines of the original coordinates:
// A (x - o) + b' + o = A x + (b' + o - A o).
std::vector<std::vector<Affine>> to_affines(const ClusterMotion& motion, uint32_t clusters,
                                            const Eigen::Vector3d& origin) {
  std::vector<std::vector<Affine>> affines(clusters, std::vector<Affine>(motion.frames));
  for (uint32_t k = 0; k < clusters; ++k) {
    for (uint32_t f = 0; f < motion.frames; ++f) {
      std::array<double, 12> p;
      std::copy_n(motion.at(k, f), kAffineCoefficients, p.begin());
      Affine& a = affines[k][f];
      a = Affine::from_parameters(p);
      a.b += origin - a.A * origin;
    }
  }
  return affines;
}

// The final partition: renumbered, with refitted affines, its exact error and its adjacency.
Segmentation finish(const Problem& problem, const std::vector<Triangle>& triangles, std::vector<uint32_t> labels,
                    uint32_t clusters, uint32_t iterations) {
  const Trajectories& traj = problem.traj;
  Segmentation seg;
  seg.iterations = iterations;
  seg.cluster_of_vertex = std::move(labels);
  seg.cluster_count = renumber_by_first_appearance(seg.cluster_of_vertex, clusters);
  ClusterMotion motion;
  fit_motion(traj, problem.vertex_moments, problem.all_vertices, seg.cluster_of_vertex, seg.cluster_count,
             problem.options.ridge, motion);
  for (uint32_t v = 0; v < traj.vertices(); ++v) seg.error += vertex_error(traj, motion, v, seg.cluster_of_vertex[v]);
  seg.affines = to_affines(motion, seg.cluster_count, traj.origin());
  seg.adjacency = cluster_adjacency(seg.cluster_of_vertex, seg.cluster_count, triangles);
  return seg;
}

// Connected patches of at most `size` vertices, each grown breadth first from the smallest vertex
// not yet in a patch, which represents it.
struct Patches {
  std::vector<uint32_t> patch_of;        // per vertex
  std::vector<uint32_t> representative;  // per patch
};

Patches grow_patches(const VertexAdjacency& adjacency, uint32_t size) {
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  Patches p;
  p.patch_of.assign(adjacency.vertex_count(), kNone);
  std::vector<uint32_t> members;
  for (uint32_t seed = 0; seed < adjacency.vertex_count(); ++seed) {
    if (p.patch_of[seed] != kNone) continue;
    const uint32_t id = static_cast<uint32_t>(p.representative.size());
    p.representative.push_back(seed);
    members.assign(1, seed);
    p.patch_of[seed] = id;
    for (size_t head = 0; head < members.size() && members.size() < size; ++head)
      for (uint32_t u : adjacency.neighbours(members[head])) {
        if (p.patch_of[u] != kNone || members.size() >= size) continue;
        p.patch_of[u] = id;
        members.push_back(u);
      }
  }
  return p;
}

// The split-and-refine sequence of one animation. A mesh of at most options.max_direct_vertices
// vertices is split and refined as it is. A larger one is coarse to fine: it is cut into patches of
// ceil(V / max_direct_vertices) vertices, the splits and their refinement run on one representative
// vertex per patch (patches adjacent when a mesh edge joins them), and the full mesh is only refined
// from the labels its patches carry down. The refinement moves cluster boundaries by about one ring
// per sweep, so on the full mesh the sweeps that follow every split would grow with the clusters'
// diameter in vertices, making the encoder superlinear in V; on the patches they do not. With
// options.max_frames, both work on a subsample of the frames; the affines of the result are fitted
// on all of them.
class SplitSequence {
 public:
  SplitSequence(const FrameSequence& frames, const std::vector<Triangle>& triangles, const SegmentationOptions& o)
      : triangles_(triangles), full_(frames, VertexAdjacency(static_cast<uint32_t>(frames[0].size()), triangles), o) {
    const uint32_t V = full_.traj.vertices();
    const FrameSequence* work_frames = &frames;
    FrameSequence subsampled;
    if (o.max_frames > 0 && frames.size() > o.max_frames) {
      // Frame 0 (the rest pose) and every stride-th frame after it.
      const size_t stride = (frames.size() + o.max_frames - 1) / o.max_frames;
      for (size_t f = 0; f < frames.size(); f += stride) subsampled.push_back(frames[f]);
      sub_ = std::make_unique<Problem>(subsampled, full_.adjacency, o);
      work_frames = &subsampled;
    }
    if (V > o.max_direct_vertices) {
      const uint32_t patch_size = (V + o.max_direct_vertices - 1) / o.max_direct_vertices;
      patches_ = grow_patches(full_.adjacency, patch_size);
      // The regions that seed a split keep their extent on the mesh: fewer, larger vertices.
      coarse_options_ = o;
      coarse_options_.split_region = std::max(1u, o.split_region / patch_size);
      const size_t P = patches_.representative.size();
      FrameSequence coarse_frames(work_frames->size(), std::vector<Point3>(P));
      for (size_t f = 0; f < work_frames->size(); ++f)
        for (size_t i = 0; i < P; ++i) coarse_frames[f][i] = (*work_frames)[f][patches_.representative[i]];
      std::vector<std::pair<uint32_t, uint32_t>> edges;
      for (uint32_t v = 0; v < V; ++v)
        for (uint32_t u : full_.adjacency.neighbours(v))
          if (patches_.patch_of[u] != patches_.patch_of[v]) edges.emplace_back(patches_.patch_of[v], patches_.patch_of[u]);
      coarse_ = std::make_unique<Problem>(coarse_frames, VertexAdjacency(static_cast<uint32_t>(P), std::move(edges)),
                                          coarse_options_);
    }
    segmenter_ = std::make_unique<Segmenter>(coarse_ ? *coarse_ : fine());
    segmenter_->refine();
  }
  SplitSequence(const SplitSequence&) = delete;
  SplitSequence& operator=(const SplitSequence&) = delete;

  uint32_t clusters() const { return segmenter_->clusters(); }
  // Adds one cluster (Segmenter::add_cluster); false when no cluster can be split.
  bool add_cluster() { return segmenter_->add_cluster(); }

  // The partition of the current cluster count on the full mesh.
  Segmentation segmentation() const {
    if (!coarse_) return finish(full_, triangles_, segmenter_->labels(), clusters(), segmenter_->iterations());
    std::vector<uint32_t> labels(full_.traj.vertices());
    for (uint32_t v = 0; v < labels.size(); ++v) labels[v] = segmenter_->labels()[patches_.patch_of[v]];
    Segmenter refined(fine(), std::move(labels), clusters());
    refined.refine();
    return finish(full_, triangles_, refined.labels(), refined.clusters(),
                  segmenter_->iterations() + refined.iterations());
  }

 private:
  // Every vertex, on the frames the splits see.
  const Problem& fine() const { return sub_ ? *sub_ : full_; }

  const std::vector<Triangle>& triangles_;
  const Problem full_;                  // every vertex, every frame
  std::unique_ptr<const Problem> sub_;  // every vertex, subsampled frames
  SegmentationOptions coarse_options_;
  std::unique_ptr<const Problem> coarse_;  // one vertex per patch
  Patches patches_;
  std::unique_ptr<Segmenter> segmenter_;
};

}  // namespace

struct ClusterSequence::State {
  State(const FrameSequence& frames, const std::vector<Triangle>& triangles, const SegmentationOptions& o)
      : options(o), sequence(frames, triangles, options) {}
  const SegmentationOptions options;
  SplitSequence sequence;
};

ClusterSequence::ClusterSequence(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                                 const SegmentationOptions& options)
    : state_(std::make_unique<State>(frames, triangles, options)) {}

ClusterSequence::~ClusterSequence() = default;

uint32_t ClusterSequence::clusters() const { return state_->sequence.clusters(); }

bool ClusterSequence::grow_to(uint32_t cluster_count) {
  while (state_->sequence.clusters() < cluster_count)
    if (!state_->sequence.add_cluster()) return false;
  return true;
}

Segmentation ClusterSequence::segmentation() const { return state_->sequence.segmentation(); }

Segmentation segment_motion(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                            uint32_t cluster_count, const SegmentationOptions& options) {
  assert(!frames.empty() && cluster_count >= 1);
  if (frames[0].empty()) return {};
  ClusterSequence sequence(frames, triangles, options);
  sequence.grow_to(cluster_count);
  return sequence.segmentation();
}

std::vector<std::vector<Affine>> fit_cluster_affines(const FrameSequence& frames,
                                                     const std::vector<uint32_t>& cluster_of_vertex,
                                                     uint32_t cluster_count, double ridge) {
  assert(!frames.empty() && cluster_of_vertex.size() == frames[0].size());
  const Trajectories traj(frames);
  ClusterMotion motion;
  std::vector<uint32_t> all(traj.vertices());
  std::iota(all.begin(), all.end(), 0u);
  fit_motion(traj, vertex_rest_moments(traj), all, cluster_of_vertex, cluster_count, ridge, motion);
  return to_affines(motion, cluster_count, traj.origin());
}

double affine_prediction_error(const FrameSequence& frames,
                               const std::vector<uint32_t>& cluster_of_vertex,
                               const std::vector<std::vector<Affine>>& affines) {
  double error = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (size_t v = 0; v < cluster_of_vertex.size(); ++v) {
      const Point3& r = frames[0][v];
      const Point3& t = frames[f][v];
      const Eigen::Vector3d p = affines[cluster_of_vertex[v]][f].apply(Eigen::Vector3d(r[0], r[1], r[2]));
      error += (p - Eigen::Vector3d(t[0], t[1], t[2])).squaredNorm();
    }
  }
  return error;
}

std::vector<std::vector<uint32_t>> cluster_adjacency(const std::vector<uint32_t>& cluster_of_vertex,
                                                     uint32_t cluster_count,
                                                     const std::vector<Triangle>& triangles) {
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = cluster_of_vertex[t[static_cast<size_t>(i)]];
      const uint32_t b = cluster_of_vertex[t[static_cast<size_t>((i + 1) % 3)]];
      if (a == b) continue;
      pairs.emplace_back(a, b);
      pairs.emplace_back(b, a);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::vector<uint32_t>> adjacency(cluster_count);
  for (const auto& [a, b] : pairs) {
    assert(a < cluster_count && b < cluster_count);
    adjacency[a].push_back(b);
  }
  return adjacency;
}

ClusterCountChoice choose_cluster_count(const FrameSequence& frames,
                                        const std::vector<Triangle>& triangles,
                                        const ClusterCountOptions& options) {
  assert(options.max_clusters >= 1);
  // 1, 2, 3, 4, 6, 8, 12, ...: powers of two and their 3/2 multiples, cut at max_clusters.
  std::vector<uint32_t> counts{1};
  for (uint32_t p = 2; p <= options.max_clusters; p *= 2) {
    counts.push_back(p);
    if (p + p / 2 <= options.max_clusters) counts.push_back(p + p / 2);
    if (p > options.max_clusters / 2) break;
  }
  if (counts.back() != options.max_clusters) counts.push_back(options.max_clusters);

  // segment_motion(K) is the state of the split-and-refine sequence after K - 1 splits, so one run
  // visits every candidate count, and the chosen segmentation equals segment_motion(chosen K).
  ClusterCountChoice choice;
  if (frames[0].empty()) return choice;
  ClusterSequence sequence(frames, triangles, options.segmentation);
  for (uint32_t k : counts) {
    const bool exhausted = !sequence.grow_to(k);
    Segmentation seg = sequence.segmentation();
    choice.trials.emplace_back(k, seg.error);
    if (choice.trials.size() > 1) {
      const double previous = choice.segmentation.error;
      if (!(previous > 0) || previous - seg.error < options.min_relative_gain * previous) break;
    }
    choice.segmentation = std::move(seg);
    if (exhausted) break;
  }
  return choice;
}

}  // namespace famc
