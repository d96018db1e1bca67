#include "common/binarization.h"

namespace famc {
namespace {

void encode_bin(BinEncoder& enc, ContextModel* ctx, int bin) {
  if (ctx)
    enc.encode_decision(*ctx, bin);
  else
    enc.encode_bypass(bin);
}

int decode_bin(CabacDecoder& dec, ContextModel* ctx) {
  return ctx ? dec.decode_decision(*ctx) : dec.decode_bypass();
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

uint32_t decode_fl(CabacDecoder& dec, BinContexts ctxs, unsigned nbits) {
  uint32_t value = 0;
  for (unsigned i = 0; i < nbits; ++i) value |= static_cast<uint32_t>(decode_bin(dec, ctxs.at(i))) << i;
  return value;
}

uint64_t cost_fl(BinContexts ctxs, uint32_t value, unsigned nbits) {
  return cost_on_copies(ctxs, [&](BinEncoder& e, BinContexts c) { encode_fl(e, c, value, nbits); });
}

// U and TU -----------------------------------------------------------------------------------------
void encode_unary(BinEncoder& enc, BinContexts ctxs, uint32_t value) {
  for (uint32_t i = 0; i < value; ++i) encode_bin(enc, ctxs.at(i), 1);
  encode_bin(enc, ctxs.at(value), 0);
}

uint32_t decode_unary(CabacDecoder& dec, BinContexts ctxs, uint32_t max_value) {
  uint32_t value = 0;
  while (decode_bin(dec, ctxs.at(value))) {
    if (value == max_value) {
      dec.fail(ErrorId::unary_length);
      return value;
    }
    ++value;
  }
  return value;
}

uint64_t cost_unary(BinContexts ctxs, uint32_t value) {
  return cost_on_copies(ctxs, [&](BinEncoder& e, BinContexts c) { encode_unary(e, c, value); });
}

void encode_tu(BinEncoder& enc, BinContexts ctxs, uint32_t value, uint32_t cmax) {
  for (uint32_t i = 0; i < value; ++i) encode_bin(enc, ctxs.at(i), 1);
  if (value < cmax) encode_bin(enc, ctxs.at(value), 0);
}

uint32_t decode_tu(CabacDecoder& dec, BinContexts ctxs, uint32_t cmax) {
  uint32_t value = 0;
  while (value < cmax && decode_bin(dec, ctxs.at(value))) ++value;
  return value;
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

uint32_t decode_egk(CabacDecoder& dec, unsigned k) {
  uint64_t base = 0;  // sum of 2^j over the prefix ones
  while (dec.decode_bypass()) {
    base += uint64_t{1} << k;
    if (++k >= 32) {
      dec.fail(ErrorId::eg_prefix);
      return 0;
    }
  }
  uint64_t suffix = 0;
  while (k--) suffix = (suffix << 1) | static_cast<uint64_t>(dec.decode_bypass());
  // base = 2^k - 2^k0 and suffix < 2^k with k <= 31 here: the value is below 2^32.
  return static_cast<uint32_t>(base + suffix);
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

int64_t decode_uegk(CabacDecoder& dec, BinContexts prefix, const UegkParams& p) {
  uint64_t mag = decode_tu(dec, prefix, p.ucoff);
  if (mag == p.ucoff) mag += decode_egk(dec, p.k);
  if (mag >= (uint64_t{1} << 31)) {
    dec.fail(ErrorId::ueg_magnitude);
    return 0;
  }
  const int64_t value = static_cast<int64_t>(mag);
  if (p.is_signed && mag != 0 && dec.decode_bypass()) return -value;
  return value;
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

void decode_bitplanes(CabacDecoder& dec, BinContexts ctxs, uint32_t* values, size_t n,
                      unsigned nplanes) {
  for (size_t i = 0; i < n; ++i) values[i] = 0;
  for (unsigned plane = nplanes; plane-- > 0 && dec.ok();) {  // stop early once the data ran out
    const unsigned bin_idx = nplanes - 1 - plane;
    for (size_t i = 0; i < n; ++i)
      values[i] |= static_cast<uint32_t>(decode_bin(dec, ctxs.at(bin_idx))) << plane;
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

void decode_symbol_runs(CabacDecoder& dec, BinContexts symbol, BinContexts run, uint32_t* symbols,
                        size_t n, unsigned symbol_bits, uint32_t max_symbol) {
  size_t i = 0;
  while (i < n && dec.ok()) {
    const uint32_t s = decode_fl(dec, symbol, symbol_bits);
    const int64_t run_minus1 = decode_uegk(dec, run, kRunUegParams);
    if (s > max_symbol) {
      dec.fail(ErrorId::partition_symbol);
      break;
    }
    if (static_cast<uint64_t>(run_minus1) >= n - i) {
      dec.fail(ErrorId::partition_run);
      break;
    }
    for (int64_t r = 0; r <= run_minus1; ++r) symbols[i++] = s;
  }
  for (; i < n; ++i) symbols[i] = 0;  // defined contents after an error
}

uint64_t cost_symbol_runs(BinContexts symbol, BinContexts run, const uint32_t* symbols, size_t n,
                          unsigned symbol_bits) {
  return cost_on_copies(symbol, run, [&](BinEncoder& e, BinContexts s, BinContexts r) {
    encode_symbol_runs(e, s, r, symbols, n, symbol_bits);
  });
}

}  // namespace famc
