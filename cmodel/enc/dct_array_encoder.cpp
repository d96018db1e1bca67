#include "enc/dct_array_encoder.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "common/binarization.h"
#include "common/delta_prediction.h"

namespace famc {

namespace {

// The residual of row `cur` predicted from `ref` (null for p = 0) over its first f coefficients.
RowPlan make_row(const int32_t* cur, const int32_t* ref, uint32_t p, uint32_t f, uint32_t n) {
  RowPlan r;
  r.p = p;
  r.f = f;
  for (uint32_t k = 0; k < n; ++k) r.residual[k] = cur[k] - (ref && k < f ? ref[k] : 0);
  return r;
}

// For prediction from `ref`: the admissible f with the smallest sum of absolute residuals, given
// tail[k] = sum of |cur[j]| for j >= k. Ties go to the smaller f.
std::pair<uint32_t, int64_t> best_f_by_sad(const int32_t* cur, const int32_t* ref, const int64_t* tail,
                                           uint32_t f_max, int f_shift) {
  int64_t head = 0;  // sum over k < f of |cur - ref|
  uint32_t k = 0, best_f = 1;
  int64_t best = INT64_MAX;
  for (uint32_t f = 1; f <= f_max; f += 1u << f_shift) {
    for (; k < f; ++k) head += std::abs(cur[k] - ref[k]);
    if (head + tail[f] < best) best = head + tail[f], best_f = f;
  }
  return {best_f, best};
}

void suffix_abs_sums(const int32_t* cur, uint32_t n, int64_t* tail) {
  tail[n] = 0;
  for (uint32_t k = n; k-- > 0;) tail[k] = tail[k + 1] + std::abs(cur[k]);
}

}  // namespace

std::vector<RowPlan> plan_rows_sad(const std::vector<int32_t>& levels, uint32_t rows, int log2n, int f_shift,
                                   uint32_t max_p) {
  const uint32_t n = 1u << log2n;
  const uint32_t f_max = delta_f_max(n, f_shift);
  std::vector<RowPlan> plan(rows);
  uint32_t p_prev = 0, f_pred = f_max;
  for (uint32_t v = 0; v < rows; ++v) {
    const int32_t* cur = &levels[size_t{v} * n];
    // tail[k] = sum of |cur[j]| for j >= k: the cost of the coefficients no prediction covers.
    int64_t tail[profile::kMaxDctLength + 1];
    suffix_abs_sums(cur, n, tail);

    const uint32_t p_limit = v < max_p ? v : max_p;
    auto cost_of = [&](uint32_t p, uint32_t f) {
      if (p == 0) return tail[0];
      const int32_t* ref = cur - size_t{p} * n;
      int64_t c = tail[f];
      for (uint32_t k = 0; k < f; ++k) c += std::abs(cur[k] - ref[k]);
      return c;
    };
    uint32_t best_p = p_prev <= p_limit ? p_prev : 0;
    uint32_t best_f = f_pred;
    int64_t best = cost_of(best_p, best_f);
    if (tail[0] < best) best = tail[0], best_p = 0, best_f = f_pred;
    for (uint32_t p = 1; p <= p_limit; ++p) {
      const auto [f, c] = best_f_by_sad(cur, cur - size_t{p} * n, tail, f_max, f_shift);
      if (c < best) best = c, best_p = p, best_f = f;
    }
    RowPlan& r = plan[v];
    r = make_row(cur, best_p > 0 ? cur - size_t{best_p} * n : nullptr, best_p, best_p > 0 ? best_f : f_pred, n);
    p_prev = r.p;
    if (r.p > 0) f_pred = r.f;
  }
  return plan;
}

RateRowPlanner::RateRowPlanner(int log2n, int f_shift, uint32_t max_p, LevelCoding coding, uint32_t p_candidates)
    : n_(1u << log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)), max_p_(max_p),
      p_candidates_(p_candidates), coding_(coding),
      rate_(log2n, f_shift), writer_(log2n, f_shift) {}

RowPlan RateRowPlanner::plan(const std::vector<int32_t>& levels, uint32_t row, DctContexts& ctx) {
  const RowPlan best = choose(levels, row, ctx);
  commit(best, ctx);
  return best;
}

void RateRowPlanner::commit(const RowPlan& row, DctContexts& ctx) {
  CabacRateEstimator estimator;  // codes the row: the contexts and the state move on
  writer_.write(estimator, ctx, coding_, row);
}

