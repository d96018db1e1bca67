#include "enc/skinning.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace famc {
namespace {

// Clusters adjacent to `own` that own a vertex in the 1-ring or 2-ring of v, in increasing order.
std::vector<uint32_t> neighbour_clusters(uint32_t v, const VertexAdjacency& mesh,
                                         const Segmentation& seg) {
  const uint32_t own = seg.cluster_of_vertex[v];
  const std::vector<uint32_t>& adjacent = seg.adjacency[own];
  std::vector<uint32_t> found;
  const auto consider = [&](uint32_t u) {
    const uint32_t k = seg.cluster_of_vertex[u];
    if (k != own && std::binary_search(adjacent.begin(), adjacent.end(), k)) found.push_back(k);
  };
  for (uint32_t u : mesh.neighbours(v)) {
    consider(u);
    for (uint32_t w : mesh.neighbours(u)) consider(w);
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

// Minimises w^T G w subject to w >= 0 and sum w = 1 (G symmetric positive definite) by a primal
// active-set method started from w = e_0. On the free set F the equality-constrained minimiser is
// z = G_FF^-1 1 / (1^T G_FF^-1 1); a fixed variable j is released when its Lagrange multiplier
// (grad_j - grad_F) is negative, and a free variable is fixed when a step toward z would make it
// negative.
Eigen::VectorXd simplex_least_squares(const Eigen::MatrixXd& g) {
  const Eigen::Index n = g.rows();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w(0) = 1.0;
  std::vector<bool> free(static_cast<size_t>(n), false);
  free[0] = true;
  const double tolerance = 1e-12 * g.trace() / static_cast<double>(n);
  // Every iteration either releases or fixes one variable; the cap guards against cycling in
  // degenerate cases.
  for (Eigen::Index iteration = 0; iteration < 4 * n + 4; ++iteration) {
    std::vector<Eigen::Index> index;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (free[static_cast<size_t>(i)]) index.push_back(i);
    }
    const Eigen::Index m = static_cast<Eigen::Index>(index.size());
    Eigen::MatrixXd sub(m, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < m; ++j) sub(i, j) = g(index[static_cast<size_t>(i)], index[static_cast<size_t>(j)]);
    }
    const Eigen::VectorXd s = sub.ldlt().solve(Eigen::VectorXd::Ones(m));
    const Eigen::VectorXd z = s / s.sum();

    if (z.minCoeff() >= 0) {
      for (Eigen::Index i = 0; i < m; ++i) w(index[static_cast<size_t>(i)]) = z(i);
      const Eigen::VectorXd gradient = g * w;
      const double level = gradient(index[0]);
      Eigen::Index release = -1;
      double most_negative = -tolerance;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (!free[static_cast<size_t>(j)] && gradient(j) - level < most_negative) {
          most_negative = gradient(j) - level;
          release = j;
        }
      }
      if (release < 0) break;  // KKT conditions hold
      free[static_cast<size_t>(release)] = true;
      continue;
    }
    // Step from w toward z until the first free variable reaches zero, and fix it there.
    double step = 1.0;
    Eigen::Index blocking = -1;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double wi = w(index[static_cast<size_t>(i)]);
      if (z(i) < 0 && wi / (wi - z(i)) < step) {
        step = wi / (wi - z(i));
        blocking = i;
      }
    }
    for (Eigen::Index i = 0; i < m; ++i) {
      double& wi = w(index[static_cast<size_t>(i)]);
      wi += step * (z(i) - wi);
    }
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Index k = index[static_cast<size_t>(i)];
      if (i == blocking || w(k) <= 0) {
        w(k) = 0;
        free[static_cast<size_t>(k)] = false;
      }
    }
  }
  w = w.cwiseMax(0.0);
  return w / w.sum();
}

}  // namespace

std::vector<VertexSkinning> compute_skinning_weights(const FrameSequence& frames,
                                                     const std::vector<Triangle>& triangles,
                                                     const Segmentation& segmentation,
                                                     const SkinningOptions& options) {
  assert(!frames.empty() && options.ridge > 0);
  const uint32_t vertex_count = static_cast<uint32_t>(frames[0].size());
  const size_t frame_count = frames.size();
  const VertexAdjacency mesh(vertex_count, triangles);
  std::vector<VertexSkinning> result(vertex_count);
  Eigen::MatrixXd residuals;  // 3 * frames x candidates
  for (uint32_t v = 0; v < vertex_count; ++v) {
    VertexSkinning& out = result[v];
    const uint32_t own = segmentation.cluster_of_vertex[v];
    out.clusters.push_back(own);
    const std::vector<uint32_t> others = neighbour_clusters(v, mesh, segmentation);
    out.clusters.insert(out.clusters.end(), others.begin(), others.end());

    const Eigen::Vector3d x0(frames[0][v][0], frames[0][v][1], frames[0][v][2]);
    const auto fill_residuals = [&](const std::vector<uint32_t>& clusters) {
      residuals.resize(static_cast<Eigen::Index>(3 * frame_count), static_cast<Eigen::Index>(clusters.size()));
      for (size_t i = 0; i < clusters.size(); ++i) {
        const std::vector<Affine>& motion = segmentation.affines[clusters[i]];
        for (size_t f = 0; f < frame_count; ++f) {
          const Point3& t = frames[f][v];
          residuals.block<3, 1>(static_cast<Eigen::Index>(3 * f), static_cast<Eigen::Index>(i)) =
              motion[f].apply(x0) - Eigen::Vector3d(t[0], t[1], t[2]);
        }
      }
    };
    fill_residuals(out.clusters);
    if (out.clusters.size() > static_cast<size_t>(options.max_neighbours) + 1) {
      // Keep the neighbours whose own affines predict the vertex best (ties: lower cluster id).
      const Eigen::VectorXd error = residuals.colwise().squaredNorm();
      std::vector<size_t> order(out.clusters.size() - 1);
      std::iota(order.begin(), order.end(), size_t{1});
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return error(static_cast<Eigen::Index>(a)) < error(static_cast<Eigen::Index>(b));
      });
      order.resize(options.max_neighbours);
      std::sort(order.begin(), order.end());  // back to increasing cluster ids
      std::vector<uint32_t> kept{own};
      for (size_t i : order) kept.push_back(out.clusters[i]);
      out.clusters = std::move(kept);
      fill_residuals(out.clusters);
    }
    out.gram = residuals.transpose() * residuals;

    const Eigen::Index n = out.gram.rows();
    const double scale = out.gram.trace() / static_cast<double>(n);
    if (n == 1 || !(scale > 0)) {  // no neighbour, or the own affines are exact
      out.weights.assign(out.clusters.size(), 0.0);
      out.weights[0] = 1.0;
      continue;
    }
    const Eigen::MatrixXd regularised = out.gram + options.ridge * scale * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd w = simplex_least_squares(regularised);
    out.weights.assign(w.data(), w.data() + n);
  }
  return result;
}

