// The parser's binarizations (docs/bitstream.md, "Binarizations"): the multi-bin syntax elements, one
// bin per iteration. FL (fixed length, LSB first, bypass bins or bins of one context) and UEGk (a
// truncated-unary prefix of up to uCoff regular bins, first bin on one context and the others on a
// second, then an Exp-Golomb suffix of order k in bypass bins, then for signed elements a bypass sign
// bin when the magnitude is not 0). The binarization of an element and its fixed parameters (FL length,
// k, uCoff) are those of its row in spec/syntax.def, picked by the element's famc::SyntaxId when the
// model is compiled.
//
// Also here: ParserDatapath, what the parser's syntax FSMs decode through.
#pragma once

#include "famc_hls_cabac_engine.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// The length of an FL index below x (x >= 1): ceil(log2(x)), the index_bits() of docs/bitstream.md.
inline unsigned index_bits(uint64_t x) {
  unsigned b = 0;
index_bits_loop:
  for (unsigned i = 0; i < 16; ++i) {
#pragma HLS UNROLL
    if ((uint64_t{1} << i) < x) b = i + 1;
  }
  return b;
}

class Binarizer {
 public:
  // FL element Id of `length` bins; bypass bins or bins of context ctx, as spec/syntax.def says.
  template <famc::SyntaxId Id>
  void start_fl(unsigned length, unsigned ctx = 0) {
    constexpr famc::Binarization kBinarization = famc::syntax_spec(Id).binarization;
    static_assert(kBinarization == famc::Binarization::fl_bypass || kBinarization == famc::Binarization::fl_ctx,
                  "not an FL element");
    kind = FL;
    fl_length = length;
    fl_index = 0;
    fl_value = 0;
    bypass = kBinarization == famc::Binarization::fl_bypass;
    ctx_first = ctx;
  }
  // FL element Id of the fixed length of spec/syntax.def.
  template <famc::SyntaxId Id>
  void start_fl() {
    static_assert(famc::syntax_spec(Id).bits > 0, "the element's length depends on the stream");
    start_fl<Id>(famc::syntax_spec(Id).bits);
  }
  // UEGk element Id of order k: its prefix bins on contexts ctx_first (the first bin) and ctx_rest.
  template <famc::SyntaxId Id>
  void start_uegk(unsigned k, unsigned ctx_first_bin, unsigned ctx_rest) {
    constexpr famc::Binarization kBinarization = famc::syntax_spec(Id).binarization;
    static_assert(kBinarization == famc::Binarization::uegk || kBinarization == famc::Binarization::suegk,
                  "not a UEGk element");
    kind = UEGK;
    order = k;
    ucoff = famc::syntax_spec(Id).ucoff;
    ctx_first = ctx_first_bin;
    ctx_other = ctx_rest;
    is_signed = kBinarization == famc::Binarization::suegk;
    phase = TU_PREFIX;
    prefix_ones = 0;
  }
  // UEGk element Id of the order of spec/syntax.def.
  template <famc::SyntaxId Id>
  void start_uegk(unsigned ctx_first_bin, unsigned ctx_rest) {
    start_uegk<Id>(famc::syntax_spec(Id).k, ctx_first_bin, ctx_rest);
  }

