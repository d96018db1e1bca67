#include "enc/encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>

#include "common/binarization.h"
#include "common/cabac_encoder.h"
#include "common/idct.h"
#include "common/quantisation.h"
#include "common/skinning_prediction.h"
#include "enc/dct_array_encoder.h"
#include "enc/dct_forward.h"
#include "enc/section_writer.h"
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

// Quantises rows of real-valued series: forward DCT (padded to N), one step for all rows
// (step = ceil(max |X| / (2^bits - 1)), the reference's "bit depth" rule), levels by rounding.
struct QuantisedArray {
  uint32_t step = 1;
  std::vector<int32_t> levels;  // rows * N
};

QuantisedArray quantise_rows(const std::vector<double>& series, uint32_t rows, uint32_t n, int log2n, int bits) {
  const uint32_t len = 1u << log2n;
  std::vector<double> coeffs(size_t{rows} * len);
  double max_abs = 0;
  for (uint32_t r = 0; r < rows; ++r) {
    forward_dct(&series[size_t{r} * n], n, log2n, &coeffs[size_t{r} * len]);
    for (uint32_t k = 0; k < len; ++k) max_abs = std::max(max_abs, std::fabs(coeffs[size_t{r} * len + k]));
  }
  QuantisedArray q;
  const double step = std::ceil(max_abs / ((1 << bits) - 1));
  q.step = static_cast<uint32_t>(std::clamp(step, 1.0, double{profile::kMaxStep}));
  q.levels.resize(coeffs.size());
  const double max_level = std::min<double>(profile::kMaxAbsLevel, double(profile::kMaxAbsCoefficient) / q.step);
  for (size_t i = 0; i < coeffs.size(); ++i)
    q.levels[i] = static_cast<int32_t>(std::clamp(std::nearbyint(coeffs[i] / q.step), -max_level, max_level));
  return q;
}

