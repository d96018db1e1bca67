#include "enc/rdoq.h"

#include <cmath>
#include <limits>

#include "common/cabac_tables.h"
#include "common/profile.h"
#include "enc/row_rate.h"

namespace famc {
namespace {

constexpr double kQ15 = 1.0 / (1 << kCostFracBits);

double bits_of(const ContextModel& ctx, int bin) {
  return kQ15 * (bin == ctx.valMPS ? kCostMps[ctx.pStateIdx] : kCostLps[ctx.pStateIdx]);
}

// The bits of abs_level_minus1 = m - 1 (UEGk on fixed prefix contexts) and its sign, for m >= 1.
class LevelBits {
 public:
  LevelBits(const DctContexts& ctx, const LevelCoding& coding) : k_(coding.k) {
    const unsigned count = coding.two_prefix_ctx ? 2 : 1;
    ones_[0] = 0;
    for (uint32_t i = 0; i < kUcoff; ++i) {
      const ContextModel& c = ctx.abs_level_prefix[i < count ? i : count - 1];
      ones_[i + 1] = ones_[i] + bits_of(c, 1);
      zero_[i] = bits_of(c, 0);
    }
  }
  double operator()(uint32_t m) const {
    const uint32_t v = m - 1;
    if (v < kUcoff) return ones_[v] + zero_[v] + 1.0;
    uint64_t rest = v - kUcoff;
    unsigned k = k_, bins = 1;
    while (rest >= (uint64_t{1} << k)) rest -= uint64_t{1} << k, ++k, ++bins;
    return ones_[kUcoff] + bins + k + 1.0;
  }

 private:
  static constexpr uint32_t kUcoff = profile::kLevelPrefixLength;
  unsigned k_;
  double ones_[kUcoff + 1];
  double zero_[kUcoff];
};

}  // namespace

RdoqResult rdoq_row(const DctContexts& ctx, const LevelCoding& coding, uint32_t n, double mu, const double* target,
                    const int32_t* lower, const int32_t* upper, int32_t* residual) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const LevelBits level_bits(ctx, coding);
  // Per coefficient: the best cost before the last position (zero or not), and as the last one.
  double before[profile::kMaxDctLength], as_last[profile::kMaxDctLength], zero[profile::kMaxDctLength];
  int32_t pick_before[profile::kMaxDctLength], pick_last[profile::kMaxDctLength];
  for (uint32_t k = 0; k < n; ++k) {
    const double t = target[k];
    zero[k] = t * t;
    const bool flags = k + 1 < n;  // coefficient N - 1 has no flags of its own
    before[k] = flags ? zero[k] + mu * bits_of(ctx.significant_coeff_flag[k], 0) : kInf;
    pick_before[k] = 0;
    as_last[k] = kInf;
    pick_last[k] = 0;
    const double sig = flags ? bits_of(ctx.significant_coeff_flag[k], 1) : 0.0;
    const int32_t candidates[2] = {static_cast<int32_t>(std::floor(t)), static_cast<int32_t>(std::ceil(t))};
    for (int i = 0; i < 2; ++i) {
      const int32_t r = candidates[i];
      if (r == 0 || r < lower[k] || r > upper[k] || (i == 1 && r == candidates[0])) continue;
      const double d = (t - r) * (t - r);
      const double level = level_bits(static_cast<uint32_t>(r < 0 ? -r : r));
      if (flags) {
        const double b = d + mu * (sig + bits_of(ctx.last_significant_coeff_flag[k], 0) + level);
        if (b < before[k]) before[k] = b, pick_before[k] = r;
      }
      const double l = d + mu * (sig + (flags ? bits_of(ctx.last_significant_coeff_flag[k], 1) : 0.0) + level);
      if (l < as_last[k]) as_last[k] = l, pick_last[k] = r;
    }
  }
  // J(last = L) = cbf(1) + sum_{k < L} before[k] + as_last[L] + sum_{k > L} zero[k].
  double tail = 0;
  for (uint32_t k = 0; k < n; ++k) tail += zero[k];
  double best = mu * bits_of(ctx.coded_block_flag, 0) + tail;
  uint32_t best_last = n;  // n: every residual zero
  double head = mu * bits_of(ctx.coded_block_flag, 1);
  for (uint32_t L = 0; L < n && head < best; ++L) {
    tail -= zero[L];
    const double j = head + as_last[L] + tail;
    if (j < best) best = j, best_last = L;
    head += before[L];
  }
  RdoqResult res;
  res.bits = bits_of(ctx.coded_block_flag, best_last != n);
  for (uint32_t k = 0; k < n; ++k) {
    const int32_t r = residual[k] = best_last == n ? 0 : k < best_last ? pick_before[k] : k == best_last ? pick_last[k] : 0;
    const double d = target[k] - r;
    res.distortion += d * d;
    if (k > best_last || best_last == n) continue;
    if (k + 1 < n) {
      res.bits += bits_of(ctx.significant_coeff_flag[k], r != 0);
      if (r != 0) res.bits += bits_of(ctx.last_significant_coeff_flag[k], k == best_last);
    }
    if (r != 0) res.bits += level_bits(static_cast<uint32_t>(r < 0 ? -r : r));
  }
  return res;
}

}  // namespace famc

