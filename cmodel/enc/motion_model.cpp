#include "enc/motion_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "common/profile.h"

namespace famc {

MotionModel fit_motion_model(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                             Segmentation segmentation, int weight_bits) {
  MotionModel m;
  if (segmentation.cluster_count > 1) {
    m.skinning = quantise_skinning(compute_skinning_weights(frames, triangles, segmentation),
                                   static_cast<uint32_t>(weight_bits));
  } else {
    m.skinning.assign(segmentation.cluster_of_vertex.size(), SkinnedVertex{});
  }
  m.segmentation = std::move(segmentation);
  return m;
}

MotionModel permuted(const MotionModel& model, const std::vector<uint32_t>& order) {
  const Segmentation& from = model.segmentation;
  constexpr uint32_t kUnset = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> cluster_map(from.cluster_count, kUnset);
  uint32_t next = 0;
  MotionModel m;
  Segmentation& to = m.segmentation;
  to.cluster_count = from.cluster_count;
  to.error = from.error;
  to.iterations = from.iterations;
  to.cluster_of_vertex.resize(order.size());
  for (size_t c = 0; c < order.size(); ++c) {
    uint32_t& k = cluster_map[from.cluster_of_vertex[order[c]]];
    if (k == kUnset) k = next++;
    to.cluster_of_vertex[c] = k;
  }
  for (uint32_t& k : cluster_map)
    if (k == kUnset) k = next++;  // a cluster owning no vertex keeps a place at the end
  to.affines.resize(from.cluster_count);
  to.adjacency.resize(from.cluster_count);
  for (uint32_t k = 0; k < from.cluster_count; ++k) {
    to.affines[cluster_map[k]] = from.affines[k];
    std::vector<uint32_t>& adj = to.adjacency[cluster_map[k]];
    for (uint32_t l : from.adjacency[k]) adj.push_back(cluster_map[l]);
    std::sort(adj.begin(), adj.end());
  }
  m.skinning.resize(order.size());
  for (size_t c = 0; c < order.size(); ++c) {
    SkinnedVertex s = model.skinning[order[c]];
    for (QuantisedWeight& w : s.weights) w.cluster = cluster_map[w.cluster];
    // The own cluster first, the others in increasing order (SkinnedVertex's invariant; a model of
    // one cluster has no weights at all).
    if (s.weights.size() > 2)
      std::sort(s.weights.begin() + 1, s.weights.end(),
                [](const QuantisedWeight& a, const QuantisedWeight& b) { return a.cluster < b.cluster; });
    m.skinning[c] = std::move(s);
  }
  return m;
}

SkinningSyntax stream_skinning(const MotionModel& model, const std::vector<std::array<uint16_t, 3>>& x0,
                               int weight_bits) {
  const Segmentation& seg = model.segmentation;
  const std::vector<SkinnedVertex>& skin = model.skinning;
  SkinningSyntax s;
  const uint32_t V = static_cast<uint32_t>(seg.cluster_of_vertex.size());
  s.num_clusters = seg.cluster_count;
  s.cluster_of_vertex = seg.cluster_of_vertex;
  s.centres.assign(s.num_clusters, {0, 0, 0});
  std::vector<std::array<double, 3>> sum(s.num_clusters, {0, 0, 0});
  std::vector<uint32_t> count(s.num_clusters, 0);
  for (uint32_t v = 0; v < V; ++v) {
    for (int a = 0; a < 3; ++a) sum[s.cluster_of_vertex[v]][a] += x0[v][a];
    ++count[s.cluster_of_vertex[v]];
  }
  for (uint32_t k = 0; k < s.num_clusters; ++k)
    for (int a = 0; a < 3; ++a)
      s.centres[k][a] = count[k] ? static_cast<int32_t>(std::lround(sum[k][a] / count[k])) : 0;

  // Neighbour lists: the clusters the eta = 1 vertices of k use, the 8 most used.
  std::vector<std::map<uint32_t, uint32_t>> use(s.num_clusters);
  for (uint32_t v = 0; v < V; ++v)
    if (skin[v].eta)
      for (const auto& w : skin[v].weights)
        if (w.cluster != s.cluster_of_vertex[v] && w.weight > 0) ++use[s.cluster_of_vertex[v]][w.cluster];
  s.neighbours.assign(s.num_clusters, {});
  for (uint32_t k = 0; k < s.num_clusters; ++k) {
    std::vector<std::pair<uint32_t, uint32_t>> ranked(use[k].begin(), use[k].end());
    std::stable_sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.second > b.second; });
    if (ranked.size() > profile::kMaxClusterNeighbours) ranked.resize(profile::kMaxClusterNeighbours);
    for (auto& r : ranked) s.neighbours[k].push_back(r.first);
    std::sort(s.neighbours[k].begin(), s.neighbours[k].end());
  }
  s.eta.assign(V, 0);
  s.weights.assign(V, {});
  for (uint32_t v = 0; v < V; ++v) {
    const auto& nb = s.neighbours[s.cluster_of_vertex[v]];
    if (!skin[v].eta || nb.empty()) continue;
    std::vector<uint32_t> w(nb.size(), 0);
    uint32_t total = 0;
    for (const auto& qw : skin[v].weights) {
      auto it = std::find(nb.begin(), nb.end(), qw.cluster);
      if (it == nb.end()) continue;  // own cluster, or a neighbour not listed: its weight stays with k(v)
      w[static_cast<size_t>(it - nb.begin())] = qw.weight;
      total += qw.weight;
    }
    if (total == 0 || total > (1u << weight_bits)) continue;
    s.eta[v] = 1;
    s.weights[v] = std::move(w);
  }
  return s;
}

}  // namespace famc
