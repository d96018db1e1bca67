#include "cycles/needs.h"

#include <algorithm>
#include <string>

#include "common/profile.h"

namespace famc::cycles {
namespace {

// Bins of UEGk(k, uCoff) for `value` (docs/bitstream.md, "Binarizations"): the truncated-unary prefix,
// then the Exp-Golomb prefix and suffix; `regular` receives the prefix bins (on contexts).
uint64_t uegk_bins(uint64_t value, unsigned k, unsigned ucoff, uint64_t& regular) {
  if (value < ucoff) {
    regular = value + 1;
    return value + 1;
  }
  regular = ucoff;
  uint64_t v = value - ucoff, ones = 0;
  while (v >= (uint64_t{1} << k)) {
    v -= uint64_t{1} << k;
    ++ones;
    ++k;
  }
  return ucoff + ones + 1 + k;
}

}  // namespace

namespace detail {

void fill_needs(const Estimate& e, uint32_t triangles, uint32_t max_frames, uint32_t max_log2_length, Needs& n) {
  n.vertices = e.vertices;
  n.triangles = triangles;
  n.max_segment_frames = max_frames;
  n.max_dct_length = 1u << max_log2_length;
  const uint64_t V = n.vertices, W = n.weights, K = n.clusters, N = n.max_dct_length, F = max_frames;
  // the RTL's sizes from the profile: a row's positions, the neighbours of a cluster, the delta
  // prediction's history rows (p rows back and the current one)
  const uint64_t kRow = profile::kMaxDctLength, kNeighbours = profile::kMaxClusterNeighbours,
                 kHistoryRows = profile::kMaxDeltaOffset + 1;
  // the memories of rtl_sim/, sized for the stream (widths as there)
  n.memories = {
      {"vertex order seen map (imesh)", V},
      {"cluster and eta per vertex (skinning)", V * (6 + 1)},
      {"neighbour weight list (skinning)", W * 13},
      {"context states", 512 * 7},
      {"significant positions (DCT row)", kRow * 6},
      {"residuals and level history (delta)", kRow * 19 + 4 * kHistoryRows * N * 18},
      {"coefficients of a row (dequant_idct)", kRow * 32},
      {"x0, cluster, eta, own weight per vertex (recon)", V * (48 + 6 + 1 + 13)},
      {"neighbour weights (recon)", W * 13},
      {"centres and neighbour lists (recon)", K * 48 + K * kNeighbours * 6},
      {"segment motion D, b (recon)", F * K * (9 * 28 + 3 * 32)},
      {"residual rows of a vertex (recon)", 3 * N * 27},
  };
  n.memory_bits = 0;
  for (const auto& m : n.memories) n.memory_bits += m.bits;
  // the limits of the estimate's level (its vertex, triangle and neighbour-weight limits; the other
  // limits are the v1 profile's, which every decoded stream is within)
  const profile::Level& l = profile::level(e.level);
  if (V > l.max_vertices)
    n.above_profile.push_back("num_vertices " + std::to_string(V) + " > " + std::to_string(l.max_vertices));
  if (triangles > l.max_triangles)
    n.above_profile.push_back("num_triangles " + std::to_string(triangles) + " > " + std::to_string(l.max_triangles));
  if (W > l.max_weights)
    n.above_profile.push_back("neighbour weights " + std::to_string(W) + " > " + std::to_string(l.max_weights));
  n.level = 0;
  for (int i = profile::kNumLevels; i >= 1; --i) {
    const profile::Level& li = profile::level(i);
    if (V <= li.max_vertices && triangles <= li.max_triangles && W <= li.max_weights) n.level = i;
  }
}

}  // namespace detail

uint64_t worst_case_frame_cycles(const ArchConfig& arch, int level) {
  // The hardware level's largest segment: its most vertices, the profile's most clusters each with
  // the most neighbours, N = n at the longest DCT, every row at the largest code of each element. At
  // every clock edge but the first some process does a step (a process waits only for its input,
  // and the parser never does), so a stream's cycles are at most 1 + the sum of the processes' busy
  // cycles; per frame, that sum per segment over its frames. The parser is bounded by one step per
  // bin (bins that share a cycle only make it shorter).
  const uint64_t V = profile::level(level).max_vertices, K = profile::kMaxClusters, N = profile::kMaxDctLength,
                 n = profile::kMaxSegmentFrames, rows = uint64_t{profile::kAffineParams} * K + 3 * V;
  uint64_t reg = 0;
  const SyntaxSpec& p = syntax_spec(SyntaxId::p);
  const SyntaxSpec& dimres = syntax_spec(SyntaxId::abs_dim_res);
  const uint64_t p_bins = 1 + uegk_bins(profile::kMaxDeltaOffset, p.k, p.ucoff, reg);  // skip_flag, p
  const uint64_t dimres_bins = uegk_bins(N, dimres.k, dimres.ucoff, reg) + 1;  // |dim res| <= f_max, sign
  uint64_t level_bins = 0;
  for (int k = profile::kMinLevelK; k <= profile::kMaxLevelK; ++k)
    level_bins = std::max(level_bins, uegk_bins(2 * uint64_t{profile::kMaxAbsLevel} - 1, static_cast<unsigned>(k),
                                                profile::kLevelPrefixLength, reg) + 1);
  const uint64_t row_bins = p_bins + dimres_bins + 1 + 2 * (N - 1) + N * level_bins;  // cbf, map, levels
  const uint64_t parser = rows * row_bins;
  const uint64_t delta = rows * (1 + N + 1 + N);
  const uint64_t idct = rows * (1 + N + n * ((N + static_cast<uint64_t>(arch.idct_lanes) - 1) / arch.idct_lanes));
  const uint64_t recon = rows * n + V * n * (1 + profile::kMaxClusterNeighbours);
  return (parser + delta + idct + recon + n - 1) / n;
}

}  // namespace famc::cycles
