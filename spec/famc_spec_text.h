// The names and texts of spec/*.def: status names, error names and messages, syntax element names,
// context names, process and stage names. Outside the synthesizable part of the HLS model.
#pragma once

#include <cstdint>
#include <string>

#include "spec/famc_spec.h"

namespace famc {

constexpr const char* status_code_name(StatusCode c) {
  switch (c) {
#define FAMC_STATUS(name, value, meaning) \
  case StatusCode::name: return #name;
#include "spec/status_codes.def"
#undef FAMC_STATUS
  }
  return "unknown";
}

struct ErrorText {
  const char* name;
  const char* message;
};
inline constexpr ErrorText kErrorTexts[kNumErrorIds] = {
#define FAMC_ERROR(name, status, tiers, message) {#name, message},
#include "spec/errors.def"
#undef FAMC_ERROR
};
constexpr const char* error_name(ErrorId e) { return kErrorTexts[static_cast<int>(e)].name; }
constexpr const char* error_message(ErrorId e) { return kErrorTexts[static_cast<int>(e)].message; }

// The element's name as in docs/bitstream.md; nullptr for an unused id.
constexpr const char* syntax_name(SyntaxId id) {
  switch (static_cast<int>(id)) {
#define FAMC_SYNTAX(id, name, section, binarization, bits, k, ucoff, ctx, descriptor) \
  case id: return #name;
#include "spec/syntax.def"
#undef FAMC_SYNTAX
    default: return nullptr;
  }
}

constexpr const char* process_name(ProcessId p) {
  switch (p) {
#define FAMC_PROCESS(id, name, hls_class, rtl_module) \
  case ProcessId::name: return #name;
#include "spec/stages.def"
#undef FAMC_PROCESS
  }
  return "unknown";
}

constexpr const char* stage_name(StageId s) {
  switch (s) {
#define FAMC_STAGE(name, process, spec_section, cmodel, hls_file, rtl_module, dump) \
  case StageId::name: return #name;
#include "spec/stages.def"
#undef FAMC_STAGE
  }
  return "unknown";
}

constexpr const char* parser_state_name(ParserState s) {
  switch (s) {
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) \
  case ParserState::name: return #name;
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
  }
  return "?";
}

// The name of global context g as the dumps and the trace print it ("motion.significant_coeff_flag[3]",
// "imesh.position_prefix[1][0]"); "?" outside the numbering.
std::string context_name(int g);

}  // namespace famc
