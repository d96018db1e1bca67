#include "enc/segment_encoder.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/idct.h"
#include "common/quantisation.h"
#include "common/skinning_prediction.h"
#include "enc/dct_array_encoder.h"
#include "enc/dct_forward.h"
#include "enc/rate_distortion.h"
#include "enc/rdoq.h"

namespace famc {
namespace {

// Forward DCT (padded to N) of `rows` series of n samples: rows * N coefficients.
std::vector<double> transform_rows(const std::vector<double>& series, uint32_t rows, uint32_t n, int log2n) {
  const uint32_t len = 1u << log2n;
  std::vector<double> coeffs(size_t{rows} * len);
  for (uint32_t r = 0; r < rows; ++r) forward_dct(&series[size_t{r} * n], n, log2n, &coeffs[size_t{r} * len]);
  return coeffs;
}

constexpr int kLevelBits = 17;  // |level| <= 2^17 - 1 (profile::kMaxAbsLevel)

uint32_t clamp_step(double step) { return static_cast<uint32_t>(std::clamp(step, 1.0, double{profile::kMaxStep})); }

// The fixed rule (the reference's "bit depth" rule): step = ceil(max |X| / (2^bits - 1)). With
// bits = 17 it is the finest step whose levels all fit the profile.
uint32_t step_by_largest(const std::vector<double>& coeffs, int bits) {
  double max_abs = 0;
  for (double c : coeffs) max_abs = std::max(max_abs, std::fabs(c));
  return clamp_step(std::ceil(max_abs / ((1 << bits) - 1)));
}

// The step of a segment of n frames for an orthonormal-domain step sigma (rate_distortion.h).
uint32_t step_for_sigma(double sigma, uint32_t n) { return clamp_step(std::nearbyint(sigma * std::sqrt(2.0 / n))); }

// The largest |level| the profile allows at `step` (|level| < 2^17, |level * step| < 2^31).
int32_t max_level(uint32_t step) {
  return static_cast<int32_t>(std::min<int64_t>(profile::kMaxAbsLevel, profile::kMaxAbsCoefficient / step));
}

std::vector<int32_t> round_levels(const std::vector<double>& coeffs, uint32_t step) {
  const double limit = max_level(step);
  std::vector<int32_t> levels(coeffs.size());
  for (size_t i = 0; i < coeffs.size(); ++i)
    levels[i] = static_cast<int32_t>(std::clamp(std::nearbyint(coeffs[i] / step), -limit, limit));
  return levels;
}

// The steps of the D rows, the b rows and the residual rows of a segment of n frames.
struct Steps {
  uint32_t d = 1, b = 1, residual = 1;
};

// Rate-distortion steps: the residual step from the stream's sigma; the affine steps in proportion,
// so that an affine quantisation error moves a vertex by about a quarter of sigma (the residuals
// absorb what the motion leaves, so coarser motion costs residual bits, finer costs motion bits):
// b in Q12 directly, D (Q24) through the RMS distance r of the vertices from their cluster centres.
Steps rd_steps(const RdTarget& target, double r_rms, uint32_t n) {
  constexpr double kMotionShare = 0.25;
  const double sigma_grid = target.sigma_q8 / 256.0;
  Steps s;
  s.residual = step_for_sigma(target.sigma_q8, n);
  s.b = step_for_sigma(kMotionShare * sigma_grid * 4096.0, n);
  s.d = step_for_sigma(kMotionShare * sigma_grid * 16777216.0 / std::max(r_rms, 1.0), n);
  return s;
}

// RMS over vertices and axes of the distance of each vertex's rest position from its cluster centre.
double rms_distance_to_centres(const SkinningSyntax& sk, const std::vector<std::array<uint16_t, 3>>& x0) {
  double sum = 0;
  for (size_t v = 0; v < x0.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      const double d = double(x0[v][a]) - sk.centres[sk.cluster_of_vertex[v]][a];
      sum += d * d;
    }
  return std::sqrt(sum / (3.0 * double(x0.size())));
}

// The decoder's reconstruction of a quantised row: dequantise, inverse DCT, clip (shared code).
void reconstruct_row(const IdctBasis& basis, const int32_t* levels, uint32_t n, uint32_t step, int64_t limit,
                     int64_t* out) {
  int32_t coeffs[profile::kMaxDctLength];
  dequantise_row(levels, 1u << basis.log2n, step, coeffs);  // cannot overflow: max_level bounds levels
  inverse_dct(basis, coeffs, n, limit, out);
}

}  // namespace

EncodedSegment encode_segment(const SegmentSource& src, uint32_t s) {
  const StreamHeader& h = *src.header;
  const EncoderConfig& cfg = *src.config;
  const SkinningSyntax& sk = *src.skinning;
  const GridFrames& target = *src.target;
  const uint32_t V = h.num_vertices, K = sk.num_clusters;
  const auto& x0 = target[0];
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
      const Affine& A = (*src.affines)[k][first + t];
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
  const std::vector<double> d_coeffs = transform_rows(d_series, K * 9, n, log2n);
  const std::vector<double> b_coeffs = transform_rows(b_series, K * 3, n, log2n);
  const RdTarget rd = rd_target(cfg);
  Steps step;
  if (cfg.rate_distortion) {
    step = rd_steps(rd, rms_distance_to_centres(sk, x0), n);
    step.d = std::max(step.d, step_by_largest(d_coeffs, kLevelBits));
    step.b = std::max(step.b, step_by_largest(b_coeffs, kLevelBits));
  } else {
    step.d = step_by_largest(d_coeffs, cfg.affine_bits);
    step.b = step_by_largest(b_coeffs, cfg.affine_bits);
  }
  std::vector<int32_t> motion_levels = round_levels(d_coeffs, step.d);
  const std::vector<int32_t> b_levels = round_levels(b_coeffs, step.b);
  motion_levels.insert(motion_levels.end(), b_levels.begin(), b_levels.end());

  // The decoder's motion (closed loop).
  std::vector<ClusterMotion> motion(size_t{n} * K);
  int64_t samples[profile::kMaxDctLength];
  for (uint32_t r = 0; r < K * 12; ++r) {
    const uint32_t param = r / K;
    const bool is_b = param >= 9;
    reconstruct_row(basis, &motion_levels[size_t{r} * len], n, is_b ? step.b : step.d, is_b ? kMaxAbsB : kMaxAbsD,
                    samples);
    set_motion_row(r, K, samples, n, motion.data());
  }
  std::vector<ClusterAffine> affine(motion.size());
  for (size_t i = 0; i < motion.size(); ++i) affine[i] = cluster_affine(motion[i], sk.centres[i % K].data());

  // Per vertex: its clusters and weights, as the decoder assembles them; then the predictions (Q24)
  // and residual targets (Q8) per axis and frame.
  std::vector<int64_t> pred(size_t{V} * 3 * n);
  std::vector<double> residual_series(size_t{V} * 3 * n);
  for (uint32_t v = 0; v < V; ++v) {
    const int32_t xv[3] = {x0[v][0], x0[v][1], x0[v][2]};
    const uint32_t own = sk.cluster_of_vertex[v];
    const VertexSkin skin = vertex_skin(own, sk.eta[v], sk.neighbours[own], sk.weights[v], cfg.weight_bits);
    for (uint32_t t = 0; t < n; ++t) {
      int64_t p[3];
      skinned_predict_q24(xv, skin, &affine[size_t{t} * K], cfg.weight_bits, p);
      for (int a = 0; a < 3; ++a) {
        pred[(size_t{v} * 3 + a) * n + t] = p[a];
        residual_series[(size_t{v} * 3 + a) * n + t] =
            target[first + t][v][a] * double(kOneQ8) - double(p[a]) / double(kOneQ24 / kOneQ8);
      }
    }
  }
  // One step for the three axes; rows of array a (x, y, z) in coded vertex order.
  const std::vector<double> residual_coeffs = transform_rows(residual_series, V * 3, n, log2n);
  step.residual = cfg.rate_distortion ? std::max(step.residual, step_by_largest(residual_coeffs, kLevelBits))
                                      : step_by_largest(residual_coeffs, cfg.quant_bits);
  const std::vector<int32_t> rounded = round_levels(residual_coeffs, step.residual);
  std::vector<int32_t> axis_levels[3];
  for (int a = 0; a < 3; ++a) {
    axis_levels[a].resize(size_t{V} * len);
    for (uint32_t v = 0; v < V; ++v)
      std::copy_n(&rounded[(size_t{v} * 3 + a) * len], len, &axis_levels[a][size_t{v} * len]);
  }

  // Delta prediction plans and level coding per array: motion, then x, y, z. The level coding is
  // chosen on the SAD plans; coder3 then replans every row by rate under that level coding, and in
  // rate-distortion mode requantises each residual row by RDOQ for the (p, f) chosen. coder1 and nary
  // (the paper's first design and baseline) choose by SAD over unquantised f.
  const bool cabac_sec5 = cfg.coder == EntropyCoder::coder2 || cfg.coder == EntropyCoder::coder3;
  const int plan_f_shift = cabac_sec5 ? cfg.f_shift : 0;
  std::vector<RowPlan> motion_plan = plan_rows_sad(motion_levels, K * 12, log2n, plan_f_shift, cfg.max_p);
  std::vector<RowPlan> axis_plan[3];
  for (int a = 0; a < 3; ++a) axis_plan[a] = plan_rows_sad(axis_levels[a], V, log2n, plan_f_shift, cfg.max_p);
  LevelCoding coding[4];
  if (cabac_sec5) {
    coding[0] = choose_level_coding(motion_plan, log2n);
    for (int a = 0; a < 3; ++a) coding[1 + a] = choose_level_coding(axis_plan[a], log2n);
  }
  if (cfg.coder == EntropyCoder::coder3) {
    DctContexts motion_ctx, residual_ctx;  // the writer's contexts, evolving as it will code
    motion_ctx.init();
    residual_ctx.init();
    // Rate-distortion mode prices only the most promising offsets p (by SAD): nearly the same rate
    // for a fraction of the time.
    constexpr uint32_t kRdPCandidates = 3;
    const uint32_t pc = cfg.rate_distortion ? kRdPCandidates : 0;
    RateRowPlanner motion_planner(log2n, cfg.f_shift, cfg.max_p, coding[0], pc);
    for (uint32_t r = 0; r < K * 12; ++r) motion_plan[r] = motion_planner.plan(motion_levels, r, motion_ctx);
    RateRowPlanner axis_planner[3] = {{log2n, cfg.f_shift, cfg.max_p, coding[1], pc},
                                      {log2n, cfg.f_shift, cfg.max_p, coding[2], pc},
                                      {log2n, cfg.f_shift, cfg.max_p, coding[3], pc}};
    // RDOQ's J per row in units of the row's own squared step: mu scaled by (sigma / step-domain sigma)^2.
    const double row_sigma = step.residual * std::sqrt(n / 2.0);
    const double row_mu = rd.mu * (rd.sigma_q8 / row_sigma) * (rd.sigma_q8 / row_sigma);
    const int32_t limit = max_level(step.residual);
    const std::unique_ptr<const KeptSamples> kept = n < len ? std::make_unique<const KeptSamples>(n, len) : nullptr;
    for (uint32_t v = 0; v < V; ++v)
      for (int a = 0; a < 3; ++a) {
        RowPlan& row = axis_plan[a][v];
        row = axis_planner[a].choose(axis_levels[a], v, residual_ctx);
        if (cfg.rate_distortion && cfg.rdoq) {
          int32_t* levels = &axis_levels[a][size_t{v} * len];
          const int32_t* ref = row.p > 0 ? levels - size_t{row.p} * len : nullptr;
          const double* x = &residual_coeffs[(size_t{v} * 3 + a) * len];
          double goal[profile::kMaxDctLength];
          int32_t lower[profile::kMaxDctLength], upper[profile::kMaxDctLength];
          for (uint32_t k = 0; k < len; ++k) {
            const int32_t prediction = ref && k < row.f ? ref[k] : 0;
            goal[k] = std::clamp(x[k] / step.residual, -double(limit), double(limit)) - prediction;
            lower[k] = -limit - prediction;  // |prediction| <= limit: the residual stays within the profile
            upper[k] = limit - prediction;
          }
          rdoq_row(residual_ctx, coding[1 + a], len, row_mu, goal, lower, upper, row.residual);
          if (kept) refine_for_kept_samples(residual_ctx, coding[1 + a], *kept, row_mu, goal, lower, upper, row.residual);
          for (uint32_t k = 0; k < len; ++k) levels[k] = row.residual[k] + (ref && k < row.f ? ref[k] : 0);
        }
        axis_planner[a].commit(row, residual_ctx);
      }
  }

  // The decoder's reconstruction of the residuals.
  EncodedSegment out;
  out.reconstruction.assign(n, std::vector<std::array<uint16_t, 3>>(V));
  for (uint32_t v = 0; v < V; ++v) {
    for (int a = 0; a < 3; ++a) {
      const size_t row = size_t{v} * 3 + a;
      reconstruct_row(basis, &axis_levels[a][size_t{v} * len], n, step.residual, kMaxAbsResidualQ8, samples);
      for (uint32_t t = 0; t < n; ++t) {
        const uint16_t q = static_cast<uint16_t>(reconstruct_coordinate(pred[row * n + t], samples[t], cfg.grid_bits));
        out.reconstruction[t][v][a] = q;
        const double e = double(q) - target[first + t][v][a];
        out.distortion += e * e;
      }
    }
  }

  SegmentSyntax syntax;
  syntax.num_frames = n;
  syntax.log2_dct_length = log2n;
  syntax.step[0] = step.d, syntax.step[1] = step.b, syntax.step[2] = step.residual;
  for (int i = 0; i < 4; ++i) syntax.coding[i] = coding[i];
  syntax.magnitude_planes[0] = magnitude_planes(motion_plan, len);
  for (int a = 0; a < 3; ++a) syntax.magnitude_planes[1 + a] = magnitude_planes(axis_plan[a], len);
  syntax.motion_rows = std::move(motion_plan);
  for (int a = 0; a < 3; ++a) syntax.axis_rows[a] = std::move(axis_plan[a]);
  out.payload = write_segment_section(h, syntax, out.bits);
  return out;
}

}  // namespace famc
