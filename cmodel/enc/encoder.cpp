#include "enc/encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <queue>
#include <stdexcept>

#include "enc/parallel.h"
#include "enc/section_writer.h"
#include "enc/segment_encoder.h"
#include "enc/segmentation.h"
#include "enc/skinning.h"

namespace famc {
namespace {

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void validate(const AnimatedMesh& mesh, const EncoderConfig& c) {
  require(c.quant_bits >= 4 && c.quant_bits <= 16, "--bits must be in 4..16");
  require(c.affine_bits >= 4 && c.affine_bits <= 16, "--affine-bits must be in 4..16");
  require(c.clusters <= profile::kMaxClusters, "--clusters must be at most 64");
  require(c.max_auto_clusters >= 1 && c.max_auto_clusters <= profile::kMaxClusters, "max_auto_clusters must be in 1..64");
  require(c.segment_frames >= 1 && c.segment_frames <= profile::kMaxSegmentFrames, "--segment must be in 1..64");
  require(c.grid_bits >= profile::kMinGridBits && c.grid_bits <= profile::kMaxGridBits, "--grid-bits must be in 4..16");
  require(c.weight_bits >= profile::kMinWeightBits && c.weight_bits <= profile::kMaxWeightBits, "weight bits must be in 1..12");
  require(c.f_shift >= 0 && c.f_shift <= profile::kMaxFShift, "f shift must be in 0..5");
  require(c.max_p <= profile::kMaxDeltaOffset, "--max-p must be at most 32");
  require(!mesh.frames.empty(), "the animation has no frames");
  require(mesh.num_vertices >= 1 && mesh.num_vertices <= profile::kMaxVertices, "vertex count must be in 1..2^20");
  require(mesh.triangles.size() <= profile::kMaxTriangles, "more than 2^21 triangles");
  require(mesh.frames.size() - 1 <= profile::kMaxFrames, "more than 2^20 P frames");
  for (const auto& t : mesh.triangles)
    for (uint32_t i : t) require(i < mesh.num_vertices, "a triangle references a vertex that does not exist");
  for (size_t f = 0; f < mesh.frames.size(); ++f) {
    require(mesh.frames[f].size() == mesh.num_vertices, "a frame has a different vertex count");
    for (size_t v = 0; v < mesh.frames[f].size(); ++v)
      for (double x : mesh.frames[f][v]) {
        // Positions are doubles, but the header's grid origin and step are float32 (make_grid): a
        // magnitude above FLT_MAX gave an infinite origin (x < -FLT_MAX) or step (extent above
        // (2^G - 1) * FLT_MAX), so that every decoded coordinate was NaN, and the double-to-float
        // conversion of such a value is undefined behaviour. Within +-FLT_MAX the origin and the
        // step are always finite (step <= 2 * FLT_MAX / 15).
        if (std::fabs(x) <= std::numeric_limits<float>::max()) continue;  // false for NaN
        const std::string where = " (frame " + std::to_string(f) + ", vertex " + std::to_string(v) + ")";
        require(std::isfinite(x), "non-finite coordinate" + where);
        require(false, "coordinate beyond the float32 range (magnitude above FLT_MAX, 3.4e38)" + where +
                           ": the stream header's grid origin and step are float32");
      }
  }
}

// The grid: the sequence's bounding box, one step for all axes (isotropic), both as float32 so the
// float mapping in the header is exactly the one used to quantise.
struct Grid {
  float min[3];
  float step;
};

Grid make_grid(const AnimatedMesh& mesh, int grid_bits) {
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
  for (const auto& f : mesh.frames)
    for (const auto& p : f)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  Grid g;
  double extent = 0;
  for (int a = 0; a < 3; ++a) {
    g.min[a] = static_cast<float>(lo[a]);
    if (g.min[a] > lo[a]) g.min[a] = std::nextafter(g.min[a], -std::numeric_limits<float>::infinity());
    extent = std::max(extent, hi[a] - g.min[a]);
  }
  const double step = extent > 0 ? extent / ((1 << grid_bits) - 1) : 1.0;
  g.step = static_cast<float>(step);
  if (g.step < step) g.step = std::nextafter(g.step, std::numeric_limits<float>::infinity());
  return g;
}

std::array<uint16_t, 3> to_grid(const Grid& g, const Position& p, int grid_bits) {
  std::array<uint16_t, 3> q;
  const double max = (1 << grid_bits) - 1;
  for (int a = 0; a < 3; ++a) {
    const double v = std::nearbyint((p[a] - double{g.min[a]}) / double{g.step});
    q[a] = static_cast<uint16_t>(std::clamp(v, 0.0, max));
  }
  return q;
}

// Breadth-first order over the mesh edges from vertex 0 (each new component from its smallest
// vertex): neighbouring vertices get nearby rows, which delta prediction can use.
std::vector<uint32_t> breadth_first_order(uint32_t V, const std::vector<Triangle>& triangles) {
  VertexAdjacency adj(V, triangles);
  std::vector<uint32_t> order;
  order.reserve(V);
  std::vector<uint8_t> seen(V, 0);
  std::queue<uint32_t> q;
  for (uint32_t start = 0; start < V; ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    q.push(start);
    while (!q.empty()) {
      const uint32_t v = q.front();
      q.pop();
      order.push_back(v);
      for (uint32_t w : adj.neighbours(v))
        if (!seen[w]) seen[w] = 1, q.push(w);
    }
  }
  return order;
}

SkinningSyntax build_stream_skinning(const Segmentation& seg, const std::vector<SkinnedVertex>& skin,
                                     const std::vector<std::array<uint16_t, 3>>& x0, int weight_bits) {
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

void add_bits(const SectionBits& from, SectionBits& to) {
  to.motion_bits += from.motion_bits;
  to.residual_bits += from.residual_bits;
  to.bins.regular += from.bins.regular;
  to.bins.bypass += from.bins.bypass;
  to.bins.terminate += from.bins.terminate;
}

}  // namespace

EncodeResult encode_animation(const AnimatedMesh& mesh, const EncoderConfig& cfg) {
  validate(mesh, cfg);
  auto progress = [&](double f, const char* stage) {
    if (cfg.progress) cfg.progress(f, stage);
  };
  const uint32_t V = mesh.num_vertices;
  const uint32_t F = static_cast<uint32_t>(mesh.frames.size() - 1);
  EncodeResult res;
  StreamHeader& h = res.header;
  h.entropy_coder = cfg.coder;
  h.grid_bits = static_cast<uint8_t>(cfg.grid_bits);
  h.weight_bits = static_cast<uint8_t>(cfg.weight_bits);
  h.f_shift = static_cast<uint8_t>(cfg.f_shift);
  h.segment_frames = static_cast<uint8_t>(cfg.segment_frames);
  h.num_vertices = V;
  h.num_triangles = static_cast<uint32_t>(mesh.triangles.size());
  h.num_p_frames = F;
  const Grid grid = make_grid(mesh, cfg.grid_bits);
  for (int a = 0; a < 3; ++a) h.bbox_min_bits[a] = float_bits(grid.min[a]);
  h.grid_step_bits = float_bits(grid.step);

  // Everything below works in coded vertex order.
  const std::vector<uint32_t> order =
      cfg.reorder_vertices ? breadth_first_order(V, mesh.triangles) : [&] {
        std::vector<uint32_t> id(V);
        for (uint32_t v = 0; v < V; ++v) id[v] = v;
        return id;
      }();
  std::vector<uint32_t> original_to_coded(V);
  for (uint32_t c = 0; c < V; ++c) original_to_coded[order[c]] = c;
  std::vector<Triangle> triangles(mesh.triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int j = 0; j < 3; ++j) triangles[t][j] = original_to_coded[mesh.triangles[t][j]];

  res.input_on_grid.assign(F + 1, std::vector<std::array<uint16_t, 3>>(V));
  std::vector<std::vector<std::array<uint16_t, 3>>> target(F + 1, std::vector<std::array<uint16_t, 3>>(V));
  FrameSequence frames(F + 1, std::vector<Point3>(V));
  for (uint32_t f = 0; f <= F; ++f)
    for (uint32_t c = 0; c < V; ++c) {
      const auto q = to_grid(grid, mesh.frames[f][order[c]], cfg.grid_bits);
      target[f][c] = q;
      res.input_on_grid[f][order[c]] = q;
      frames[f][c] = {double(q[0]), double(q[1]), double(q[2])};
    }
  const auto& x0 = target[0];

  // Motion model: segmentation into K clusters with per-frame affines, then skinning weights.
  progress(0.0, "segmentation");
  const uint32_t threads = resolve_threads(cfg.threads);
  Segmentation seg;
  if (cfg.clusters > 0) {
    SegmentationOptions opt;
    opt.threads = threads;
    seg = segment_motion(frames, triangles, std::min(cfg.clusters, V), opt);
  } else {
    ClusterCountOptions opt;
    opt.max_clusters = std::min(cfg.max_auto_clusters, V);
    opt.segmentation.threads = threads;
    seg = choose_cluster_count(frames, triangles, opt).segmentation;
  }
  progress(0.3, "skinning");
  std::vector<SkinnedVertex> skin;
  if (seg.cluster_count > 1) {
    skin = quantise_skinning(compute_skinning_weights(frames, triangles, seg), static_cast<uint32_t>(cfg.weight_bits));
  } else {
    skin.assign(V, SkinnedVertex{});
  }
  const SkinningSyntax sk = build_stream_skinning(seg, skin, x0, cfg.weight_bits);
  const uint32_t K = sk.num_clusters;
  res.stats.clusters = K;
  for (uint8_t e : sk.eta) res.stats.eta_vertices += e;

  SectionBits bits;
  write_stream_header(h, res.stream);
  res.stats.header_bytes = res.stream.size();
  const std::vector<uint8_t> imesh = write_imesh_section(h, {cfg.reorder_vertices, order, x0, triangles}, bits);
  append_section(imesh, res.stream);
  res.stats.imesh_bytes = 4 + imesh.size();
  const std::vector<uint8_t> skin_bytes = write_skinning_section(h, sk, bits);
  append_section(skin_bytes, res.stream);
  res.stats.skinning_bytes = 4 + skin_bytes.size();

  GridFrames recon_coded(F + 1, std::vector<std::array<uint16_t, 3>>(V));
  recon_coded[0] = x0;

  // The segments are independent: encoded in parallel, appended in order.
  const uint32_t num_segments = h.num_segments();
  const SegmentSource source{&h, &cfg, &sk, &seg.affines, &target};
  std::vector<EncodedSegment> segments(num_segments);
  std::mutex progress_mutex;  // the callback is called from one thread at a time
  uint32_t segments_done = 0;
  parallel_for(num_segments, threads, [&](uint32_t s) {
    segments[s] = encode_segment(source, s);
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress(0.35 + 0.65 * ++segments_done / num_segments, "segments");
  });
  for (uint32_t s = 0; s < num_segments; ++s) {
    append_section(segments[s].payload, res.stream);
    res.stats.segment_bytes += 4 + segments[s].payload.size();
    add_bits(segments[s].bits, bits);
    const uint32_t first = 1 + s * cfg.segment_frames;
    for (size_t t = 0; t < segments[s].reconstruction.size(); ++t)
      recon_coded[first + t] = std::move(segments[s].reconstruction[t]);
  }
  progress(1.0, "done");
  res.stats.motion_bits = bits.motion_bits;
  res.stats.residual_bits = bits.residual_bits;
  res.stats.regular_bins = bits.bins.regular;
  res.stats.bypass_bins = bits.bins.bypass;

  res.reconstruction.assign(F + 1, std::vector<std::array<uint16_t, 3>>(V));
  for (uint32_t f = 0; f <= F; ++f)
    for (uint32_t c = 0; c < V; ++c) res.reconstruction[f][order[c]] = recon_coded[f][c];
  return res;
}

}  // namespace famc