  // One bin of the element; false = stall. done() once the element is decoded (or an error stopped it).
  template <class In>
  bool step(In& in, CabacEngine& engine, ParserStatus& status) {
    complete = false;
    unsigned b = 0;
    if (kind == FL) {
      if (fl_index == fl_length) {  // FL(0): no bin
        decoded = 0;
        complete = true;
        return true;
      }
      if (bypass ? !engine.decode_bypass(in, status, b)
                 : !engine.decode_decision(in, status, static_cast<unsigned>(ctx_first), b))
        return false;
      fl_value = to_u64(fl_value) | (uint64_t{b} << static_cast<unsigned>(fl_index));
      fl_index = fl_index + 1;
      if (fl_index == fl_length) {
        decoded = static_cast<int64_t>(to_u64(fl_value));
        complete = true;
      }
      return true;
    }
    switch (static_cast<unsigned>(phase)) {
      case TU_PREFIX: {
        const unsigned ctx = prefix_ones == 0 ? static_cast<unsigned>(ctx_first) : static_cast<unsigned>(ctx_other);
        if (!engine.decode_decision(in, status, ctx, b)) return false;
        if (b) {
          prefix_ones = prefix_ones + 1;
          if (prefix_ones == ucoff) {
            phase = EG_PREFIX;
            suffix_order = order;
            suffix_base = 0;
          }
        } else {
          finish_magnitude(to_u64(prefix_ones), status);
        }
        break;
      }
      case EG_PREFIX: {
        if (!engine.decode_bypass(in, status, b)) return false;
        if (b) {
          suffix_base = to_u64(suffix_base) + (uint64_t{1} << static_cast<unsigned>(suffix_order));
          suffix_order = suffix_order + 1;
          if (suffix_order == 32) {
            status.fail(famc::ErrorId::eg_prefix);
            complete = true;
          }
        } else if (suffix_order == 0) {
          finish_magnitude(to_u64(ucoff) + to_u64(suffix_base), status);
        } else {
          phase = EG_SUFFIX;
          suffix_bits_left = suffix_order;
          suffix = 0;
        }
        break;
      }
      case EG_SUFFIX: {
        if (!engine.decode_bypass(in, status, b)) return false;
        suffix = (to_u64(suffix) << 1) | b;
        suffix_bits_left = suffix_bits_left - 1;
        if (suffix_bits_left == 0) finish_magnitude(to_u64(ucoff) + to_u64(suffix_base) + to_u64(suffix), status);
        break;
      }
      default: {  // SIGN
        if (!engine.decode_bypass(in, status, b)) return false;
        const int64_t m = static_cast<int64_t>(to_u64(magnitude));
        decoded = b ? -m : m;
        complete = true;
        break;
      }
    }
    return true;
  }
  bool done() const { return complete; }
  int64_t value() const { return static_cast<int64_t>(decoded); }

 private:
  enum Kind : uint8_t { FL = 0, UEGK = 1 };
  enum Phase : uint8_t { TU_PREFIX = 0, EG_PREFIX = 1, EG_SUFFIX = 2, SIGN = 3 };

  void finish_magnitude(uint64_t m, ParserStatus& status) {
    if (m >= (uint64_t{1} << 31)) {
      status.fail(famc::ErrorId::ueg_magnitude);
      complete = true;
      return;
    }
    magnitude = m;
    if (is_signed && m != 0) {
      phase = SIGN;
    } else {
      decoded = static_cast<int64_t>(m);
      complete = true;
    }
  }

  uint_t<1> kind;
  bool bypass;                      // FL: bypass bins (else bins of ctx_first)
  uint_t<9> ctx_first, ctx_other;   // FL: the context; UEGk: of the first prefix bin, of the others
  uint_t<5> fl_length, fl_index;
  uint_t<24> fl_value;
  uint_t<2> phase;                  // UEGk
  uint_t<5> ucoff, prefix_ones;     // uCoff; prefix bins equal to 1 so far
  uint_t<4> order;                  // k
  uint_t<6> suffix_order, suffix_bits_left;  // the Exp-Golomb suffix: its order so far; bins still to come
  bool is_signed;
  uint_t<32> suffix_base;           // sum of 2^j over the suffix's prefix ones
  uint_t<31> suffix, magnitude;
  bool complete;
  int_t<32> decoded;                // the element's value once complete
};

// What one iteration of a syntax FSM of the parser did.
enum class Step : uint8_t {
  stall,  // waited for a byte; nothing changed
  busy,   // did its work, the FSM goes on
  done,   // did its work, the FSM has finished its part of the syntax
};

// What the parser's syntax FSMs (famc_hls_stream_header.h ... famc_hls_dct_row.h) decode through: the
// engine and its input, the binarizer, the first error of the stream, and the word produced in the
// current iteration (at most one; the parser loads it into its output register).
struct ParserDatapath {
  CabacEngine engine;
  Binarizer element;
  ParserStatus status;
  Token word;
  bool word_produced;

  void reset() {
    engine.reset();
    status.reset();
    word_produced = false;
  }
  bool ok() const { return status.ok(); }
  void fail(famc::ErrorId e) { status.fail(e); }
  void emit(const Token& t) {
    word = t;
    word_produced = true;
  }
  template <class In>
  bool decision(In& in, unsigned ctx, unsigned& bin) {
    return engine.decode_decision(in, status, ctx, bin);
  }
  template <class In>
  bool bypass(In& in, unsigned& bin) {
    return engine.decode_bypass(in, status, bin);
  }
  template <class In>
  bool terminate(In& in, unsigned& bin) {
    return engine.decode_terminate(in, status, bin);
  }
  // One bin of the element the binarizer holds; false = stall.
  template <class In>
  bool element_step(In& in) {
    return element.step(in, engine, status);
  }
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
