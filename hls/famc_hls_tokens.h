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

// The status output of the decoder (also carried by the OUT_END word).
struct StatusOut {
  uint_t<kStatusCodeBits> code;    // famc::StatusCode
  uint_t<kErrorIdBits> error;      // famc::ErrorId
  uint_t<kProcessIdBits> process;  // famc::ProcessId: the process that found the error
};

inline famc::TokenKind kind_of(const Token& t) { return static_cast<famc::TokenKind>(static_cast<unsigned>(t.kind)); }
inline famc::OutKind kind_of(const OutToken& t) { return static_cast<famc::OutKind>(static_cast<unsigned>(t.kind)); }

// sc_fifo needs a stream operator for its print(); also handy in traces.
std::ostream& operator<<(std::ostream& o, const InByte& t);
std::ostream& operator<<(std::ostream& o, const Token& t);
std::ostream& operator<<(std::ostream& o, const OutToken& t);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
