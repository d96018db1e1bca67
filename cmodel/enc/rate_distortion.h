// The quality target of the rate-distortion encoder (EncoderConfig::rate_distortion): one
// quantisation step for the whole stream and the Lagrange multiplier of every decision,
// J = D + lambda * R, with D the squared reconstruction error in grid units summed over vertices,
// axes and frames, and R in bits.
#pragma once

#include "enc/encoder.h"

namespace famc {

struct RdTarget {
  // The residual step in the orthonormal DCT domain (the step of coefficients whose squared error is
  // the samples' squared error), Q8 grid units: 2^(G + 3 - q) for q = quant_bits + quant_offset, so
  // that Q 8 on a 16-bit grid is a step of 8 grid units. A segment of n frames quantises its DCT
  // coefficients (docs/fixed_point.md scaling) with step sigma * sqrt(2 / n).
  double sigma_q8 = 0;
  // lambda in grid units^2 per bit: mu * (sigma in grid units)^2, mu = 0.1 (HM's ratio of lambda to
  // the squared step is about 0.09).
  double lambda = 0;
  // The same in the normalised units of one residual row (coefficients in units of sigma): mu.
  double mu = 0;
};

// Precondition: cfg passes validation.
RdTarget rd_target(const EncoderConfig& cfg);

}  // namespace famc