RowPlan RateRowPlanner::choose(const std::vector<int32_t>& levels, uint32_t row, const DctContexts& ctx) const {
  const int32_t* cur = &levels[size_t{row} * n_];
  int64_t tail[profile::kMaxDctLength + 1];
  suffix_abs_sums(cur, n_, tail);
  const uint32_t p_limit = row < max_p_ ? row : max_p_;
  const RowSideState side_state{writer_.p_prev(), writer_.f_pred()};

  RowPlan best;
  uint64_t best_cost = UINT64_MAX;
  int32_t residual[profile::kMaxDctLength];
  // A candidate is kept only when strictly cheaper, so one whose side information alone costs as
  // much as the best so far, or whose coefficients pass the rest of the budget, is dropped unseen.
  auto consider = [&](uint32_t p, uint32_t f) {
    if (p == 0) f = side_state.f_pred;
    const uint64_t side = rate_.side_info(ctx, side_state, p, f);
    if (side >= best_cost) return;
    const int32_t* ref = p > 0 ? cur - size_t{p} * n_ : nullptr;
    for (uint32_t k = 0; k < n_; ++k) residual[k] = cur[k] - (ref && k < f ? ref[k] : 0);
    const uint64_t cost = side + rate_.coefficients(ctx, coding_, residual, best_cost - side - 1);
    if (cost >= best_cost) return;
    best_cost = cost;
    best.p = p;
    best.f = f;
    std::copy_n(residual, n_, best.residual);
  };
  if (side_state.p_prev <= p_limit) consider(side_state.p_prev, side_state.f_pred);  // the skip candidate
  consider(0, side_state.f_pred);
  // Every p, or the p_candidates with the smallest sums of absolute residuals (ties: smaller p).
  struct ByP {
    int64_t sad;
    uint32_t p, f;
  };
  ByP by_p[profile::kMaxDeltaOffset];
  for (uint32_t p = 1; p <= p_limit; ++p) {
    const auto [f, sad] = best_f_by_sad(cur, cur - size_t{p} * n_, tail, f_max_, f_shift_);
    by_p[p - 1] = {sad, p, f};
  }
  uint32_t tried = p_limit;
  if (p_candidates_ > 0 && p_candidates_ < p_limit) {
    std::partial_sort(by_p, by_p + p_candidates_, by_p + p_limit, [](const ByP& a, const ByP& b) {
      return a.sad < b.sad || (a.sad == b.sad && a.p < b.p);
    });
    tried = p_candidates_;
  }
  for (uint32_t i = 0; i < tried; ++i) {
    consider(by_p[i].p, side_state.f_pred);
    if (by_p[i].f != side_state.f_pred) consider(by_p[i].p, by_p[i].f);
  }
  return best;
}

LevelCoding choose_level_coding(const std::vector<RowPlan>& rows, int log2n) {
  const uint32_t n = 1u << log2n;
  LevelCoding best;
  uint64_t best_cost = UINT64_MAX;
  for (uint8_t k = profile::kMinLevelK; k <= profile::kMaxLevelK; ++k) {
    for (bool two : {false, true}) {
      ContextModel prefix[2] = {ContextModel::from_init(kEquiprobableInit),
                                ContextModel::from_init(kEquiprobableInit)};
      CabacRateEstimator est;
      const UegkParams params{k, profile::kLevelPrefixLength, false};
      for (const RowPlan& r : rows)
        for (uint32_t i = n; i-- > 0;)
          if (r.residual[i] != 0) encode_uegk(est, {prefix, two ? 2u : 1u}, params, std::abs(r.residual[i]) - 1);
      if (est.cost() < best_cost) {
        best_cost = est.cost();
        best = {k, two};
      }
    }
  }
  return best;
}

DctRowWriter::DctRowWriter(int log2n, int f_shift)
    : n_(1u << log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)), f_pred_(f_max_) {}

void DctRowWriter::write(BinEncoder& enc, DctContexts& ctx, const LevelCoding& coding, const RowPlan& row) {
  const bool skip = row.p == p_prev_ && (row.p == 0 || row.f == f_pred_) && !row.explicit_skip;
  enc.encode_decision(ctx.skip_flag, skip);
  if (!skip) {
    const UegkParams ueg0{0, kSideInfoUcoff, false};
    encode_uegk(enc, {ctx.p_prefix, 2}, ueg0, row.p);
    if (row.p > 0) {
      const int64_t dimres = (int64_t{row.f} - int64_t{f_pred_}) / (int64_t{1} << f_shift_);
      const uint32_t mag = static_cast<uint32_t>(dimres < 0 ? -dimres : dimres);
      encode_uegk(enc, {ctx.dimres_prefix, 2}, ueg0, mag);
      if (mag != 0) {
        const DimResSign opt = dimres_sign_options(f_pred_, mag, f_shift_, f_max_);
        if (opt.pos_admissible && opt.neg_admissible) enc.encode_bypass(dimres < 0);
      }
      f_pred_ = row.f;
    }
  }
  p_prev_ = row.p;

  uint32_t last = n_;
  for (uint32_t k = 0; k < n_; ++k)
    if (row.residual[k] != 0) last = k;
  enc.encode_decision(ctx.coded_block_flag, last != n_);
  if (last == n_) return;
  for (uint32_t k = 0; k + 1 < n_; ++k) {
    const bool sig = row.residual[k] != 0;
    enc.encode_decision(ctx.significant_coeff_flag[k], sig);
    if (sig) {
      enc.encode_decision(ctx.last_significant_coeff_flag[k], k == last);
      if (k == last) break;
    }
  }
  const UegkParams level_params{coding.k, profile::kLevelPrefixLength, false};
  const BinContexts prefix{ctx.abs_level_prefix, coding.two_prefix_ctx ? 2u : 1u};
  for (uint32_t k = last + 1; k-- > 0;) {
    const int32_t v = row.residual[k];
    if (v == 0) continue;
    encode_uegk(enc, prefix, level_params, std::abs(v) - 1);
    enc.encode_bypass(v < 0);
  }
}

}  // namespace famc
