// Dequantisation of the DCT stage, shared by encoder (closed loop) and decoder.
// coefficient = level * step, both integers; |level| < 2^17, step < 2^24; a product beyond 32 bits
// (profile::kMaxAbsCoefficient) is a profile violation.
#pragma once

#include <cstdint>

#include "common/profile.h"

namespace famc {

// Writes len coefficients; returns false (the coefficients that overflow are then unspecified) when
// one overflows.
inline bool dequantise_row(const int32_t* levels, uint32_t len, uint32_t step, int32_t* coeffs) {
  bool overflow = false;
  for (uint32_t k = 0; k < len; ++k) {
    const int64_t c = int64_t{levels[k]} * step;
    overflow |= static_cast<uint64_t>(c + profile::kMaxAbsCoefficient) > 2 * static_cast<uint64_t>(profile::kMaxAbsCoefficient);
    coeffs[k] = static_cast<int32_t>(c);
  }
  return !overflow;
}

}  // namespace famc
