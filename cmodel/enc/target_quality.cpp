#include "enc/target_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "codec/codec.h"
#include "io/metrics.h"

namespace famc {

AnimatedMesh grid_units_mesh(const GridFrames& grid) {
  AnimatedMesh mesh;
  mesh.num_vertices = static_cast<uint32_t>(grid[0].size());
  mesh.frames.resize(grid.size());
  for (size_t f = 0; f < grid.size(); ++f)
    for (const auto& q : grid[f])
      mesh.frames[f].push_back({static_cast<double>(q[0]), static_cast<double>(q[1]), static_cast<double>(q[2])});
  return mesh;
}

double encoding_error(const AnimatedMesh& mesh, const EncodeResult& encoded, QualityMetric metric, bool grid_units) {
  const AnimatedMesh decoded =
      grid_units ? grid_units_mesh(encoded.reconstruction) : grid_frames_to_mesh(encoded.header, encoded.reconstruction, {});
  const AnimatedMesh on_grid = grid_units ? grid_units_mesh(encoded.input_on_grid) : AnimatedMesh{};
  const AnimatedMesh& original = grid_units ? on_grid : mesh;
  switch (metric) {
    case QualityMetric::kg_percent: return kg_error_percent(original, decoded);
    case QualityMetric::rmse: return rmse(original, decoded);
    case QualityMetric::max_error: return max_abs_error(original, decoded);
  }
  return 0;
}

namespace {

constexpr double kMinQuality = 0, kMaxQuality = 16;  // q below 4 through quant_offset
constexpr double kAim = 0.99, kLowest = 0.98;  // of the target
constexpr uint32_t kMaxEncodes = 12;

void set_quality(EncoderConfig& cfg, double q) {
  cfg.quant_bits = std::clamp(static_cast<int>(std::lround(q)), 4, 16);
  cfg.quant_offset = q - cfg.quant_bits;
}

}  // namespace

TargetResult encode_to_target(const AnimatedMesh& mesh, const EncoderConfig& config, const QualityTarget& target) {
  if (!config.rate_distortion) throw std::invalid_argument("a quality target needs the rate-distortion encoder");
  if (!(target.value > 0)) throw std::invalid_argument("the error target must be positive");
  EncoderConfig cfg = config;
  TargetResult best;     // the feasible encode with the largest error so far
  TargetResult closest;  // the most accurate encode so far (returned when none is feasible)
  bool any = false;
  uint32_t encodes = 0;
  double decided_at = 0;    // the q at which K and the order were last chosen by rate
  auto probe = [&](double q, bool decide) {
    q = std::clamp(q, kMinQuality, kMaxQuality);
    EncoderConfig c = cfg;
    set_quality(c, q);
    TargetResult r;
    r.encoded = encode_animation(mesh, c);
    r.reached = encoding_error(mesh, r.encoded, target.metric, target.grid_units);
    r.quality = q;
    r.met = r.reached <= target.value;
    ++encodes;
    if (decide) {  // keep the choices for the next encodes
      decided_at = q;
      cfg.clusters = r.encoded.stats.clusters;
      cfg.reorder_vertices = r.encoded.stats.reordered;
      cfg.max_p = r.encoded.stats.max_p;
      cfg.order_by_rate = false;
      cfg.segment_frames = r.encoded.stats.segment_frames;
      cfg.segment_length_by_rate = false;
    }
    if (r.met && (!best.met || r.reached > best.reached)) best = r;
    if (!any || r.reached < closest.reached) closest = r;
    any = true;
    return r;
  };

  // log(error) falls about linearly in q (a step halves per unit of q) until the grid's floor: a
  // secant search in (q, log error), started with the slope of that halving.
  const double goal = std::log(kAim * target.value);
  double q = config.quant_bits + config.quant_offset;
  const bool decides = config.clusters == 0 || config.order_by_rate || config.segment_length_by_rate;
  TargetResult last = probe(q, decides);
  double slope = -std::log(2.0);
  double prev_q = q, prev_log = std::log(last.reached);
  while (encodes < kMaxEncodes) {
    if (last.met && last.reached >= kLowest * target.value) break;
    double next = q + (goal - std::log(last.reached)) / slope;
    next = std::clamp(next, kMinQuality, kMaxQuality);
    if (std::fabs(next - q) < 1e-3) break;  // at an end of the range, or the error no longer moves
    const bool decide = decides && std::fabs(next - decided_at) > 1.0;
    if (decide) {  // choose K and the order again, near where the search will end
      cfg.clusters = config.clusters;
      cfg.order_by_rate = config.order_by_rate;
      cfg.reorder_vertices = config.reorder_vertices;
      cfg.max_p = config.max_p;
      cfg.segment_frames = config.segment_frames;
      cfg.segment_length_by_rate = config.segment_length_by_rate;
    }
    prev_q = q, prev_log = std::log(last.reached);
    last = probe(next, decide);
    q = next;
    const double log_now = std::log(last.reached);
    if (!decide && std::fabs(q - prev_q) > 1e-6 && log_now < prev_log) slope = (log_now - prev_log) / (q - prev_q);
  }
  TargetResult out = best.met ? best : closest;
  out.encodes = encodes;
  return out;
}

}  // namespace famc
