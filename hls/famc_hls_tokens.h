// The words carried by the FIFOs of the famc HLS decoder.
//
//   InByte    byte stream in (testbench -> parser): a data byte, or the end-of-stream marker
//   Token     the in-band command stream parser -> delta -> dequant_idct -> recon; each process acts on
//             the kinds it owns and forwards the others unchanged, so stream order (and with it the
//             order of errors) is kept along the whole chain
//   OutToken  decoder output (recon -> testbench): header echo, vertex order, triangles, positions,
//             and a final end word carrying the status
//
// The kinds and what each field of a kind holds are the rows of spec/tokens.def (famc::TokenKind,
// famc::OutKind); status codes, error ids and process ids are famc::StatusCode, famc::ErrorId and
// famc::ProcessId (spec/famc_spec.h). Field widths are the widest any kind needs (docs/hls.md lists
// the bits each link really uses).
#pragma once

#include <cstdint>
#include <ostream>

#include "famc_hls_limits.h"
#include "famc_hls_token_layout.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Widths of the status fields (StatusOut, the end words).
constexpr int kStatusCodeBits = 3, kErrorIdBits = 7, kProcessIdBits = 3;
static_assert(famc::kNumStatusCodes <= (1 << kStatusCodeBits), "status codes no longer fit their field");
static_assert(famc::kNumErrorIds <= (1 << kErrorIdBits), "error ids no longer fit their field");
static_assert(static_cast<int>(famc::ProcessId::testbench) < (1 << kProcessIdBits), "process ids no longer fit");

// The value a word field carries for a status code, error id, process id or word kind.
template <class E>
constexpr unsigned to_word(E e) {
  return static_cast<unsigned>(e);
}

// ---- byte stream in ------------------------------------------------------------------------------
struct InByte {
  uint_t<8> data;
  bool eos;  // end of stream (no data): sent once after the last byte
};

// ---- in-band command stream and decoder output: Token and OutToken (spec/tokens.def, FAMC_TOKEN_SLOT
// and FAMC_OUT_SLOT; famc_hls_token_layout.h) ---------------------------------------------------------
static_assert(token_bits::idx >= kFrameBits && out_bits::frame >= kFrameBits && out_bits::idx >= kFrameBits,
              "the words' index fields no longer hold a frame number");

// The status output of the decoder (also carried by the end word).
struct StatusOut {
  uint_t<kStatusCodeBits> code;    // famc::StatusCode
  uint_t<kErrorIdBits> error;      // famc::ErrorId
  uint_t<kProcessIdBits> process;  // famc::ProcessId: the process that found the error
};

static_assert(to_word(famc::TokenKind::end) < (1u << token_bits::kind) && to_word(famc::OutKind::end) < (1u << out_bits::kind),
              "word kinds no longer fit");

inline famc::TokenKind kind_of(const Token& t) { return static_cast<famc::TokenKind>(static_cast<unsigned>(t.kind)); }
inline famc::OutKind kind_of(const OutToken& t) { return static_cast<famc::OutKind>(static_cast<unsigned>(t.kind)); }

// ---- the fields of the words by their names in spec/tokens.def -----------------------------------
// Which field of a word holds what depends on its kind; spec/tokens.def names them per kind, and the
// model uses those names: token::<kind>::<name> and out::<kind>::<name> (famc_hls_token_fields.h,
// generated from spec/tokens.def) say which slot of the word holds the field; get() and set()
// (famc_hls_token_layout.h) read and write it, <kind>_token() and <kind>_word() (generated as well)
// build a word from its fields.

// A word of `kind` with the given fields; the fields a kind does not use are 0.
struct TokenValue {
  TokenField field;
  int64_t value;
};
struct OutValue {
  OutField field;
  uint64_t value;
};
template <class Word, class Value, int N>
inline Word make_word_of(unsigned kind, const Value (&values)[N]) {
  Word w;
  w.kind = kind;
  clear(w);
word_fields:
  for (int i = 0; i < N; ++i) {
#pragma HLS UNROLL
    set(w, values[i].field, values[i].value);
  }
  return w;
}
template <int N>
inline Token make_token(famc::TokenKind kind, const TokenValue (&values)[N]) {
  return make_word_of<Token>(to_word(kind), values);
}
template <int N>
inline OutToken make_word(famc::OutKind kind, const OutValue (&values)[N]) {
  return make_word_of<OutToken>(to_word(kind), values);
}

// sc_fifo needs a stream operator// sc_fifo needs a stream operator for its print(); also handy in traces.
std::ostream& operator<<(std::ostream& o, const InByte& t);
std::ostream& operator<<(std::ostream& o, const Token& t);
std::ostream& operator<<(std::ostream& o, const OutToken& t);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls

#include "famc_hls_token_fields.h"  // token::<kind>::<field>, <kind>_token(), <kind>_word()

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// An end token from `process`.
inline Token end_token(int64_t status, int64_t error, famc::ProcessId process) {
  return end_token(status, error, int64_t{to_word(process)});
}
// A process's own error: its status code is the error's (spec/errors.def).
inline Token end_token(famc::ErrorId error, famc::ProcessId process) {
  return end_token(to_word(famc::error_status(error)), to_word(error), process);
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
