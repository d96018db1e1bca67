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
#include <string_view>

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
// model uses those names: token::<kind>::<name> and out::<kind>::<name> are looked up by name in the
// row of <kind> when the model is compiled (a name the row does not have does not compile); get() and
// set() read and write the field, <kind>_token() and <kind>_word() build a word from its fields.
enum class TokenSlot : uint8_t { a, idx, v0, v1, v2, v3 };
enum class OutSlot : uint8_t { frame, idx, v0, v1, v2 };
struct TokenField {
  TokenSlot slot;
};
struct OutField {
  OutSlot slot;
};

namespace spec_tokens {
struct Row {
  unsigned value;
  std::string_view field[6];  // "-": unused
};
inline constexpr Row kTokenRows[] = {
#define FAMC_TOKEN(kind, value, a, idx, v0, v1, v2, v3) {value, {#a, #idx, #v0, #v1, #v2, #v3}},
#include "spec/tokens.def"
#undef FAMC_TOKEN
};
inline constexpr Row kOutRows[] = {
#define FAMC_OUT(kind, value, frame, idx, v0, v1, v2) {value, {#frame, #idx, #v0, #v1, #v2, "-"}},
#include "spec/tokens.def"
#undef FAMC_OUT
};
// Never defined: a lookup that fails calls it, which is not a constant expression, so the constexpr
// field constant below it does not compile.
unsigned field_not_in_spec_tokens_def();
constexpr unsigned slot_of(const Row& row, unsigned value, std::string_view name) {
  return row.value != value      ? field_not_in_spec_tokens_def()  // the rows are in value order
         : row.field[0] == name ? 0
         : row.field[1] == name ? 1
         : row.field[2] == name ? 2
         : row.field[3] == name ? 3
         : row.field[4] == name ? 4
         : row.field[5] == name ? 5
                                : field_not_in_spec_tokens_def();
}
}  // namespace spec_tokens

constexpr TokenField token_field(famc::TokenKind kind, std::string_view name) {
  return {static_cast<TokenSlot>(spec_tokens::slot_of(spec_tokens::kTokenRows[to_word(kind)], to_word(kind), name))};
}
constexpr OutField out_field(famc::OutKind kind, std::string_view name) {
  return {static_cast<OutSlot>(spec_tokens::slot_of(spec_tokens::kOutRows[to_word(kind)], to_word(kind), name))};
}

