#include "common/binarization.h"

namespace famc {
namespace {

void encode_bin(BinEncoder& enc, ContextModel* ctx, int bin) {
  if (ctx)
    enc.encode_decision(*ctx, bin);
  else
    enc.encode_bypass(bin);
}

// Runs `encode(estimator, contexts)` on private copies of the contexts and returns the Q15 cost.
template <class Encode>
uint64_t cost_on_copies(BinContexts ctxs, Encode&& encode) {
  ContextModel copy[kMaxCostContexts];
  const unsigned count = ctxs.count < kMaxCostContexts ? ctxs.count : kMaxCostContexts;
  for (unsigned i = 0; i < count; ++i) copy[i] = ctxs.ctx[i];
  CabacRateEstimator est;
  encode(est, BinContexts{count ? copy : nullptr, count});
  return est.cost();
}

template <class Encode>
uint64_t cost_on_copies(BinContexts a, BinContexts b, Encode&& encode) {
  ContextModel copy_a[kMaxCostContexts], copy_b[kMaxCostContexts];
  const unsigned na = a.count < kMaxCostContexts ? a.count : kMaxCostContexts;
  const unsigned nb = b.count < kMaxCostContexts ? b.count : kMaxCostContexts;
  for (unsigned i = 0; i < na; ++i) copy_a[i] = a.ctx[i];
  for (unsigned i = 0; i < nb; ++i) copy_b[i] = b.ctx[i];
  CabacRateEstimator est;
  encode(est, BinContexts{na ? copy_a : nullptr, na}, BinContexts{nb ? copy_b : nullptr, nb});
  return est.cost();
}

}  // namespace

// FL ---------------------------------------------------------------------------------------------
void encode_fl(BinEncoder& enc, BinContexts ctxs, uint32_t value, unsigned nbits) {
  for (unsigned i = 0; i < nbits; ++i) encode_bin(enc, ctxs.at(i), (value >> i) & 1);
}

uint64_t cost_fl(BinContexts ctxs, uint32_t value, unsigned nbits) {
  return cost_on_copies(ctxs, [&](BinEncoder& e, BinContexts c) { encode_fl(e, c, value, nbits); });
}

// U and TU -----------------------------------------------------------------------------------------
void encode_unary(BinEncoder& enc, BinContexts ctxs, uint32_t value) {
  for (uint32_t i = 0; i < value; ++i) encode_bin(enc, ctxs.at(i), 1);
  encode_bin(enc, ctxs.at(value), 0);
}

uint64_t cost_unary(BinContexts ctxs, uint32_t value) {
  return cost_on_copies(ctxs, [&](BinEncoder& e, BinContexts c) { encode_unary(e, c, value); });
}

void encode_tu(BinEncoder& enc, BinContexts ctxs, uint32_t value, uint32_t cmax) {
  for (uint32_t i = 0; i < value; ++i) encode_bin(enc, ctxs.at(i), 1);
  if (value < cmax) encode_bin(enc, ctxs.at(value), 0);
}

uint64_t cost_tu(BinContexts ctxs, uint32_t value, uint32_t cmax) {
  return cost_on_copies(ctxs, [&](BinEncoder& e, BinContexts c) { encode_tu(e, c, value, cmax); });
}

// EGk ----------------------------------------------------------------------------------------------
void encode_egk(BinEncoder& enc, uint32_t value, unsigned k) {
  // Same as the H.264 pseudo-code of clause 9.3.2.3, in 64-bit arithmetic so k may reach 31.
  uint64_t v = value;
  while (v >= (uint64_t{1} << k)) {
    enc.encode_bypass(1);
    v -= uint64_t{1} << k;
    ++k;
  }
  enc.encode_bypass(0);
  while (k--) enc.encode_bypass(static_cast<int>((v >> k) & 1));
}

uint64_t cost_egk(uint32_t value, unsigned k) {
  CabacRateEstimator est;
  encode_egk(est, value, k);
  return est.cost();
}

// UEGk ---------------------------------------------------------------------------------------------
void encode_uegk(BinEncoder& enc, BinContexts prefix, const UegkParams& p, int64_t value) {
  const uint64_t mag = static_cast<uint64_t>(value < 0 ? -value : value);
  const uint32_t prefix_val = mag < p.ucoff ? static_cast<uint32_t>(mag) : p.ucoff;
  encode_tu(enc, prefix, prefix_val, p.ucoff);
  if (mag >= p.ucoff) encode_egk(enc, static_cast<uint32_t>(mag - p.ucoff), p.k);
  if (p.is_signed && mag != 0) enc.encode_bypass(value < 0);
}

uint64_t cost_uegk(BinContexts prefix, const UegkParams& p, int64_t value) {
  return cost_on_copies(prefix, [&](BinEncoder& e, BinContexts c) { encode_uegk(e, c, p, value); });
}

// Bit planes ---------------------------------------------------------------------------------------
void encode_bitplanes(BinEncoder& enc, BinContexts ctxs, const uint32_t* values, size_t n,
                      unsigned nplanes) {
  for (unsigned plane = nplanes; plane-- > 0;) {
    const unsigned bin_idx = nplanes - 1 - plane;  // 0 for the MSB plane
    for (size_t i = 0; i < n; ++i) encode_bin(enc, ctxs.at(bin_idx), (values[i] >> plane) & 1);
  }
}

uint64_t cost_bitplanes(BinContexts ctxs, const uint32_t* values, size_t n, unsigned nplanes) {
  return cost_on_copies(
      ctxs, [&](BinEncoder& e, BinContexts c) { encode_bitplanes(e, c, values, n, nplanes); });
}

// (symbol, run) pairs ------------------------------------------------------------------------------
void encode_symbol_runs(BinEncoder& enc, BinContexts symbol, BinContexts run, const uint32_t* symbols,
                        size_t n, unsigned symbol_bits) {
  size_t i = 0;
  while (i < n) {
    size_t j = i + 1;
    while (j < n && symbols[j] == symbols[i]) ++j;
    encode_fl(enc, symbol, symbols[i], symbol_bits);
    encode_uegk(enc, run, kRunUegParams, static_cast<int64_t>(j - i - 1));
    i = j;
  }
}

uint64_t cost_symbol_runs(BinContexts symbol, BinContexts run, const uint32_t* symbols, size_t n,
                          unsigned symbol_bits) {
  return cost_on_copies(symbol, run, [&](BinEncoder& e, BinContexts s, BinContexts r) {
    encode_symbol_runs(e, s, r, symbols, n, symbol_bits);
  });
}

}  // namespace famc