// The decoder's reconstruction of a quantised row: dequantise, inverse DCT, clip (shared code).
void reconstruct_row(const IdctBasis& basis, const int32_t* levels, uint32_t n, uint32_t step, int64_t limit,
                     int64_t* out) {
  int32_t coeffs[profile::kMaxDctLength];
  dequantise_row(levels, 1u << basis.log2n, step, coeffs);  // cannot overflow: quantise_rows bounds levels
  inverse_dct(basis, coeffs, n, limit, out);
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
  Segmentation seg;
  if (cfg.clusters > 0) {
    seg = segment_motion(frames, triangles, std::min(cfg.clusters, V));
  } else {
    ClusterCountOptions opt;
    opt.max_clusters = std::min(cfg.max_auto_clusters, V);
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

  // Per vertex: its clusters and weights, as the decoder assembles them.
  std::vector<VertexSkin> skins(V);
  for (uint32_t v = 0; v < V; ++v) {
    const uint32_t own = sk.cluster_of_vertex[v];
    skins[v] = vertex_skin(own, sk.eta[v], sk.neighbours[own], sk.weights[v], cfg.weight_bits);
  }

  const uint32_t num_segments = h.num_segments();
  for (uint32_t s = 0; s < num_segments; ++s) {
    progress(0.35 + 0.65 * s / num_segments, "segments");
    const uint32_t first = h.segment_first_frame(s);
    const uint32_t n = h.segment_num_frames(s);
    int log2n = 0;
    while ((1u << log2n) < n) ++log2n;
    const uint32_t len = 1u << log2n;
    const IdctBasis basis(log2n);

    // Affine motion rows (param * K + k): D = A - I in Q24 and b = b_lin + D c in Q12.
    std::vector<double> motion_series(size_t{K} * 12 * n);
    for (uint32_t k = 0; k < K; ++k) {
      for (uint32_t t = 0; t < n; ++t) {
        const Affine& A = seg.affines[k][first + t];
        const Eigen::Matrix3d D = A.A - Eigen::Matrix3d::Identity();
        const Eigen::Vector3d c(sk.centres[k][0], sk.centres[k][1], sk.centres[k][2]);
        const Eigen::Vector3d b = A.b + D * c;
        for (int i = 0; i < 9; ++i)
          motion_series[(size_t{uint32_t(i)} * K + k) * n + t] =
              std::clamp(D(i / 3, i % 3) * double(kOneQ24), -double(kMaxAbsD), double(kMaxAbsD));
        for (int i = 0; i < 3; ++i)
          motion_series[(size_t{uint32_t(9 + i)} * K + k) * n + t] =
              std::clamp(b(i) * double(kOneQ12), -double(kMaxAbsB), double(kMaxAbsB));
      }
    }
    const std::vector<double> d_series(motion_series.begin(), motion_series.begin() + size_t{K} * 9 * n);
    const std::vector<double> b_series(motion_series.begin() + size_t{K} * 9 * n, motion_series.end());
    const QuantisedArray qd = quantise_rows(d_series, K * 9, n, log2n, cfg.affine_bits);
    const QuantisedArray qb = quantise_rows(b_series, K * 3, n, log2n, cfg.affine_bits);
    std::vector<int32_t> motion_levels(qd.levels);
    motion_levels.insert(motion_levels.end(), qb.levels.begin(), qb.levels.end());

    // The decoder's motion (closed loop).
    std::vector<ClusterMotion> motion(size_t{n} * K);
    int64_t samples[profile::kMaxDctLength];
    for (uint32_t r = 0; r < K * 12; ++r) {
      const uint32_t param = r / K;
      const bool is_b = param >= 9;
      reconstruct_row(basis, &motion_levels[size_t{r} * len], n, is_b ? qb.step : qd.step, is_b ? kMaxAbsB : kMaxAbsD,
                      samples);
      set_motion_row(r, K, samples, n, motion.data());
    }
    std::vector<ClusterAffine> affine(motion.size());
    for (size_t i = 0; i < motion.size(); ++i) affine[i] = cluster_affine(motion[i], sk.centres[i % K].data());

    // Predictions (Q24) and residual targets (Q8) per vertex, axis and frame.
    std::vector<int64_t> pred(size_t{V} * 3 * n);
    std::vector<double> residual_series(size_t{V} * 3 * n);
    for (uint32_t v = 0; v < V; ++v) {
      const int32_t xv[3] = {x0[v][0], x0[v][1], x0[v][2]};
      for (uint32_t t = 0; t < n; ++t) {
        int64_t p[3];
        skinned_predict_q24(xv, skins[v], &affine[size_t{t} * K], cfg.weight_bits, p);
        for (int a = 0; a < 3; ++a) {
          pred[(size_t{v} * 3 + a) * n + t] = p[a];
          residual_series[(size_t{v} * 3 + a) * n + t] =
              target[first + t][v][a] * double(kOneQ8) - double(p[a]) / double(kOneQ24 / kOneQ8);
        }
      }
    }
    // One step for the three axes; rows in coded order v * 3 + axis.
    const QuantisedArray qr = quantise_rows(residual_series, V * 3, n, log2n, cfg.quant_bits);
    for (uint32_t v = 0; v < V; ++v) {
      for (int a = 0; a < 3; ++a) {
        const size_t row = size_t{v} * 3 + a;
        reconstruct_row(basis, &qr.levels[row * len], n, qr.step, kMaxAbsResidualQ8, samples);
        for (uint32_t t = 0; t < n; ++t)
          recon_coded[first + t][v][a] =
              static_cast<uint16_t>(reconstruct_coordinate(pred[row * n + t], samples[t], cfg.grid_bits));
      }
    }

    // Delta prediction plans and level coding per array: motion, then x, y, z. The level coding is
    // chosen on the SAD plans; coder3 then replans every row by rate under that level coding. coder1
    // and nary (the paper's first design and baseline) choose by SAD over unquantised f.
    const bool cabac_sec5 = cfg.coder == EntropyCoder::coder2 || cfg.coder == EntropyCoder::coder3;
    const int plan_f_shift = cabac_sec5 ? cfg.f_shift : 0;
    std::vector<RowPlan> motion_plan = plan_rows_sad(motion_levels, K * 12, log2n, plan_f_shift, cfg.max_p);
    std::vector<int32_t> axis_levels[3];
    std::vector<RowPlan> axis_plan[3];
    for (int a = 0; a < 3; ++a) {
      axis_levels[a].resize(size_t{V} * len);
      for (uint32_t v = 0; v < V; ++v)
        std::copy_n(&qr.levels[(size_t{v} * 3 + a) * len], len, &axis_levels[a][size_t{v} * len]);
      axis_plan[a] = plan_rows_sad(axis_levels[a], V, log2n, plan_f_shift, cfg.max_p);
    }
    LevelCoding coding[4];
    if (cabac_sec5) {
      coding[0] = choose_level_coding(motion_plan, log2n);
      for (int a = 0; a < 3; ++a) coding[1 + a] = choose_level_coding(axis_plan[a], log2n);
    }
    if (cfg.coder == EntropyCoder::coder3) {
      DctContexts motion_ctx, residual_ctx;  // the writer's contexts, evolving as it will code
      motion_ctx.init();
      residual_ctx.init();
      RateRowPlanner motion_planner(log2n, cfg.f_shift, cfg.max_p, coding[0]);
      for (uint32_t r = 0; r < K * 12; ++r) motion_plan[r] = motion_planner.plan(motion_levels, r, motion_ctx);
      RateRowPlanner axis_planner[3] = {{log2n, cfg.f_shift, cfg.max_p, coding[1]},
                                        {log2n, cfg.f_shift, cfg.max_p, coding[2]},
                                        {log2n, cfg.f_shift, cfg.max_p, coding[3]}};
      for (uint32_t v = 0; v < V; ++v)
        for (int a = 0; a < 3; ++a) axis_plan[a][v] = axis_planner[a].plan(axis_levels[a], v, residual_ctx);
    }

    SegmentSyntax syntax;
    syntax.num_frames = n;
    syntax.log2_dct_length = log2n;
    syntax.step[0] = qd.step, syntax.step[1] = qb.step, syntax.step[2] = qr.step;
    for (int i = 0; i < 4; ++i) syntax.coding[i] = coding[i];
    syntax.magnitude_planes[0] = magnitude_planes(motion_plan, len);
    for (int a = 0; a < 3; ++a) syntax.magnitude_planes[1 + a] = magnitude_planes(axis_plan[a], len);
    syntax.motion_rows = motion_plan;
    for (int a = 0; a < 3; ++a) syntax.axis_rows[a] = std::move(axis_plan[a]);
    const std::vector<uint8_t> payload = write_segment_section(h, syntax, bits);
    append_section(payload, res.stream);
    res.stats.segment_bytes += 4 + payload.size();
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