#define FAMC_HLS_TOKEN_FIELD(kind, name) inline constexpr TokenField name = token_field(famc::TokenKind::kind, #name)
#define FAMC_HLS_OUT_FIELD(kind, name) inline constexpr OutField name = out_field(famc::OutKind::kind, #name)
namespace token {
namespace stream_hdr {
FAMC_HLS_TOKEN_FIELD(stream_hdr, grid_bits);
FAMC_HLS_TOKEN_FIELD(stream_hdr, num_vertices);
FAMC_HLS_TOKEN_FIELD(stream_hdr, weight_bits);
FAMC_HLS_TOKEN_FIELD(stream_hdr, f_shift);
FAMC_HLS_TOKEN_FIELD(stream_hdr, num_p_frames);
FAMC_HLS_TOKEN_FIELD(stream_hdr, num_triangles);
}  // namespace stream_hdr
namespace order {
FAMC_HLS_TOKEN_FIELD(order, vertex_order_present);
}
namespace perm {
FAMC_HLS_TOKEN_FIELD(perm, coded_index);
FAMC_HLS_TOKEN_FIELD(perm, coded_to_original);
}  // namespace perm
namespace x0 {
FAMC_HLS_TOKEN_FIELD(x0, coded_index);
FAMC_HLS_TOKEN_FIELD(x0, x);
FAMC_HLS_TOKEN_FIELD(x0, y);
FAMC_HLS_TOKEN_FIELD(x0, z);
}  // namespace x0
namespace tri {
FAMC_HLS_TOKEN_FIELD(tri, triangle);
FAMC_HLS_TOKEN_FIELD(tri, corner0);
FAMC_HLS_TOKEN_FIELD(tri, corner1);
FAMC_HLS_TOKEN_FIELD(tri, corner2);
}  // namespace tri
namespace skin_k {
FAMC_HLS_TOKEN_FIELD(skin_k, num_clusters);
}
namespace centre {
FAMC_HLS_TOKEN_FIELD(centre, cluster);
FAMC_HLS_TOKEN_FIELD(centre, x);
FAMC_HLS_TOKEN_FIELD(centre, y);
FAMC_HLS_TOKEN_FIELD(centre, z);
}  // namespace centre
namespace nb_count {
FAMC_HLS_TOKEN_FIELD(nb_count, cluster);
FAMC_HLS_TOKEN_FIELD(nb_count, num_neighbours);
}  // namespace nb_count
namespace nb {
FAMC_HLS_TOKEN_FIELD(nb, neighbour_slot);
FAMC_HLS_TOKEN_FIELD(nb, cluster);
FAMC_HLS_TOKEN_FIELD(nb, neighbour);
}  // namespace nb
namespace weight {
FAMC_HLS_TOKEN_FIELD(weight, neighbour_weight);
}
namespace vtx_skin {
FAMC_HLS_TOKEN_FIELD(vtx_skin, cluster);
FAMC_HLS_TOKEN_FIELD(vtx_skin, vertex);
FAMC_HLS_TOKEN_FIELD(vtx_skin, eta);
FAMC_HLS_TOKEN_FIELD(vtx_skin, own_weight);
}  // namespace vtx_skin
namespace seg_hdr {
FAMC_HLS_TOKEN_FIELD(seg_hdr, log2_dct_length);
FAMC_HLS_TOKEN_FIELD(seg_hdr, first_frame);
FAMC_HLS_TOKEN_FIELD(seg_hdr, num_frames);
FAMC_HLS_TOKEN_FIELD(seg_hdr, step_d);
FAMC_HLS_TOKEN_FIELD(seg_hdr, step_b);
FAMC_HLS_TOKEN_FIELD(seg_hdr, step_residual);
}  // namespace seg_hdr
namespace row {
FAMC_HLS_TOKEN_FIELD(row, array);
FAMC_HLS_TOKEN_FIELD(row, p);
FAMC_HLS_TOKEN_FIELD(row, f);
FAMC_HLS_TOKEN_FIELD(row, num_coeffs);
}  // namespace row
namespace coef {
FAMC_HLS_TOKEN_FIELD(coef, coeff_index);
FAMC_HLS_TOKEN_FIELD(coef, residual);
}  // namespace coef
namespace lrow {
FAMC_HLS_TOKEN_FIELD(lrow, array);
FAMC_HLS_TOKEN_FIELD(lrow, row);
}  // namespace lrow
namespace level {
FAMC_HLS_TOKEN_FIELD(level, coeff_index);
FAMC_HLS_TOKEN_FIELD(level, level);
}  // namespace level
namespace msample {
FAMC_HLS_TOKEN_FIELD(msample, param);
FAMC_HLS_TOKEN_FIELD(msample, cluster);
FAMC_HLS_TOKEN_FIELD(msample, frame);
FAMC_HLS_TOKEN_FIELD(msample, value);
}  // namespace msample
namespace rsample {
FAMC_HLS_TOKEN_FIELD(rsample, axis);
FAMC_HLS_TOKEN_FIELD(rsample, vertex);
FAMC_HLS_TOKEN_FIELD(rsample, frame);
FAMC_HLS_TOKEN_FIELD(rsample, value);
}  // namespace rsample
namespace end {
FAMC_HLS_TOKEN_FIELD(end, status);
FAMC_HLS_TOKEN_FIELD(end, error);
FAMC_HLS_TOKEN_FIELD(end, process);
}  // namespace end
}  // namespace token
namespace out {
namespace hdr {
FAMC_HLS_OUT_FIELD(hdr, num_p_frames);
FAMC_HLS_OUT_FIELD(hdr, num_vertices);
FAMC_HLS_OUT_FIELD(hdr, num_triangles);
FAMC_HLS_OUT_FIELD(hdr, grid_bits);
}  // namespace hdr
namespace order {
FAMC_HLS_OUT_FIELD(order, vertex_order_present);
}
namespace perm {
FAMC_HLS_OUT_FIELD(perm, coded_index);
FAMC_HLS_OUT_FIELD(perm, coded_to_original);
}  // namespace perm
namespace tri {
FAMC_HLS_OUT_FIELD(tri, triangle);
FAMC_HLS_OUT_FIELD(tri, corner0);
FAMC_HLS_OUT_FIELD(tri, corner1);
FAMC_HLS_OUT_FIELD(tri, corner2);
}  // namespace tri
namespace pos {
FAMC_HLS_OUT_FIELD(pos, frame);
FAMC_HLS_OUT_FIELD(pos, coded_index);
FAMC_HLS_OUT_FIELD(pos, x);
FAMC_HLS_OUT_FIELD(pos, y);
FAMC_HLS_OUT_FIELD(pos, z);
}  // namespace pos
namespace end {
FAMC_HLS_OUT_FIELD(end, status);
FAMC_HLS_OUT_FIELD(end, error);
FAMC_HLS_OUT_FIELD(end, process);
}  // namespace end
}  // namespace out
#undef FAMC_HLS_TOKEN_FIELD
#undef FAMC_HLS_OUT_FIELD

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

