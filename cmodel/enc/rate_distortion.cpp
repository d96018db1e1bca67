#include "enc/rate_distortion.h"

#include <cmath>

namespace famc {

namespace {
constexpr double kSigmaOffsetBits = 3;  // q = 8 on a 16-bit grid: sigma = 8 grid units
constexpr double kMu = 0.1;             // lambda / sigma^2
}  // namespace

RdTarget rd_target(const EncoderConfig& cfg) {
  RdTarget t;
  t.sigma_q8 = std::exp2(cfg.grid_bits + kSigmaOffsetBits - (cfg.quant_bits + cfg.quant_offset));
  const double sigma_grid = t.sigma_q8 / 256.0;
  t.mu = kMu;
  t.lambda = kMu * sigma_grid * sigma_grid;
  return t;
}

}  // namespace famc
