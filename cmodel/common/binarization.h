// Binarizations of famc (names after ITU-T H.264 clause 9.3.2 and Marpe et al., "CABAC for FAMC"):
// fixed-length (FL), unary (U), truncated unary (TU), k-th order Exp-Golomb (EGk), concatenated
// unary / k-th order Exp-Golomb (UEGk), bit planes MSB to LSB, and (symbol, run) pairs.
//
// Each comes as encode (into a BinEncoder: the real writer or the rate estimator), decode and cost
// (Q15 bits under a copy of the contexts: the contexts are not changed). Bin strings are listed in
// docs/cabac.md.
//
// The decoders are templates on the bin decoder `Bins`, anything with decode_decision(ContextModel&),
// decode_bypass(), ok() and fail(ErrorId): the golden decoder's engine (CabacDecoder), the same engine
// with every bin reported (dec/trace.h), or the reference engine (CabacDecoderRef). They are defined
// here, inline, so that the engine's registers stay in machine registers across a bin string.
//
// Context selection: a BinContexts names `count` contexts; bin i of the string uses
// ctx[min(i, count - 1)], and count == 0 means every bin is a bypass bin.
//
// Decoders never loop unboundedly: every decode has a stated maximum; a bin string beyond it
// records StatusCode::corrupt in the decoder and returns a value within range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "common/cabac_decoder.h"
#include "common/cabac_encoder.h"
#include "common/status.h"

namespace famc {

// Whether a bin decoder may run on copies of itself and of a context (Bins::kRunsOnCopies): the engine
// may; a bin decoder that reports each bin's context by its address (the golden decoder's trace) may not.
template <class Bins, class = void>
struct runs_on_copies : std::false_type {};
template <class Bins>
struct runs_on_copies<Bins, std::void_t<decltype(Bins::kRunsOnCopies)>> : std::bool_constant<Bins::kRunsOnCopies> {};

struct BinContexts {
  ContextModel* ctx = nullptr;
  unsigned count = 0;  // 0: bypass

