// Inverse delta prediction (docs/bitstream.md, "Inverse delta prediction"; common/delta_prediction.h):
// row v's levels from its residual and the levels of row v - p, for every entropy_coder's rows. Inline:
// it runs once per row inside the row decoders' loops.
#pragma once

#include <cstdint>

#include "common/profile.h"

namespace famc {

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