// ---- one constructor per kind, the fields in the order of spec/tokens.def -------------------------
inline Token stream_hdr_token(int64_t grid_bits, int64_t num_vertices, int64_t weight_bits, int64_t f_shift,
                              int64_t num_p_frames, int64_t num_triangles) {
  return make_token(famc::TokenKind::stream_hdr,
                    {{token::stream_hdr::grid_bits, grid_bits}, {token::stream_hdr::num_vertices, num_vertices},
                     {token::stream_hdr::weight_bits, weight_bits}, {token::stream_hdr::f_shift, f_shift},
                     {token::stream_hdr::num_p_frames, num_p_frames},
                     {token::stream_hdr::num_triangles, num_triangles}});
}
inline Token order_token(int64_t vertex_order_present) {
  return make_token(famc::TokenKind::order, {{token::order::vertex_order_present, vertex_order_present}});
}
inline Token perm_token(int64_t coded_index, int64_t coded_to_original) {
  return make_token(famc::TokenKind::perm,
                    {{token::perm::coded_index, coded_index}, {token::perm::coded_to_original, coded_to_original}});
}
inline Token x0_token(int64_t coded_index, int64_t x, int64_t y, int64_t z) {
  return make_token(famc::TokenKind::x0,
                    {{token::x0::coded_index, coded_index}, {token::x0::x, x}, {token::x0::y, y}, {token::x0::z, z}});
}
inline Token tri_token(int64_t triangle, int64_t corner0, int64_t corner1, int64_t corner2) {
  return make_token(famc::TokenKind::tri,
                    {{token::tri::triangle, triangle}, {token::tri::corner0, corner0}, {token::tri::corner1, corner1},
                     {token::tri::corner2, corner2}});
}
inline Token skin_k_token(int64_t num_clusters) {
  return make_token(famc::TokenKind::skin_k, {{token::skin_k::num_clusters, num_clusters}});
}
inline Token centre_token(int64_t cluster, int64_t x, int64_t y, int64_t z) {
  return make_token(famc::TokenKind::centre,
                    {{token::centre::cluster, cluster}, {token::centre::x, x}, {token::centre::y, y},
                     {token::centre::z, z}});
}
inline Token nb_count_token(int64_t cluster, int64_t num_neighbours) {
  return make_token(famc::TokenKind::nb_count,
                    {{token::nb_count::cluster, cluster}, {token::nb_count::num_neighbours, num_neighbours}});
}
inline Token nb_token(int64_t neighbour_slot, int64_t cluster, int64_t neighbour) {
  return make_token(famc::TokenKind::nb,
                    {{token::nb::neighbour_slot, neighbour_slot}, {token::nb::cluster, cluster},
                     {token::nb::neighbour, neighbour}});
}
inline Token weight_token(int64_t neighbour_weight) {
  return make_token(famc::TokenKind::weight, {{token::weight::neighbour_weight, neighbour_weight}});
}
inline Token vtx_skin_token(int64_t cluster, int64_t vertex, int64_t eta, int64_t own_weight) {
  return make_token(famc::TokenKind::vtx_skin,
                    {{token::vtx_skin::cluster, cluster}, {token::vtx_skin::vertex, vertex},
                     {token::vtx_skin::eta, eta}, {token::vtx_skin::own_weight, own_weight}});
}
inline Token seg_hdr_token(int64_t log2_dct_length, int64_t first_frame, int64_t num_frames, int64_t step_d,
                           int64_t step_b, int64_t step_residual) {
  return make_token(famc::TokenKind::seg_hdr,
                    {{token::seg_hdr::log2_dct_length, log2_dct_length}, {token::seg_hdr::first_frame, first_frame},
                     {token::seg_hdr::num_frames, num_frames}, {token::seg_hdr::step_d, step_d},
                     {token::seg_hdr::step_b, step_b}, {token::seg_hdr::step_residual, step_residual}});
}
inline Token row_token(int64_t array, int64_t p, int64_t f, int64_t num_coeffs) {
  return make_token(famc::TokenKind::row,
                    {{token::row::array, array}, {token::row::p, p}, {token::row::f, f},
                     {token::row::num_coeffs, num_coeffs}});
}
inline Token coef_token(int64_t coeff_index, int64_t residual) {
  return make_token(famc::TokenKind::coef,
                    {{token::coef::coeff_index, coeff_index}, {token::coef::residual, residual}});
}
inline Token lrow_token(int64_t array, int64_t row) {
  return make_token(famc::TokenKind::lrow, {{token::lrow::array, array}, {token::lrow::row, row}});
}
inline Token level_token(int64_t coeff_index, int64_t level) {
  return make_token(famc::TokenKind::level, {{token::level::coeff_index, coeff_index}, {token::level::level, level}});
}
inline Token msample_token(int64_t param, int64_t cluster, int64_t frame, int64_t value) {
  return make_token(famc::TokenKind::msample,
                    {{token::msample::param, param}, {token::msample::cluster, cluster},
                     {token::msample::frame, frame}, {token::msample::value, value}});
}
inline Token rsample_token(int64_t axis, int64_t vertex, int64_t frame, int64_t value) {
  return make_token(famc::TokenKind::rsample,
                    {{token::rsample::axis, axis}, {token::rsample::vertex, vertex}, {token::rsample::frame, frame},
                     {token::rsample::value, value}});
}
inline Token end_token(int64_t status, int64_t error, famc::ProcessId process) {
  return make_token(famc::TokenKind::end,
                    {{token::end::status, status}, {token::end::error, error},
                     {token::end::process, to_word(process)}});
}
// A process's own error: its status code is the error's (spec/errors.def).
inline Token end_token(famc::ErrorId error, famc::ProcessId process) {
  return end_token(to_word(famc::error_status(error)), to_word(error), process);
}
inline OutToken hdr_word(uint64_t num_p_frames, uint64_t num_vertices, uint64_t num_triangles, uint64_t grid_bits) {
  return make_word(famc::OutKind::hdr,
                   {{out::hdr::num_p_frames, num_p_frames}, {out::hdr::num_vertices, num_vertices},
                    {out::hdr::num_triangles, num_triangles}, {out::hdr::grid_bits, grid_bits}});
}
inline OutToken order_word(uint64_t vertex_order_present) {
  return make_word(famc::OutKind::order, {{out::order::vertex_order_present, vertex_order_present}});
}
inline OutToken perm_word(uint64_t coded_index, uint64_t coded_to_original) {
  return make_word(famc::OutKind::perm,
                   {{out::perm::coded_index, coded_index}, {out::perm::coded_to_original, coded_to_original}});
}
inline OutToken tri_word(uint64_t triangle, uint64_t corner0, uint64_t corner1, uint64_t corner2) {
  return make_word(famc::OutKind::tri,
                   {{out::tri::triangle, triangle}, {out::tri::corner0, corner0}, {out::tri::corner1, corner1},
                    {out::tri::corner2, corner2}});
}
inline OutToken pos_word(uint64_t frame, uint64_t coded_index, uint64_t x, uint64_t y, uint64_t z) {
  return make_word(famc::OutKind::pos,
                   {{out::pos::frame, frame}, {out::pos::coded_index, coded_index}, {out::pos::x, x}, {out::pos::y, y},
                    {out::pos::z, z}});
}
inline OutToken end_word(uint64_t status, uint64_t error, uint64_t process) {
  return make_word(famc::OutKind::end,
                   {{out::end::status, status}, {out::end::error, error}, {out::end::process, process}});
}

// sc_fifo needs a stream operator for its print(); also handy in traces.
std::ostream& operator<<(std::ostream& o, const InByte& t);
std::ostream& operator<<(std::ostream& o, const Token& t);
std::ostream& operator<<(std::ostream& o, const OutToken& t);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
