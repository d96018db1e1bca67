#include "enc/encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <queue>
#include <stdexcept>

#include "enc/imesh_writer_v2.h"
#include "enc/motion_model.h"
#include "enc/parallel.h"
#include "enc/rate_distortion.h"
#include "enc/section_writer.h"
#include "enc/segment_encoder.h"
#include "enc/segmentation.h"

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
  require(c.bitstream_version >= kBitstreamVersion && c.bitstream_version <= kBitstreamVersionMax,
          "--bitstream-version must be 1 or 2");
  require(c.quant_bits >= 4 && c.quant_bits <= 16, "--bits must be in 4..16");
  require(std::fabs(c.quant_offset) <= 4.0, "quant_offset must be in -4..4");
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

void add_bits(const SectionBits& from, SectionBits& to) {
  to.motion_bits += from.motion_bits;
  to.residual_bits += from.residual_bits;
  to.bins.regular += from.bins.regular;
  to.bins.bypass += from.bins.bypass;
  to.bins.terminate += from.bins.terminate;
}

// The animation in coded vertex order: what the I mesh section and the segments code.
struct CodedAnimation {
  bool order_present = false;
  std::vector<uint32_t> order;      // coded_to_original
  std::vector<Triangle> triangles;  // in coded indices
  GridFrames target;                // the input on the grid, frames 0..F
};

std::vector<uint32_t> identity_order(uint32_t V) {
  std::vector<uint32_t> id(V);
  for (uint32_t v = 0; v < V; ++v) id[v] = v;
  return id;
}

// sort_triangles: each triangle rotated to start at its smallest coded index (the winding kept), the
// triangles sorted, so that the corner deltas of the I mesh are small (EncoderConfig::reorder_triangles).
// traversal: the order of the version 2 I mesh's traversal (enc/imesh_writer_v2.h), the triangles kept
// in their order (the traversal's order depends on it).
CodedAnimation in_coded_order(const GridFrames& input, const std::vector<Triangle>& triangles, bool reorder,
                              bool sort_triangles, bool traversal = false) {
  const uint32_t V = static_cast<uint32_t>(input[0].size());
  CodedAnimation c;
  c.order_present = reorder || traversal;
  c.order = traversal ? imesh_v2_vertex_order(V, triangles) : reorder ? breadth_first_order(V, triangles) : identity_order(V);
  std::vector<uint32_t> original_to_coded(V);
  for (uint32_t i = 0; i < V; ++i) original_to_coded[c.order[i]] = i;
  c.triangles.resize(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int j = 0; j < 3; ++j) c.triangles[t][j] = original_to_coded[triangles[t][j]];
  if (sort_triangles && !traversal) c.triangles = canonical_triangles(std::move(c.triangles));
  c.target.assign(input.size(), std::vector<std::array<uint16_t, 3>>(V));
  for (size_t f = 0; f < input.size(); ++f)
    for (uint32_t i = 0; i < V; ++i) c.target[f][i] = input[f][c.order[i]];
  return c;
}

FrameSequence as_points(const GridFrames& grid) {
  FrameSequence frames(grid.size(), std::vector<Point3>(grid[0].size()));
  for (size_t f = 0; f < grid.size(); ++f)
    for (size_t v = 0; v < grid[f].size(); ++v) frames[f][v] = {double(grid[f][v][0]), double(grid[f][v][1]), double(grid[f][v][2])};
  return frames;
}

// The rate-distortion cost J = D + lambda R of coding an animation with a model, estimated on some of
// its segments: the I mesh and skinning sections exactly, the segments `sampled` encoded and their J
// scaled by F over the frames they hold.
double sampled_cost(const StreamHeader& h, const EncoderConfig& cfg, const CodedAnimation& anim, const MotionModel& model,
                    const std::vector<uint32_t>& sampled, uint32_t threads) {
  const double lambda = rd_target(cfg).lambda;
  SectionBits ignored;
  const SkinningSyntax sk = stream_skinning(model, anim.target[0], cfg.weight_bits);
  const size_t side_bytes = write_imesh_section(h, {anim.order_present, anim.order, anim.target[0], anim.triangles}, ignored).size() +
                            write_skinning_section(h, sk, ignored).size();
  const SegmentSource source{&h, &cfg, &sk, &model.segmentation.affines, &anim.target};
  std::vector<double> cost(sampled.size());
  std::vector<uint32_t> frames(sampled.size());
  parallel_for(static_cast<uint32_t>(sampled.size()), threads, [&](uint32_t i) {
    const EncodedSegment e = encode_segment(source, sampled[i]);
    cost[i] = e.distortion + lambda * 8.0 * double(e.payload.size() + 4);
    frames[i] = static_cast<uint32_t>(e.reconstruction.size());
  });
  double segments = 0;
  uint32_t sampled_frames = 0;
  for (size_t i = 0; i < sampled.size(); ++i) segments += cost[i], sampled_frames += frames[i];
  return lambda * 8.0 * double(side_bytes) + segments * double(h.num_p_frames) / std::max(sampled_frames, 1u);
}

