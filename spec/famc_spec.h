// The tables of spec/*.def as C++: status codes, error ids, syntax elements with their binarization
// parameters, context sets and the index of every context, processes, stages and the link words of
// the hardware decoders. Included by the C model, the HLS model and the tools, so that none of them
// holds a copy of a number of the specification; the RTL's package rtl_sim/famc_spec_pkg.sv is
// generated from the same files (spec/README.md).
//
// Numbers only: this header is part of the synthesizable HLS model and of the fixed-point decoder.
// Names and messages are in spec/famc_spec_text.h.
#pragma once

#include <cstdint>

namespace famc {

// ---- bitstream versions (docs/bitstream.md, "Version 2") -------------------------------------------
// Every tier decodes kBitstreamVersion; the C model also decodes and writes the versions up to
// kBitstreamVersionMax, which the hardware tiers (the HLS model, the RTL, famc cycles) refuse.
constexpr uint8_t kBitstreamVersion = 1;
constexpr uint8_t kBitstreamVersionMax = 2;

// ---- status codes and errors (status_codes.def, errors.def) --------------------------------------
enum class StatusCode : uint8_t {
#define FAMC_STATUS(name, value, meaning) name = value,
#include "spec/status_codes.def"
#undef FAMC_STATUS
};
constexpr int kNumStatusCodes = 0
#define FAMC_STATUS(name, value, meaning) +1
#include "spec/status_codes.def"
#undef FAMC_STATUS
    ;

enum class ErrorId : uint8_t {
#define FAMC_ERROR(name, status, tiers, message) name,
#include "spec/errors.def"
#undef FAMC_ERROR
};
constexpr int kNumErrorIds = 0
#define FAMC_ERROR(name, status, tiers, message) +1
#include "spec/errors.def"
#undef FAMC_ERROR
    ;

// Which decoders report an error (errors.def, "tiers").
enum class ErrorTiers : uint8_t { all, cmodel, hw, tb, tool };

struct ErrorSpec {
  StatusCode status;
  ErrorTiers tiers;
};
inline constexpr ErrorSpec kErrorSpecs[kNumErrorIds] = {
#define FAMC_ERROR(name, status, tiers, message) {StatusCode::status, ErrorTiers::tiers},
#include "spec/errors.def"
#undef FAMC_ERROR
};
constexpr StatusCode error_status(ErrorId e) { return kErrorSpecs[static_cast<int>(e)].status; }

// ---- syntax elements (syntax.def) ----------------------------------------------------------------
enum class SyntaxId : uint8_t {
#define FAMC_SYNTAX(id, name, section, binarization, bits, k, ucoff, ctx, descriptor) name = id,
#include "spec/syntax.def"
#undef FAMC_SYNTAX
};
constexpr int kNumSyntaxIds = 1 + static_cast<int>(SyntaxId::order_delta);  // the largest id (syntax.def)

enum class SyntaxSection : uint8_t { header, imesh, skinning, segment, any };
enum class Binarization : uint8_t { raw, bypass, decision, terminate, fl_bypass, fl_ctx, uegk, suegk, bitplanes, tu, adaptive_class };

struct SyntaxSpec {
  bool defined = false;  // false for the unused ids between the groups
  SyntaxSection section = SyntaxSection::any;
  Binarization binarization = Binarization::raw;
  uint8_t bits = 0;   // FL length when fixed, raw field width; 0 when it depends on the stream
  uint8_t k = 0;      // UEGk order
  uint8_t ucoff = 0;  // UEGk prefix length
};

namespace detail {
struct SyntaxTable {
  SyntaxSpec entry[kNumSyntaxIds];
  constexpr SyntaxTable() : entry() {
#define FAMC_SYNTAX(id, name, section, binarization, bits, k, ucoff, ctx, descriptor) \
  entry[id] = {true, SyntaxSection::section, Binarization::binarization, bits, k, ucoff};
#include "spec/syntax.def"
#undef FAMC_SYNTAX
  }
};
inline constexpr SyntaxTable kSyntaxTable{};
}  // namespace detail

constexpr const SyntaxSpec& syntax_spec(SyntaxId id) { return detail::kSyntaxTable.entry[static_cast<int>(id)]; }

// ---- contexts (contexts.def) ---------------------------------------------------------------------
enum class ContextSetId : uint8_t {
#define FAMC_CTX_SET(set, display, layout, base, count, section) set,
#include "spec/contexts.def"
#undef FAMC_CTX_SET
};
struct ContextSetSpec {
  uint16_t global_base;  // the set's first context in the global numbering
  uint16_t count;
};
inline constexpr ContextSetSpec kContextSets[] = {
#define FAMC_CTX_SET(set, display, layout, base, count, section) {base, count},
#include "spec/contexts.def"
#undef FAMC_CTX_SET
};
constexpr int kNumContextSets = sizeof(kContextSets) / sizeof(kContextSets[0]);
constexpr int context_base(ContextSetId s) { return kContextSets[static_cast<int>(s)].global_base; }
constexpr int context_count(ContextSetId s) { return kContextSets[static_cast<int>(s)].count; }

// The contexts of a layout: ctx::<layout>_<name>.index is the entry's index within its set,
// .at(r, c) the index of entry [r][c]; ctx::<layout>_count the set's size.
namespace ctx {
struct Entry {
  uint16_t index, rows, cols;
  constexpr uint16_t at(unsigned r, unsigned c) const { return static_cast<uint16_t>(index + r * cols + c); }
  constexpr uint16_t at(unsigned c) const { return static_cast<uint16_t>(index + c); }
};
#define FAMC_CTX(layout, name, index, rows, cols, used_by) inline constexpr Entry layout##_##name{index, rows, cols};
#include "spec/contexts.def"
#undef FAMC_CTX
#define FAMC_CTX_SET(set, display, layout, base, count, section) inline constexpr uint16_t set##_count = count;
#include "spec/contexts.def"
#undef FAMC_CTX_SET
}  // namespace ctx

// ---- processes and stages (stages.def) -----------------------------------------------------------
enum class ProcessId : uint8_t {
#define FAMC_PROCESS(id, name, hls_class, rtl_module) name = id,
#include "spec/stages.def"
#undef FAMC_PROCESS
};
enum class StageId : uint8_t {
#define FAMC_STAGE(name, process, spec_section, cmodel, hls_file, rtl_module, dump) name,
#include "spec/stages.def"
#undef FAMC_STAGE
};

// ---- link words of the hardware decoders (tokens.def) --------------------------------------------
enum class TokenKind : uint8_t {
#define FAMC_TOKEN(kind, value, a, idx, v0, v1, v2, v3) kind = value,
#include "spec/tokens.def"
#undef FAMC_TOKEN
};
enum class OutKind : uint8_t {
#define FAMC_OUT(kind, value, frame, idx, v0, v1, v2) kind = value,
#include "spec/tokens.def"
#undef FAMC_OUT
};

// ---- the hardware parser's states (parser_states.def) --------------------------------------------
enum class ParserState : uint8_t {
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) name,
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
};
constexpr int kNumParserStates = 0
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) +1
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
    ;
