#include "enc/row_rate.h"

#include <cstdlib>

#include "common/cabac_tables.h"
#include "common/delta_prediction.h"
#include "common/profile.h"

namespace famc {
namespace {

constexpr uint64_t kBypassCost = uint64_t{1} << kCostFracBits;

inline uint32_t decision_cost(const ContextModel& ctx, int bin) {
  return bin == ctx.valMPS ? kCostMps[ctx.pStateIdx] : kCostLps[ctx.pStateIdx];
}

inline uint32_t adapt(ContextModel& ctx, int bin) {
  const uint32_t c = decision_cost(ctx, bin);
  update_context(ctx, bin);
  return c;
}

// Bins of EGk of `value` (all bypass): the prefix ones, its zero, and k_final suffix bits.
inline uint32_t egk_bins(uint32_t value, unsigned k) {
  uint64_t v = value;
  uint32_t bins = 1;
  while (v >= (uint64_t{1} << k)) v -= uint64_t{1} << k, ++k, ++bins;
  return bins + k;
}

}  // namespace

uint64_t uegk_rate(ContextModel* ctx, unsigned count, unsigned k, unsigned ucoff, uint32_t value) {
  const uint32_t ones = value < ucoff ? value : ucoff;
  uint64_t cost = 0;
  for (uint32_t i = 0; i < ones; ++i) cost += adapt(ctx[i < count ? i : count - 1], 1);
  if (value < ucoff) return cost + adapt(ctx[ones < count ? ones : count - 1], 0);
  return cost + egk_bins(value - ucoff, k) * kBypassCost;
}

RowRate::RowRate(int log2n, int f_shift)
    : n_(1u << log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)) {}

uint64_t RowRate::side_info(const DctContexts& ctx, RowSideState s, uint32_t p, uint32_t f) const {
  const bool skip = p == s.p_prev && (p == 0 || f == s.f_pred);
  uint64_t cost = decision_cost(ctx.skip_flag, skip);
  if (skip) return cost;
  ContextModel p_prefix[2] = {ctx.p_prefix[0], ctx.p_prefix[1]};
  cost += uegk_rate(p_prefix, 2, 0, kSideInfoUcoff, p);
  if (p == 0) return cost;
  const int64_t dimres = (int64_t{f} - int64_t{s.f_pred}) / (int64_t{1} << f_shift_);
  const uint32_t mag = static_cast<uint32_t>(dimres < 0 ? -dimres : dimres);
  ContextModel dimres_prefix[2] = {ctx.dimres_prefix[0], ctx.dimres_prefix[1]};
  cost += uegk_rate(dimres_prefix, 2, 0, kSideInfoUcoff, mag);
  if (mag != 0) {
    const DimResSign opt = dimres_sign_options(s.f_pred, mag, f_shift_, f_max_);
    if (opt.pos_admissible && opt.neg_admissible) cost += kBypassCost;
  }
  return cost;
}

uint64_t RowRate::coefficients(const DctContexts& ctx, const LevelCoding& coding, const int32_t* residual,
                               uint64_t budget) const {
  uint32_t last = n_;
  for (uint32_t k = n_; k-- > 0;)
    if (residual[k] != 0) {
      last = k;
      break;
    }
  uint64_t cost = decision_cost(ctx.coded_block_flag, last != n_);
  if (last == n_) return cost;
  for (uint32_t k = 0; k < last; ++k) {
    const bool sig = residual[k] != 0;
    cost += decision_cost(ctx.significant_coeff_flag[k], sig);
    if (sig) cost += decision_cost(ctx.last_significant_coeff_flag[k], 0);
  }
  if (last + 1 < n_)
    cost += decision_cost(ctx.significant_coeff_flag[last], 1) + decision_cost(ctx.last_significant_coeff_flag[last], 1);
  if (cost > budget) return cost;
  ContextModel prefix[2] = {ctx.abs_level_prefix[0], ctx.abs_level_prefix[1]};
  const unsigned count = coding.two_prefix_ctx ? 2 : 1;
  for (uint32_t k = last + 1; k-- > 0;) {
    const int32_t v = residual[k];
    if (v == 0) continue;
    cost += uegk_rate(prefix, count, coding.k, profile::kLevelPrefixLength, static_cast<uint32_t>(std::abs(v)) - 1) +
            kBypassCost;
    if (cost > budget) return cost;
  }
  return cost;
}

}  // namespace famc