// The segmentation of the rate-distortion mode: split trials ranked after 3 refinement iterations,
// and splits on at most 64 frames (on the shared sequences both cost nothing or gain a little, and
// they cut the segmentation's time several times over on long sequences).
SegmentationOptions rd_segmentation_options(uint32_t threads) {
  SegmentationOptions o;
  o.threads = threads;
  o.trial_iterations = 3;
  o.max_frames = 64;
  return o;
}

// The segments the rate decisions are estimated on: all of up to two, else two spread over the
// sequence (at a quarter and three quarters), so that the estimate sees motion from its parts.
std::vector<uint32_t> sampled_segments(uint32_t num_segments) {
  if (num_segments <= 2) return identity_order(num_segments);
  return {num_segments / 4, (3 * num_segments) / 4};
}

// The cluster counts K may take by rate (the largest allowed added when it is not one of them).
constexpr uint32_t kClusterCandidates[] = {1, 4, 8, 12, 16, 24, 32, 48, 64};

// K by rate. One split-and-refine run passes the candidate counts in increasing order; a count is
// costed (skinning fitted, J estimated on the sampled segments) only when the search needs it: from
// K = 16, by steps of two candidates (16, 32, 64, or down 16, 8, 1) while J falls, then the two
// candidates beside the best. J(K) falls while clusters pay for themselves and rises after, so this
// finds the best candidate with 4 or 5 costings instead of 9, and the split-and-refine run goes no
// further than the largest count costed.
MotionModel choose_model_by_rate(const StreamHeader& h, const EncoderConfig& cfg, const CodedAnimation& anim,
                                 const FrameSequence& frames, uint32_t threads, EncodeStats& stats) {
  const uint32_t cap = std::min(cfg.max_auto_clusters, h.num_vertices);
  std::vector<uint32_t> counts;
  for (uint32_t k : kClusterCandidates)
    if (k <= cap) counts.push_back(k);
  if (counts.back() != cap) counts.push_back(cap);
  const std::vector<uint32_t> sampled = sampled_segments(h.num_segments());
  ClusterSequence sequence(frames, anim.triangles, rd_segmentation_options(threads));
  std::vector<Segmentation> passed;  // the segmentation at counts[i], once the run has passed it
  std::vector<double> cost(counts.size(), std::numeric_limits<double>::quiet_NaN());
  MotionModel best;
  size_t best_index = 0;
  // Costs counts[i]; false when the run ends before it (no cluster can be split any further): the
  // count it reached then becomes the last candidate.
  auto costed = [&](size_t i) {
    while (passed.size() <= i && passed.size() < counts.size()) {
      const bool reached = sequence.grow_to(counts[passed.size()]);
      if (!reached) {
        counts.resize(passed.size());
        if (passed.empty() || sequence.clusters() > counts.back()) counts.push_back(sequence.clusters());
      }
      if (passed.size() < counts.size()) passed.push_back(sequence.segmentation());
      if (!reached) break;
    }
    if (i >= counts.size()) return false;
    if (!std::isnan(cost[i])) return true;
    MotionModel model = fit_motion_model(frames, anim.triangles, passed[i], cfg.weight_bits);
    cost[i] = sampled_cost(h, cfg, anim, model, sampled, threads);
    stats.cluster_trials.emplace_back(model.segmentation.cluster_count, cost[i]);
    if (best.segmentation.cluster_count == 0 || cost[i] < cost[best_index]) best = std::move(model), best_index = i;
    return true;
  };
  size_t start = 0;
  while (start + 1 < counts.size() && counts[start + 1] <= 16) ++start;
  if (!costed(start)) costed(start = counts.size() - 1);
  for (int direction : {+2, -2}) {
    for (size_t i = start; i + direction < counts.size() && best_index == i;) {  // size_t wraps below 0
      i += direction;
      if (!costed(i)) break;
    }
    if (best_index != start) break;  // climbing up paid off: no need to look down
  }
  const size_t centre = best_index;
  if (centre > 0) costed(centre - 1);
  if (centre + 1 < counts.size()) costed(centre + 1);
  return best;
}