struct ParserStateSpec {
  StageId owner;   // the stage whose module acts in the state
  bool multi_bin;  // it decodes a multi-bin element (the binarizer runs its bins)
  bool hls;        // the HLS model's FSM of the owner has it
};
inline constexpr ParserStateSpec kParserStates[kNumParserStates] = {
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) {StageId::owner, multi_bin != 0, hls != 0},
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
};
constexpr const ParserStateSpec& parser_state_spec(ParserState s) { return kParserStates[static_cast<int>(s)]; }

namespace detail {
// The state of each syntax element (kNoParserState: none, not decoded by the hardware).
inline constexpr uint8_t kNoParserState = 0xff;
struct ElementStates {
  uint8_t state[kNumSyntaxIds];
  constexpr ElementStates() : state() {
    for (int i = 0; i < kNumSyntaxIds; ++i) state[i] = kNoParserState;
#define FAMC_STATE_ELEMENT(st, element) state[static_cast<int>(SyntaxId::element)] = static_cast<uint8_t>(ParserState::st);
#include "spec/parser_states.def"
#undef FAMC_STATE_ELEMENT
  }
};
inline constexpr ElementStates kElementStates{};
}  // namespace detail

// Whether the hardware decodes the element, and in which state (parser_state_of: precondition
// has_parser_state(id)).
constexpr bool has_parser_state(SyntaxId id) {
  return detail::kElementStates.state[static_cast<int>(id)] != detail::kNoParserState;
}
constexpr ParserState parser_state_of(SyntaxId id) {
  return static_cast<ParserState>(detail::kElementStates.state[static_cast<int>(id)]);
}

}  // namespace famc
