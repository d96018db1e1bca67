// Delta prediction of the DCT stage (paper sec. 4.3 and 5.1), shared by the encoder and the decoder.
//
// Row v of quantised coefficients is predicted from row v - p over its first f coefficients:
//   level_v[k] = residual_v[k] + (p > 0 && k < f ? level_{v-p}[k] : 0).
// f - 1 is a multiple of 2^b, so f is one of 1, 1 + 2^b, 1 + 2 * 2^b, ... up to f_max.
#pragma once

#include <cstdint>

#include "common/profile.h"

namespace famc {

// The largest admissible f for a row of n coefficients: 1 + (((n - 1) >> b) << b).
constexpr uint32_t delta_f_max(uint32_t n, int b) { return 1 + (((n - 1) >> b) << b); }

// Fig. 2 of the paper: the sign of dimRes is coded only when both signs give an admissible f.
// dimPos = f_pred + (|dimRes| << b) must not exceed f_max; dimNeg = f_pred - (|dimRes| << b) must be > 0.
struct DimResSign {
  bool pos_admissible;
  bool neg_admissible;
};
constexpr DimResSign dimres_sign_options(uint32_t f_pred, uint32_t dimres_abs, int b, uint32_t f_max) {
  const uint64_t delta = uint64_t{dimres_abs} << b;
  return {f_pred + delta <= f_max, delta < f_pred};
}

// Inverse delta prediction over one array: keeps the levels of the last 33 rows (p <= 32), a ring
// buffer of 33 x 64 levels, and adds rows in order.
class DeltaHistory {
 public:
  // Precondition: n <= 64.
  explicit DeltaHistory(uint32_t n) : n_(n) {}
  uint32_t rows() const { return rows_; }
  // Adds the next row from its residual and (p, f), writing its levels. Preconditions: p <= min(rows(),
  // 32), f <= n. Returns false when a level exceeds the profile's 17 bits (that level is stored as 0).
  bool add_row(const int32_t* residual, uint32_t p, uint32_t f, int32_t* levels) {
    int32_t* row = history_[rows_ % kHistory];
    const int32_t* ref = history_[(rows_ + kHistory - p) % kHistory];
    const uint32_t predicted = p == 0 ? 0 : f < n_ ? f : n_;  // levels k < f are predicted from row r - p
    bool ok = true;
    auto store = [&](uint32_t k, int32_t v) {
      if (v > profile::kMaxAbsLevel || v < -profile::kMaxAbsLevel) ok = false, v = 0;
      row[k] = levels[k] = v;
    };
    for (uint32_t k = 0; k < predicted; ++k) store(k, residual[k] + ref[k]);
    for (uint32_t k = predicted; k < n_; ++k) store(k, residual[k]);
    ++rows_;
    return ok;
  }

 private:
  static constexpr uint32_t kHistory = profile::kMaxDeltaOffset + 1;
  uint32_t n_;
  uint32_t rows_ = 0;
  int32_t history_[kHistory][profile::kMaxDctLength] = {};
};

}  // namespace famc