// Vertex order and max_p by rate: the input order and the breadth-first order at the configured
// max_p, then the better of them at max_p 32.
void choose_order_by_rate(const StreamHeader& h, EncoderConfig& cfg, const GridFrames& input,
                          const std::vector<Triangle>& triangles, const MotionModel& model, uint32_t threads) {
  const std::vector<uint32_t> sampled = sampled_segments(h.num_segments());
  const CodedAnimation bfs = in_coded_order(input, triangles, true, cfg.reorder_triangles);
  const double input_cost =
      sampled_cost(h, cfg, in_coded_order(input, triangles, false, cfg.reorder_triangles), model, sampled, threads);
  const double bfs_cost = sampled_cost(h, cfg, bfs, permuted(model, bfs.order), sampled, threads);
  cfg.reorder_vertices = bfs_cost < input_cost;
  if (cfg.max_p >= profile::kMaxDeltaOffset) return;
  EncoderConfig wide = cfg;
  wide.max_p = profile::kMaxDeltaOffset;
  const CodedAnimation anim = in_coded_order(input, triangles, cfg.reorder_vertices, cfg.reorder_triangles);
  const double wide_cost = sampled_cost(h, wide, anim, cfg.reorder_vertices ? permuted(model, anim.order) : model, sampled, threads);
  if (wide_cost < std::min(input_cost, bfs_cost)) cfg.max_p = wide.max_p;
}

// The segment length by rate: the configured S (64 by default), S / 2 and S / 4 when they still
// split the sequence (down to 8), and for a sequence shorter than S the largest power of two below its
// length (no padded frames but in a last short segment), each costed on the segments that cover the
// frames of the sampled segments of S. Short segments follow motion that changes over time and pad
// less; long ones decorrelate longer.
void choose_segment_length_by_rate(StreamHeader& h, EncoderConfig& cfg, const CodedAnimation& anim,
                                   const MotionModel& model, uint32_t threads) {
  const uint32_t S = cfg.segment_frames, F = h.num_p_frames;
  std::vector<uint32_t> lengths;
  for (uint32_t divisor : {2u, 4u})
    if (S % divisor == 0 && S / divisor >= 8 && S / divisor < F) lengths.push_back(S / divisor);
  if (F < S) {
    uint32_t p2 = 1;
    while (2 * p2 < F) p2 *= 2;
    if (p2 >= 4 && std::find(lengths.begin(), lengths.end(), p2) == lengths.end()) lengths.push_back(p2);
  }
  if (lengths.empty()) return;
  const std::vector<uint32_t> sampled = sampled_segments(h.num_segments());
  double best_cost = sampled_cost(h, cfg, anim, model, sampled, threads);
  uint32_t best = S;
  for (uint32_t length : lengths) {
    EncoderConfig c = cfg;
    c.segment_frames = length;
    StreamHeader hc = h;
    hc.segment_frames = static_cast<uint8_t>(length);
    std::vector<uint32_t> parts;  // the segments of `length` frames that overlap the sampled ones
    for (uint32_t seg = 0; seg < hc.num_segments(); ++seg) {
      const uint32_t first = seg * length, last = std::min(F, first + length) - 1;  // P frames, from 0
      for (uint32_t s0 : sampled)
        if (first < std::min(F, (s0 + 1) * S) && last >= s0 * S) {
          parts.push_back(seg);
          break;
        }
    }
    const double cost = sampled_cost(hc, c, anim, model, parts, threads);
    if (cost < best_cost) best_cost = cost, best = length;
  }
  cfg.segment_frames = best;
  h.segment_frames = static_cast<uint8_t>(best);
}

}  // namespace

