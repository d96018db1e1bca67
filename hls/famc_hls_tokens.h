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

// ---- in-band command stream (spec/tokens.def, FAMC_TOKEN) ---------------------------------------
struct Token {
  uint_t<5> kind;  // famc::TokenKind
  uint_t<8> a;
  uint_t<kFrameBits> idx;
  int_t<32> v0, v1, v2, v3;
};

// ---- decoder output (spec/tokens.def, FAMC_OUT) ----------------------------------------------------
struct OutToken {
  uint_t<3> kind;  // famc::OutKind
  uint_t<kFrameBits> frame;
  uint_t<kFrameBits> idx;
  uint_t<kFrameBits> v0, v1, v2;
};

// The status output of the decoder (also carried by the end word).
struct StatusOut {
  uint_t<kStatusCodeBits> code;    // famc::StatusCode
  uint_t<kErrorIdBits> error;      // famc::ErrorId
  uint_t<kProcessIdBits> process;  // famc::ProcessId: the process that found the error
};

static_assert(to_word(famc::TokenKind::end) < 32 && to_word(famc::OutKind::end) < 8, "word kinds no longer fit");

inline famc::TokenKind kind_of(const Token& t) { return static_cast<famc::TokenKind>(static_cast<unsigned>(t.kind)); }
inline famc::OutKind kind_of(const OutToken& t) { return static_cast<famc::OutKind>(static_cast<unsigned>(t.kind)); }

// ---- the fields of the words by their names in spec/tokens.def -----------------------------------
// Which field of a word holds what depends on its kind; spec/tokens.def names them per kind, and the
// model uses those names: token::<kind>::<name> and out::<kind>::<name> (famc_hls_token_fields.h,
// generated from spec/tokens.def) say which slot of the word holds the field; get() and set() read
// and write it, <kind>_token() and <kind>_word() (generated as well) build a word from its fields.
enum class TokenSlot : uint8_t { a, idx, v0, v1, v2, v3 };
enum class OutSlot : uint8_t { frame, idx, v0, v1, v2 };
struct TokenField {
  TokenSlot slot;
};
struct OutField {
  OutSlot slot;
};

inline int64_t get(const Token& t, TokenField f) {
  switch (f.slot) {
    case TokenSlot::a: return to_i64(t.a);
    case TokenSlot::idx: return to_i64(t.idx);
    case TokenSlot::v0: return to_i64(t.v0);
    case TokenSlot::v1: return to_i64(t.v1);
    case TokenSlot::v2: return to_i64(t.v2);
    default: return to_i64(t.v3);
  }
}
inline void set(Token& t, TokenField f, int64_t v) {
  switch (f.slot) {
    case TokenSlot::a: t.a = v; break;
    case TokenSlot::idx: t.idx = v; break;
    case TokenSlot::v0: t.v0 = v; break;
    case TokenSlot::v1: t.v1 = v; break;
    case TokenSlot::v2: t.v2 = v; break;
    default: t.v3 = v; break;
  }
}
inline uint64_t get(const OutToken& t, OutField f) {
  switch (f.slot) {
    case OutSlot::frame: return to_u64(t.frame);
    case OutSlot::idx: return to_u64(t.idx);
    case OutSlot::v0: return to_u64(t.v0);
    case OutSlot::v1: return to_u64(t.v1);
    default: return to_u64(t.v2);
  }
}
inline void set(OutToken& t, OutField f, uint64_t v) {
  switch (f.slot) {
    case OutSlot::frame: t.frame = v; break;
    case OutSlot::idx: t.idx = v; break;
    case OutSlot::v0: t.v0 = v; break;
    case OutSlot::v1: t.v1 = v; break;
    default: t.v2 = v; break;
  }
}

// A word of `kind` with the given fields; the fields a kind does not use are 0.
struct TokenValue {
  TokenField field;
  int64_t value;
};
struct OutValue {
  OutField field;
  uint64_t value;
};
inline void clear(Token& t) {
  t.a = 0;
  t.idx = 0;
  t.v0 = 0;
  t.v1 = 0;
  t.v2 = 0;
  t.v3 = 0;
}
inline void clear(OutToken& t) {
  t.frame = 0;
  t.idx = 0;
  t.v0 = 0;
  t.v1 = 0;
  t.v2 = 0;
}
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