namespace famc {

KeptSamples::KeptSamples(uint32_t n, uint32_t N) : n_(n), N_(N), basis_(size_t{n} * N) {
  const double pi = std::acos(-1.0);
  for (uint32_t t = 0; t < n; ++t)
    for (uint32_t k = 0; k < N; ++k)
      basis_[t * N + k] = (k == 0 ? std::sqrt(0.5) : 1.0) * std::cos(pi * (2.0 * t + 1.0) * k / (2.0 * N));
}

double refine_for_kept_samples(const DctContexts& ctx, const LevelCoding& coding, const KeptSamples& kept, double mu,
                               const double* target, const int32_t* lower, const int32_t* upper, int32_t* residual) {
  const uint32_t n = kept.n(), N = kept.N();
  int log2n = 0;
  while ((1u << log2n) < N) ++log2n;
  const RowRate rate(log2n, 0);
  const double scale = 2.0 / n;
  double error[profile::kMaxDctLength];  // E_t = sum_k B[t][k] (target_k - residual_k)
  for (uint32_t t = 0; t < n; ++t) {
    error[t] = 0;
    for (uint32_t k = 0; k < N; ++k) error[t] += kept.at(t, k) * (target[k] - residual[k]);
  }
  double distortion = 0;
  for (uint32_t t = 0; t < n; ++t) distortion += error[t] * error[t];
  distortion *= scale;
  double bits = double(rate.coefficients(ctx, coding, residual)) * kQ15;
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (uint32_t k = N; k-- > 0;) {
      const int32_t r = residual[k];
      double dot = 0, norm = 0;
      for (uint32_t t = 0; t < n; ++t) dot += kept.at(t, k) * error[t], norm += kept.at(t, k) * kept.at(t, k);
      double best_gain = 0;
      int32_t best_r = r;
      double best_bits = bits;
      for (const int32_t c : {r - 1, r + 1, 0}) {
        if (c == r || c < lower[k] || c > upper[k]) continue;
        const double delta = c - r;  // the residual rises by delta: every E_t falls by B[t][k] delta
        const double d_change = scale * (delta * delta * norm - 2.0 * delta * dot);
        residual[k] = c;
        const double b = double(rate.coefficients(ctx, coding, residual)) * kQ15;
        residual[k] = r;
        const double gain = -(d_change + mu * (b - bits));
        if (gain > best_gain + 1e-12) best_gain = gain, best_r = c, best_bits = b;
      }
      if (best_r == r) continue;
      const double delta = best_r - r;
      for (uint32_t t = 0; t < n; ++t) error[t] -= kept.at(t, k) * delta;
      residual[k] = best_r;
      distortion -= best_gain + mu * (best_bits - bits);
      bits = best_bits;
      moved = true;
    }
    if (!moved) break;
  }
  return distortion + mu * bits;
}

}  // namespace famc
