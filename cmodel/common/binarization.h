// Binarizations of famc (names after ITU-T H.264 clause 9.3.2 and Marpe et al., "CABAC for FAMC"):
// fixed-length (FL), unary (U), truncated unary (TU), k-th order Exp-Golomb (EGk), concatenated
// unary / k-th order Exp-Golomb (UEGk), bit planes MSB to LSB, and (symbol, run) pairs.
//
// Each comes as encode (into a BinEncoder: the real writer or the rate estimator), decode (from a
// CabacDecoder) and cost (Q15 bits under a copy of the contexts: the contexts are not changed).
// Bin strings are listed in docs/cabac.md.
//
// Context selection: a BinContexts names `count` contexts; bin i of the string uses
// ctx[min(i, count - 1)], and count == 0 means every bin is a bypass bin.
//
// Decoders never loop unboundedly: every decode has a stated maximum; a bin string beyond it
// records StatusCode::corrupt in the decoder and returns a value within range.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/cabac_decoder.h"
#include "common/cabac_encoder.h"

namespace famc {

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
uint32_t decode_fl(CabacDecoder& dec, BinContexts ctxs, unsigned nbits);
uint64_t cost_fl(BinContexts ctxs, uint32_t value, unsigned nbits);

// --- U: value ones then a zero (clause 9.3.2.2). ---------------------------------------------------
// decode_unary fails (corrupt) after more than max_value ones.
void encode_unary(BinEncoder& enc, BinContexts ctxs, uint32_t value);
uint32_t decode_unary(CabacDecoder& dec, BinContexts ctxs, uint32_t max_value);
uint64_t cost_unary(BinContexts ctxs, uint32_t value);

// --- TU with cMax: unary, without the terminating zero when value == cMax. Precondition: value <= cMax.
void encode_tu(BinEncoder& enc, BinContexts ctxs, uint32_t value, uint32_t cmax);
uint32_t decode_tu(CabacDecoder& dec, BinContexts ctxs, uint32_t cmax);
uint64_t cost_tu(BinContexts ctxs, uint32_t value, uint32_t cmax);

// --- EGk (clause 9.3.2.3 suffix), all bins bypass. ---------------------------------------------------
// Preconditions: k <= 31; value + 2^k (value's EGk code) fits in 32 bits, i.e. value <= 2^32 - 2^k - 1.
// decode_egk fails (corrupt) when the prefix would exceed 32 bits.
void encode_egk(BinEncoder& enc, uint32_t value, unsigned k);
uint32_t decode_egk(CabacDecoder& dec, unsigned k);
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
int64_t decode_uegk(CabacDecoder& dec, BinContexts prefix, const UegkParams& p);
uint64_t cost_uegk(BinContexts prefix, const UegkParams& p, int64_t value);

// --- Bit planes: n values of nplanes bits, plane by plane from the MSB (plane nplanes-1) to the LSB,
// values in order within a plane. Preconditions: nplanes <= 32, every value < 2^nplanes.
void encode_bitplanes(BinEncoder& enc, BinContexts ctxs, const uint32_t* values, size_t n,
                      unsigned nplanes);
void decode_bitplanes(CabacDecoder& dec, BinContexts ctxs, uint32_t* values, size_t n,
                      unsigned nplanes);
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
void decode_symbol_runs(CabacDecoder& dec, BinContexts symbol, BinContexts run, uint32_t* symbols,
                        size_t n, unsigned symbol_bits, uint32_t max_symbol);
uint64_t cost_symbol_runs(BinContexts symbol, BinContexts run, const uint32_t* symbols, size_t n,
                          unsigned symbol_bits);

}  // namespace famc