std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles) {
  for (Triangle& t : triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

EncodeResult encode_animation(const AnimatedMesh& mesh, const EncoderConfig& config) {
  validate(mesh, config);
  EncoderConfig cfg = config;
  auto progress = [&](double f, const char* stage) {
    if (cfg.progress) cfg.progress(f, stage);
  };
  const uint32_t V = mesh.num_vertices;
  const uint32_t F = static_cast<uint32_t>(mesh.frames.size() - 1);
  const uint32_t threads = resolve_threads(cfg.threads);
  EncodeResult res;
  StreamHeader& h = res.header;
  h.version = cfg.bitstream_version;
  if (h.version == 2) {
    // The version 2 I mesh codes the vertices in its traversal's order, the permutation to the input's
    // order in the stream.
    cfg.reorder_vertices = true;
    cfg.order_by_rate = false;
  }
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
  res.input_on_grid.assign(F + 1, std::vector<std::array<uint16_t, 3>>(V));
  for (uint32_t f = 0; f <= F; ++f)
    for (uint32_t v = 0; v < V; ++v) res.input_on_grid[f][v] = to_grid(grid, mesh.frames[f][v], cfg.grid_bits);

  // The motion model: segmentation into K clusters with per-frame affines, then skinning weights.
  // The fixed rules segment the animation in coded order; the rate decisions segment it in input
  // order and carry the model over to the order they choose.
  progress(0.0, "segmentation");
  CodedAnimation anim;
  MotionModel model;
  SegmentationOptions options;
  options.threads = threads;
  if (!cfg.rate_distortion) {
    anim = in_coded_order(res.input_on_grid, mesh.triangles, cfg.reorder_vertices, cfg.reorder_triangles, h.version == 2);
    const FrameSequence frames = as_points(anim.target);
    Segmentation seg;
    if (cfg.clusters > 0) {
      seg = segment_motion(frames, anim.triangles, std::min(cfg.clusters, V), options);
    } else {
      ClusterCountOptions opt;
      opt.max_clusters = std::min(cfg.max_auto_clusters, V);
      opt.segmentation = options;
      seg = choose_cluster_count(frames, anim.triangles, opt).segmentation;
    }
    progress(0.3, "skinning");
    model = fit_motion_model(frames, anim.triangles, std::move(seg), cfg.weight_bits);
  } else {
    const CodedAnimation input_order = in_coded_order(res.input_on_grid, mesh.triangles, false, cfg.reorder_triangles);
    const FrameSequence frames = as_points(input_order.target);
    if (cfg.clusters > 0) {
      model = fit_motion_model(frames, input_order.triangles, segment_motion(frames, input_order.triangles,
                                                                              std::min(cfg.clusters, V),
                                                                              rd_segmentation_options(threads)),
                               cfg.weight_bits);
    } else {
      model = choose_model_by_rate(h, cfg, input_order, frames, threads, res.stats);
    }
    progress(0.3, "vertex order");
    if (cfg.order_by_rate && F > 0) choose_order_by_rate(h, cfg, res.input_on_grid, mesh.triangles, model, threads);
    anim = cfg.reorder_vertices ? in_coded_order(res.input_on_grid, mesh.triangles, true, cfg.reorder_triangles, h.version == 2)
                                : input_order;
    if (cfg.reorder_vertices) model = permuted(model, anim.order);
    if (cfg.segment_length_by_rate && F > 1) choose_segment_length_by_rate(h, cfg, anim, model, threads);
  }
  const SkinningSyntax sk = stream_skinning(model, anim.target[0], cfg.weight_bits);
  res.stats.clusters = sk.num_clusters;
  res.stats.reordered = cfg.reorder_vertices;
  res.stats.max_p = cfg.max_p;
  res.stats.segment_frames = cfg.segment_frames;
  for (uint8_t e : sk.eta) res.stats.eta_vertices += e;

  SectionBits bits;
  write_stream_header(h, res.stream);
  res.stats.header_bytes = res.stream.size();
  const ImeshSyntax imesh_syntax{anim.order_present, anim.order, anim.target[0], anim.triangles};
  const std::vector<uint8_t> imesh =
      h.version == 2 ? write_imesh_section_v2(h, imesh_syntax, bits) : write_imesh_section(h, imesh_syntax, bits);
  append_section(imesh, res.stream);
  res.stats.imesh_bytes = 4 + imesh.size();
  const std::vector<uint8_t> skin_bytes = write_skinning_section(h, sk, bits);
  append_section(skin_bytes, res.stream);
  res.stats.skinning_bytes = 4 + skin_bytes.size();

  GridFrames recon_coded(F + 1);
  recon_coded[0] = anim.target[0];
  // The segments are independent: encoded in parallel, appended in order.
  const uint32_t num_segments = h.num_segments();
  const SegmentSource source{&h, &cfg, &sk, &model.segmentation.affines, &anim.target};
  std::vector<EncodedSegment> segments(num_segments);
  std::mutex progress_mutex;  // the callback is called from one thread at a time
  uint32_t segments_done = 0;
  progress(0.35, "segments");
  parallel_for(num_segments, threads, [&](uint32_t s) {
    segments[s] = encode_segment(source, s);
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress(0.35 + 0.65 * ++segments_done / num_segments, "segments");
  });
  for (uint32_t s = 0; s < num_segments; ++s) {
    append_section(segments[s].payload, res.stream);
    res.stats.segment_bytes += 4 + segments[s].payload.size();
    add_bits(segments[s].bits, bits);
    const uint32_t first = h.segment_first_frame(s);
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
    for (uint32_t c = 0; c < V; ++c) res.reconstruction[f][anim.order[c]] = recon_coded[f][c];
  return res;
}

}  // namespace famc