std::vector<uint32_t> quantise_weights(const std::vector<double>& weights, uint32_t weight_bits) {
  assert(!weights.empty() && weight_bits >= 1 && weight_bits <= 30);
  const uint32_t total = 1u << weight_bits;
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  assert(sum > 0);
  std::vector<uint32_t> q(weights.size());
  std::vector<double> remainder(weights.size());
  uint32_t assigned = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    const double scaled = std::max(weights[i], 0.0) / sum * total;
    const double whole = std::floor(scaled);
    // The floors sum to at most total up to rounding of the scaling; clamping keeps that exact.
    q[i] = std::min(static_cast<uint32_t>(whole), total - assigned);
    assigned += q[i];
    remainder[i] = scaled - whole;
  }
  std::vector<size_t> order(weights.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return remainder[a] > remainder[b]; });
  for (size_t i = 0; assigned < total; i = (i + 1) % order.size()) {
    ++q[order[i]];
    ++assigned;
  }
  return q;
}

std::vector<SkinnedVertex> quantise_skinning(const std::vector<VertexSkinning>& skinning,
                                             uint32_t weight_bits, double min_relative_gain) {
  assert(min_relative_gain >= 0 && min_relative_gain < 1);
  const uint32_t total = 1u << weight_bits;
  std::vector<SkinnedVertex> result(skinning.size());
  for (size_t v = 0; v < skinning.size(); ++v) {
    const VertexSkinning& s = skinning[v];
    SkinnedVertex& out = result[v];
    const std::vector<uint32_t> q = quantise_weights(s.weights, weight_bits);
    if (q[0] != total) {
      Eigen::VectorXd u(static_cast<Eigen::Index>(q.size()));
      for (size_t i = 0; i < q.size(); ++i) u(static_cast<Eigen::Index>(i)) = static_cast<double>(q[i]) / total;
      const double skinned = u.dot(s.gram * u);
      const double hard = s.gram(0, 0);
      out.eta = skinned < (1.0 - min_relative_gain) * hard;
    }
    if (!out.eta) {
      out.weights = {{s.clusters[0], total}};
      continue;
    }
    out.weights.push_back({s.clusters[0], q[0]});
    for (size_t i = 1; i < q.size(); ++i) {
      if (q[i] != 0) out.weights.push_back({s.clusters[i], q[i]});
    }
  }
  return result;
}

std::vector<Point3> predict_frame(const std::vector<Point3>& rest,
                                  const std::vector<std::vector<Affine>>& affines,
                                  const std::vector<SkinnedVertex>& skinning, uint32_t weight_bits,
                                  uint32_t frame) {
  assert(skinning.size() == rest.size());
  const double unit = 1.0 / static_cast<double>(1u << weight_bits);
  std::vector<Point3> out(rest.size());
  for (size_t v = 0; v < rest.size(); ++v) {
    const Eigen::Vector3d x0(rest[v][0], rest[v][1], rest[v][2]);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const QuantisedWeight& w : skinning[v].weights) {
      p += (w.weight * unit) * affines[w.cluster][frame].apply(x0);
    }
    out[v] = {p.x(), p.y(), p.z()};
  }
  return out;
}

std::vector<Point3> predict_frame(const std::vector<Point3>& rest,
                                  const std::vector<std::vector<Affine>>& affines,
                                  const std::vector<VertexSkinning>& skinning, uint32_t frame) {
  assert(skinning.size() == rest.size());
  std::vector<Point3> out(rest.size());
  for (size_t v = 0; v < rest.size(); ++v) {
    const Eigen::Vector3d x0(rest[v][0], rest[v][1], rest[v][2]);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < skinning[v].clusters.size(); ++i) {
      p += skinning[v].weights[i] * affines[skinning[v].clusters[i]][frame].apply(x0);
    }
    out[v] = {p.x(), p.y(), p.z()};
  }
  return out;
}

double skinned_prediction_error(const FrameSequence& frames,
                                const std::vector<std::vector<Affine>>& affines,
                                const std::vector<SkinnedVertex>& skinning, uint32_t weight_bits) {
  double error = 0;
  for (uint32_t f = 0; f < frames.size(); ++f) {
    const std::vector<Point3> p = predict_frame(frames[0], affines, skinning, weight_bits, f);
    for (size_t v = 0; v < p.size(); ++v) {
      for (size_t c = 0; c < 3; ++c) error += (p[v][c] - frames[f][v][c]) * (p[v][c] - frames[f][v][c]);
    }
  }
  return error;
}

}  // namespace famc