  static BinContexts bypass() { return {}; }
  static BinContexts one(ContextModel& c) { return {&c, 1}; }
  ContextModel* at(unsigned bin_idx) const {
    return count == 0 ? nullptr : &ctx[bin_idx < count ? bin_idx : count - 1];
  }
};

// The largest number of contexts a cost function copies (every famc binarization uses fewer).
constexpr unsigned kMaxCostContexts = 16;

// --- FL: `nbits` bins, bin i = bit i of the value (LSB first, H.264 clause 9.3.2.5). ---------------
// Preconditions: nbits <= 32, value < 2^nbits.
void encode_fl(BinEncoder& enc, BinContexts ctxs, uint32_t value, unsigned nbits);
template <class Bins>
uint32_t decode_fl(Bins& dec, BinContexts ctxs, unsigned nbits);
uint64_t cost_fl(BinContexts ctxs, uint32_t value, unsigned nbits);

// --- U: value ones then a zero (clause 9.3.2.2). ---------------------------------------------------
// decode_unary fails (corrupt) after more than max_value ones.
void encode_unary(BinEncoder& enc, BinContexts ctxs, uint32_t value);
template <class Bins>
uint32_t decode_unary(Bins& dec, BinContexts ctxs, uint32_t max_value);
uint64_t cost_unary(BinContexts ctxs, uint32_t value);

// --- TU with cMax: unary, without the terminating zero when value == cMax. Precondition: value <= cMax.
void encode_tu(BinEncoder& enc, BinContexts ctxs, uint32_t value, uint32_t cmax);
template <class Bins>
uint32_t decode_tu(Bins& dec, BinContexts ctxs, uint32_t cmax);
uint64_t cost_tu(BinContexts ctxs, uint32_t value, uint32_t cmax);

// --- EGk (clause 9.3.2.3 suffix), all bins bypass. ---------------------------------------------------
// Preconditions: k <= 31; value + 2^k (value's EGk code) fits in 32 bits, i.e. value <= 2^32 - 2^k - 1.
// decode_egk fails (corrupt) when the prefix would exceed 32 bits.
void encode_egk(BinEncoder& enc, uint32_t value, unsigned k);
template <class Bins>
uint32_t decode_egk(Bins& dec, unsigned k);
uint64_t cost_egk(uint32_t value, unsigned k);

// --- UEGk (clause 9.3.2.3): TU prefix of min(|v|, uCoff) with cMax = uCoff on the prefix contexts
// (1 context for every prefix bin, or 2: one for the first bin and one for the rest); when
// |v| >= uCoff an EGk suffix of |v| - uCoff (bypass); for signed values a bypass sign bin after the
// magnitude when v != 0 (1 = negative).
struct UegkParams {
  unsigned k = 0;       // 0..31
  unsigned ucoff = 14;  // prefix cut-off, 1..64
  bool is_signed = false;
};
// Preconditions: |value| < 2^31; unsigned: value >= 0.
void encode_uegk(BinEncoder& enc, BinContexts prefix, const UegkParams& p, int64_t value);
template <class Bins>
int64_t decode_uegk(Bins& dec, BinContexts prefix, const UegkParams& p);
uint64_t cost_uegk(BinContexts prefix, const UegkParams& p, int64_t value);

// --- Bit planes: n values of nplanes bits, plane by plane from the MSB (plane nplanes-1) to the LSB,
// values in order within a plane. Preconditions: nplanes <= 32, every value < 2^nplanes.
void encode_bitplanes(BinEncoder& enc, BinContexts ctxs, const uint32_t* values, size_t n,
                      unsigned nplanes);
template <class Bins>
void decode_bitplanes(Bins& dec, BinContexts ctxs, uint32_t* values, size_t n, unsigned nplanes);
uint64_t cost_bitplanes(BinContexts ctxs, const uint32_t* values, size_t n, unsigned nplanes);

// --- (symbol, run) pairs (paper sec. 4.1): the vector is cut into maximal runs of equal symbols;
// each run is coded as the symbol in FL with symbol_bits bins on `symbol` contexts, then run - 1 in
// UEG0 (uCoff 14) on `run` contexts.
// Preconditions: n >= 1, symbol_bits <= 32, every symbol < 2^symbol_bits.
// decode_symbol_runs fails (corrupt) when a symbol exceeds max_symbol or a run passes n.
constexpr UegkParams kRunUegParams{syntax_spec(SyntaxId::partition_run_minus1).k,
                                   syntax_spec(SyntaxId::partition_run_minus1).ucoff, false};
// num_neighbours: UEG0, uCoff 8 (spec/syntax.def).
constexpr UegkParams kNeighbourCountParams{syntax_spec(SyntaxId::num_neighbours).k,
                                           syntax_spec(SyntaxId::num_neighbours).ucoff, false};
void encode_symbol_runs(BinEncoder& enc, BinContexts symbol, BinContexts run, const uint32_t* symbols,
                        size_t n, unsigned symbol_bits);
// `report` is told each pair as it is decoded (the golden decoder's trace: partition_symbol[i] and
// partition_run_minus1[i]): report.mark() is called before each element and
// report.element(id, i, value, mark) after it; NoElementReport reports nothing.
struct NoElementReport {
  uint64_t mark() const { return 0; }
  void element(SyntaxId, int32_t, int64_t, uint64_t) const {}
};
template <class Bins, class Report = NoElementReport>
void decode_symbol_runs(Bins& dec, BinContexts symbol, BinContexts run, uint32_t* symbols, size_t n,
                        unsigned symbol_bits, uint32_t max_symbol, const Report& report = {});
uint64_t cost_symbol_runs(BinContexts symbol, BinContexts run, const uint32_t* symbols, size_t n,
                          unsigned symbol_bits);

// --- Decoder definitions ---------------------------------------------------------------------------

template <class Bins>
inline int decode_bin(Bins& dec, ContextModel* ctx) {
  return ctx ? dec.decode_decision(*ctx) : dec.decode_bypass();
}

template <class Bins>
uint32_t decode_fl(Bins& dec, BinContexts ctxs, unsigned nbits) {
  uint32_t value = 0;
  for (unsigned i = 0; i < nbits; ++i) value |= static_cast<uint32_t>(decode_bin(dec, ctxs.at(i))) << i;
  return value;
}

template <class Bins>
uint32_t decode_unary(Bins& dec, BinContexts ctxs, uint32_t max_value) {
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

template <class Bins>
uint32_t decode_tu(Bins& dec, BinContexts ctxs, uint32_t cmax) {
  uint32_t value = 0;
  if (ctxs.count == 0) {
    while (value < cmax && dec.decode_bypass()) ++value;
    return value;
  }
  for (; value + 1 < ctxs.count; ++value)  // the bins with a context of their own
    if (value == cmax || !dec.decode_decision(ctxs.ctx[value])) return value;
  // The rest share the last context: on copies of it and of the engine where the bin decoder allows,
  // so that no store and load of them lies between one bin and the next (the I mesh's prefixes).
  ContextModel& last = ctxs.ctx[ctxs.count - 1];
  if constexpr (runs_on_copies<Bins>::value) {
    Bins engine = dec;
    ContextModel ctx = last;
    while (value < cmax && engine.decode_decision(ctx)) ++value;
    last = ctx;
    dec = engine;
  } else {
    while (value < cmax && dec.decode_decision(last)) ++value;
  }
  return value;
}

template <class Bins>
uint32_t decode_egk(Bins& dec, unsigned k) {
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

template <class Bins>
int64_t decode_uegk(Bins& dec, BinContexts prefix, const UegkParams& p) {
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

template <class Bins>
void decode_bitplanes(Bins& dec, BinContexts ctxs, uint32_t* values, size_t n, unsigned nplanes) {
  for (size_t i = 0; i < n; ++i) values[i] = 0;
  for (unsigned plane = nplanes; plane-- > 0 && dec.ok();) {  // stop early once the data ran out
    const unsigned bin_idx = nplanes - 1 - plane;
    for (size_t i = 0; i < n; ++i)
      values[i] |= static_cast<uint32_t>(decode_bin(dec, ctxs.at(bin_idx))) << plane;
  }
}

template <class Bins, class Report>
void decode_symbol_runs(Bins& dec, BinContexts symbol, BinContexts run, uint32_t* symbols, size_t n,
                        unsigned symbol_bits, uint32_t max_symbol, const Report& report) {
  size_t i = 0;
  for (int32_t pair = 0; i < n && dec.ok(); ++pair) {
    uint64_t mark = report.mark();
    const uint32_t s = decode_fl(dec, symbol, symbol_bits);
    report.element(SyntaxId::partition_symbol, pair, s, mark);
    mark = report.mark();
    const int64_t run_minus1 = decode_uegk(dec, run, kRunUegParams);
    report.element(SyntaxId::partition_run_minus1, pair, run_minus1, mark);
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

}  // namespace famc
