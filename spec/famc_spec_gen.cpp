// famc_spec_gen: writes the files generated from spec/*.def (spec/README.md).
//
//   famc_spec_gen --sv FILE         the RTL's SystemVerilog package (rtl_sim/famc_spec_pkg.sv)
//   famc_spec_gen --sv-tables FILE  the RTL's ROMs from the C model's tables (rtl_sim/famc_tables_pkg.sv):
//                                   H.264 rangeTabLPS, transIdxLPS / MPS, the Q14 cosine ROM
//   famc_spec_gen --sv-pkg FILE     the RTL's famc_pkg (rtl_sim/famc_pkg.sv): its template
//                                   rtl_sim/famc_pkg.sv.in with the v1 profile, the hardware levels and
//                                   the architecture knobs' standard values and ranges written in
//   famc_spec_gen --hls-tables FILE the same ROMs for the HLS model (hls/famc_hls_tables.h)
//   famc_spec_gen --hls-tokens FILE the HLS model's link word fields by name and one constructor per
//                                   kind (hls/famc_hls_token_fields.h, from spec/tokens.def)
//   famc_spec_gen --hls-token-layout FILE  the HLS model's link word structs and slots
//                                   (hls/famc_hls_token_layout.h, from spec/tokens.def)
//   famc_spec_gen --hls-states FILE the HLS model's section FSM states and their multi-bin states
//                                   (hls/famc_hls_parser_states.h, from spec/parser_states.def)
//   famc_spec_gen --markdown FILE   the tables of docs/spec_tables.md
//
// Every output is committed; the tests spec_generated_file_current.* regenerate them and fail when
// they differ, so a change to a table that is not carried into the RTL and the docs cannot land.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/cabac_tables.h"
#include "common/context_model.h"
#include "common/idct.h"
#include "spec/famc_knobs.h"
#include "spec/famc_profile.h"
#include "spec/famc_spec.h"
#include "spec/famc_spec_text.h"

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Bits needed for the values 0 .. n - 1.
int width_for(int n) {
  int w = 1;
  while ((1 << w) < n) ++w;
  return w;
}

struct CtxSetRow {
  std::string set, display, layout;
  int base, count;
  std::string section;
};
struct CtxRow {
  std::string layout, name;
  int index, rows, cols;
  std::string used_by;
};
struct SyntaxRow {
  int id;
  std::string name, section, binarization;
  int bits, k, ucoff;
  std::string ctx, descriptor;
};
struct ErrorRow {
  std::string name, status, tiers, message;
};
struct StatusRow {
  std::string name;
  int value;
  std::string meaning;
};
struct ProcessRow {
  int id;
  std::string name, hls_class, rtl_module;
};
struct StageRow {
  std::string name, process, spec_section, cmodel, hls_file, rtl_module, dump;
};
struct LimitRow {
  std::string name;
  int64_t value;
  std::string meaning;
};
struct LevelRow {
  famc::profile::Level limits;
  std::string vertex_memory, meaning;
};
struct ParserStateRow {
  std::string name, owner;
  bool multi_bin, hls;
  std::string meaning;
};
struct StateElementRow {
  std::string state, element;
};
struct TokenRow {
  std::string kind;
  int value;
  std::vector<std::string> fields;
};

const std::vector<StatusRow> kStatusRows = {
#define FAMC_STATUS(name, value, meaning) {#name, value, meaning},
#include "spec/status_codes.def"
#undef FAMC_STATUS
};
const std::vector<ErrorRow> kErrorRows = {
#define FAMC_ERROR(name, status, tiers, message) {#name, #status, #tiers, message},
#include "spec/errors.def"
#undef FAMC_ERROR
};
const std::vector<SyntaxRow> kSyntaxRows = {
#define FAMC_SYNTAX(id, name, section, binarization, bits, k, ucoff, ctx, descriptor) \
  {id, #name, #section, #binarization, bits, k, ucoff, #ctx, descriptor},
#include "spec/syntax.def"
#undef FAMC_SYNTAX
};
const std::vector<CtxSetRow> kCtxSetRows = {
#define FAMC_CTX_SET(set, display, layout, base, count, section) {#set, display, #layout, base, count, #section},
#include "spec/contexts.def"
#undef FAMC_CTX_SET
};
const std::vector<CtxRow> kCtxRows = {
#define FAMC_CTX(layout, name, index, rows, cols, used_by) {#layout, #name, index, rows, cols, used_by},
#include "spec/contexts.def"
#undef FAMC_CTX
};
const std::vector<ProcessRow> kProcessRows = {
#define FAMC_PROCESS(id, name, hls_class, rtl_module) {id, #name, #hls_class, #rtl_module},
#include "spec/stages.def"
#undef FAMC_PROCESS
};
const std::vector<StageRow> kStageRows = {
#define FAMC_STAGE(name, process, spec_section, cmodel, hls_file, rtl_module, dump) \
  {#name, #process, spec_section, cmodel, hls_file, #rtl_module, #dump},
#include "spec/stages.def"
#undef FAMC_STAGE
};
const std::vector<ParserStateRow> kParserStateRows = {
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) {#name, #owner, multi_bin != 0, hls != 0, meaning},
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
};
const std::vector<StateElementRow> kStateElementRows = {
#define FAMC_STATE_ELEMENT(state, element) {#state, #element},
#include "spec/parser_states.def"
#undef FAMC_STATE_ELEMENT
};
// The owners of the parser states, in the order of their first state.
std::vector<std::string> parser_state_owners() {
  std::vector<std::string> owners;
  for (const auto& r : kParserStateRows)
    if (std::find(owners.begin(), owners.end(), r.owner) == owners.end()) owners.push_back(r.owner);
  return owners;
}

const std::vector<TokenRow> kTokenRows = {
#define FAMC_TOKEN(kind, value, a, idx, v0, v1, v2, v3) {#kind, value, {#a, #idx, #v0, #v1, #v2, #v3}},
#include "spec/tokens.def"
#undef FAMC_TOKEN
};
struct SlotRow {
  std::string name;
  int bits;
  bool is_signed;
};
const std::vector<SlotRow> kTokenSlotRows = {
#define FAMC_TOKEN_SLOT(slot, bits, is_signed) {#slot, bits, is_signed != 0},
#include "spec/tokens.def"
#undef FAMC_TOKEN_SLOT
};
const std::vector<SlotRow> kOutSlotRows = {
#define FAMC_OUT_SLOT(slot, bits) {#slot, bits, false},
#include "spec/tokens.def"
#undef FAMC_OUT_SLOT
};
const std::vector<TokenRow> kOutRows = {
#define FAMC_OUT(kind, value, frame, idx, v0, v1, v2) {#kind, value, {#frame, #idx, #v0, #v1, #v2}},
#include "spec/tokens.def"
#undef FAMC_OUT
};

const std::vector<LimitRow> kLimitRows = {
#define FAMC_LIMIT(type, name, value, meaning) {#name, static_cast<int64_t>(famc::profile::k##name), meaning},
#include "spec/profile.def"
#undef FAMC_LIMIT
};
const std::vector<LevelRow> kLevelRows = {
#define FAMC_LEVEL(n, max_vertices, max_triangles, max_weights, vertex_memory, meaning) \
  {famc::profile::level(n), #vertex_memory, meaning},
#include "spec/profile.def"
#undef FAMC_LEVEL
};

struct KnobRow {
  std::string name, rtl_name;
  int min, max;
  bool power_of_two;
  int standard;
  std::string meaning;
};
const std::vector<KnobRow> kKnobRows = {
#define FAMC_KNOB(name, rtl_name, min, max, power_of_two, standard, meaning) \
  {#name, #rtl_name, min, max, power_of_two, standard, meaning},
#include "spec/knobs.def"
#undef FAMC_KNOB
};
const std::vector<std::string> kPresetMeanings = {
    "the HLS model's architecture",
#define FAMC_PRESET(name, bypass_per_cycle, idct_lanes, depth_bytes, depth_parse, depth_levels, depth_samples, \
                    depth_out, meaning)                                                                        \
  meaning,
#include "spec/knobs.def"
#undef FAMC_PRESET
};

// MaxLog2DctLength -> MAX_LOG2_DCT_LENGTH
std::string upper_snake(const std::string& camel) {
  std::string r;
  for (size_t i = 0; i < camel.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(camel[i]))) r += '_';
    r += static_cast<char>(std::toupper(static_cast<unsigned char>(camel[i])));
  }
  return r;
}

const char* const kHeader =
    "Generated by famc_spec_gen from spec/*.def: do not edit. Regenerate with\n"
    "`cmake --build build --target famc_spec_files` (spec/README.md).";

std::string sv_package() {
  std::ostringstream o;
  o << "// famc_spec_pkg: the numbers of the famc specification for the RTL: status codes, error ids,\n"
       "// process ids, context indices, syntax element ids and binarization parameters, link words.\n"
       "// Generated by famc_spec_gen from spec/*.def: do not edit. Regenerate with\n"
       "// cmake --build build --target famc_spec_files (spec/README.md).\n"
       "// Referenced as famc_spec_pkg::NAME (yosys 0.23 does not read `import pkg::*`).\n"
       "`default_nettype none\n\n"
       "package famc_spec_pkg;\n\n"
       "  // The package holds the whole table; each module uses a part of it.\n"
       "  /* verilator lint_off UNUSEDPARAM */\n\n";
  const int status_w = width_for(static_cast<int>(kStatusRows.size()));
  // Seven bits, as the HLS model's status word, so that adding an error does not change the ports.
  const int error_w = 7;
  static_assert(famc::kNumErrorIds <= 128, "error ids no longer fit the 7-bit status word");
  const int process_w = width_for(static_cast<int>(kProcessRows.size()));
  o << "  // Status codes (spec/status_codes.def).\n"
    << "  localparam int unsigned STATUS_W = " << status_w << ";\n";
  for (const auto& r : kStatusRows)
    o << "  localparam logic [STATUS_W-1:0] STATUS_" << upper(r.name) << " = " << status_w << "'d" << r.value
      << ";\n";
  o << "\n  // Error ids, the message numbers of the status output (spec/errors.def).\n"
    << "  localparam int unsigned ERROR_W = " << error_w << ";\n";
  for (size_t i = 0; i < kErrorRows.size(); ++i)
    o << "  localparam logic [ERROR_W-1:0] ERR_" << upper(kErrorRows[i].name) << " = " << error_w << "'d" << i
      << ";  // " << kErrorRows[i].status << "\n";
  o << "\n  // The status code of each error.\n"
    << "  function automatic logic [STATUS_W-1:0] error_status(input logic [ERROR_W-1:0] error);\n"
    << "    case (error)\n";
  for (size_t i = 0; i < kErrorRows.size(); ++i)
    o << "      ERR_" << upper(kErrorRows[i].name) << ": error_status = STATUS_" << upper(kErrorRows[i].status) << ";\n";
  o << "      default: error_status = STATUS_OK;\n    endcase\n  endfunction\n";
  o << "\n  // Processes: the source of a status (spec/stages.def).\n"
    << "  localparam int unsigned PROCESS_W = " << process_w << ";\n";
  for (const auto& r : kProcessRows)
    o << "  localparam logic [PROCESS_W-1:0] PROC_" << upper(r.name) << " = " << process_w << "'d" << r.id << ";\n";
  o << "\n  // Context sets: global numbering (bins dumps) and size (spec/contexts.def).\n";
  for (const auto& r : kCtxSetRows) {
    o << "  localparam int unsigned CTX_SET_" << upper(r.set) << "_BASE = " << r.base << ";\n";
    o << "  localparam int unsigned CTX_SET_" << upper(r.set) << "_COUNT = " << r.count << ";\n";
  }
  o << "\n  // Contexts: index within the set of their layout; entry [r][c] = index + r * COLS + c.\n";
  for (const auto& r : kCtxRows) {
    const std::string n = "CTX_" + upper(r.layout) + "_" + upper(r.name);
    o << "  localparam int unsigned " << n << " = " << r.index << ";";
    if (r.rows > 1 || r.cols > 1) o << "  localparam int unsigned " << n << "_COLS = " << r.cols << ";";
    o << "\n";
  }
  o << "\n  // Syntax elements: id (syntax dumps) and fixed binarization parameters (spec/syntax.def).\n";
  for (const auto& r : kSyntaxRows) {
    const std::string n = "SYN_" + upper(r.name);
    o << "  localparam logic [7:0] " << n << " = 8'd" << r.id << ";";
    if (r.binarization == "fl_bypass" || r.binarization == "fl_ctx" || r.binarization == "raw")
      if (r.bits > 0) o << "  localparam int unsigned " << n << "_BITS = " << r.bits << ";";
    if (r.binarization == "uegk" || r.binarization == "suegk")
      o << "  localparam int unsigned " << n << "_K = " << r.k << ";  localparam int unsigned " << n
        << "_UCOFF = " << r.ucoff << ";";
    o << "\n";
  }
  // The stream header: the raw header fields from magic to grid_step, in their order in syntax.def
  // (the section byte counts that follow them open each section).
  o << "\n  // The stream header's layout: each field's first byte and length (spec/syntax.def, raw fields in\n"
       "  // their order).\n";
  int at = 0;
  for (const auto& r : kSyntaxRows) {
    if (r.section != "header") continue;
    const std::string n = "HDR_" + upper(r.name);
    o << "  localparam int unsigned " << n << "_AT = " << at << ";  localparam int unsigned " << n
      << "_BYTES = " << r.bits / 8 << ";\n";
    at += r.bits / 8;
    if (r.name == "grid_step") break;
  }
  o << "  localparam int unsigned HDR_BYTES = " << at << ";\n";
  o << "\n  // Link words between the processes (spec/tokens.def).\n  localparam int unsigned TOKEN_KIND_W = 5;\n";
  for (const auto& r : kTokenRows)
    o << "  localparam logic [TOKEN_KIND_W-1:0] TK_" << upper(r.kind) << " = 5'd" << r.value << ";\n";
  o << "  localparam int unsigned OUT_KIND_W = 3;\n";
  for (const auto& r : kOutRows)
    o << "  localparam logic [OUT_KIND_W-1:0] OUT_" << upper(r.kind) << " = 3'd" << r.value << ";\n";
  o << "\n  /* verilator lint_on UNUSEDPARAM */\n\nendpackage\n\n`default_nettype wire\n";
  return o.str();
}

// The ROMs as case functions (yosys 0.23 reads neither `'{...}` array literals nor `return`).
std::string sv_tables() {
  std::ostringstream o;
  o << "// famc_tables_pkg: the ROMs of the famc decoder: ITU-T H.264 Table 9-44 rangeTabLPS, Table 9-45\n"
       "// transIdxLPS / transIdxMPS, and the 65-word Q14 cosine ROM of docs/fixed_point.md.\n"
       "// Generated by famc_spec_gen from the C model's tables (cmodel/common/cabac_tables.cpp, idct.cpp):\n"
       "// do not edit. Regenerate with cmake --build build --target famc_spec_files (spec/README.md).\n"
       "`default_nettype none\n\n"
       "package famc_tables_pkg;\n\n"
       "  // The package holds every ROM; each module uses a part of them.\n"
       "  /* verilator lint_off UNUSEDPARAM */\n\n";
  o << "  // rangeTabLPS[pStateIdx][qCodIRangeIdx]\n"
       "  function automatic logic [7:0] range_tab_lps(input logic [5:0] p_state_idx, input logic [1:0] q_idx);\n"
       "    case ({p_state_idx, q_idx})\n";
  for (int s = 0; s < famc::kNumCabacStates; ++s)
    for (int q = 0; q < 4; ++q)
      o << "      8'd" << (s * 4 + q) << ": range_tab_lps = 8'd" << int{famc::kRangeTabLps[s][q]} << ";\n";
  o << "      default: range_tab_lps = 8'd0;\n    endcase\n  endfunction\n\n";
  for (int lps = 1; lps >= 0; --lps) {
    const char* name = lps ? "trans_idx_lps" : "trans_idx_mps";
    const uint8_t* t = lps ? famc::kTransIdxLps : famc::kTransIdxMps;
    o << "  function automatic logic [5:0] " << name << "(input logic [5:0] p_state_idx);\n"
      << "    case (p_state_idx)\n";
    for (int s = 0; s < famc::kNumCabacStates; ++s) o << "      6'd" << s << ": " << name << " = 6'd" << int{t[s]} << ";\n";
    o << "      default: " << name << " = 6'd0;\n    endcase\n  endfunction\n\n";
  }
  const famc::ContextModel init = famc::ContextModel::from_init(famc::kEquiprobableInit);
  o << "  // Every context of v1 starts from preCtxState " << int{famc::kEquiprobableInit}
    << " (docs/bitstream.md, \"Contexts\"): {pStateIdx, valMPS}.\n"
    << "  localparam logic [6:0] CTX_INIT_STATE = {6'd" << int{init.pStateIdx} << ", 1'b" << int{init.valMPS} << "};\n\n";
  o << "  // kCosRom[i] = round(2^14 cos(i pi / 128)), i = 0 .. 64 (15-bit words)\n"
       "  function automatic logic [14:0] cos_rom(input logic [6:0] i);\n    case (i)\n";
  for (int i = 0; i <= 64; ++i) o << "      7'd" << i << ": cos_rom = 15'd" << famc::kCosRom[i] << ";\n";
  o << "      default: cos_rom = 15'd0;\n    endcase\n  endfunction\n\n"
       "  /* verilator lint_on UNUSEDPARAM */\n\nendpackage\n\n`default_nettype wire\n";
  return o.str();
}

// famc_pkg's @@profile@@: the profile and the levels as its localparams and functions.
std::string sv_profile() {
  std::ostringstream o;
  o << "  // ---- v1 profile: the header checks (docs/bitstream.md, \"Profile\"; spec/profile.def) ----\n"
    << "  localparam int unsigned BITSTREAM_VERSION = " << int{famc::kBitstreamVersion}
    << ";  // the version every tier decodes (spec/famc_spec.h)\n";
  for (const auto& r : kLimitRows) {
    if (r.value < 0 || r.value > 0xffffffffLL) throw std::runtime_error("limit " + r.name + " does not fit 32 bits");
    o << "  localparam int unsigned V1_" << upper_snake(r.name) << " = " << r.value << ";  // " << r.meaning << "\n";
  }
  o << "\n  // ---- hardware levels: LEVEL<n>_<limit> (the limits a level does not name are the v1 profile's) ----\n"
    << "  localparam int unsigned NUM_LEVELS = " << kLevelRows.size() << ";\n";
  for (const auto& r : kLevelRows) {
    const std::string n = "LEVEL" + std::to_string(r.limits.level) + "_";
    o << "  // level " << r.limits.level << ": " << r.meaning << "\n"
      << "  localparam int unsigned " << n << "MAX_VERTICES = " << r.limits.max_vertices << ";\n"
      << "  localparam int unsigned " << n << "MAX_TRIANGLES = " << r.limits.max_triangles << ";\n"
      << "  localparam int unsigned " << n << "MAX_WEIGHTS = " << r.limits.max_weights << ";\n"
      << "  localparam bit " << n << "VERTICES_ON_CHIP = 1'b" << (r.limits.vertex_memory == famc::profile::VertexMemory::on_chip ? 1 : 0) << ";\n";
  }
  // A decoder's limits are functions of its LEVEL parameter (famc_dec_top), not constants of the
  // package: one set of sources elaborates for every level.
  const auto level_function = [&](const char* name, const char* type, auto value) {
    o << "  function automatic " << type << " level_" << name << "(input int unsigned level);\n    case (level)\n";
    for (const auto& r : kLevelRows) o << "      " << r.limits.level << ": level_" << name << " = " << value(r.limits) << ";\n";
    o << "      default: level_" << name << " = '0;\n    endcase\n  endfunction\n";
  };
  o << "\n  // ---- the limits of level n (1 .. NUM_LEVELS; 0 outside), for a decoder's LEVEL parameter ----\n";
  level_function("max_vertices", "int unsigned", [](const famc::profile::Level& l) { return std::to_string(l.max_vertices); });
  level_function("max_triangles", "int unsigned", [](const famc::profile::Level& l) { return std::to_string(l.max_triangles); });
  level_function("max_weights", "int unsigned", [](const famc::profile::Level& l) { return std::to_string(l.max_weights); });
  level_function("vertices_on_chip", "bit", [](const famc::profile::Level& l) {
    return std::string(l.vertex_memory == famc::profile::VertexMemory::on_chip ? "1'b1" : "1'b0");
  });
  o << "\n  // ---- the level the RTL decoder is built for by default (famc_dec_top's LEVEL) ----\n"
    << "  localparam int unsigned RTL_LEVEL = " << famc::profile::decoder_level::rtl << ";";
  return o.str();
}

// A C++ array initializer: `per_line` numbers a line, each line indented by four spaces.
template <typename T>
void cpp_numbers(std::ostringstream& o, const T* v, int n, int per_line) {
  for (int i = 0; i < n; ++i)
    o << (i % per_line == 0 ? "    " : " ") << +v[i] << (i + 1 < n ? "," : "") << ((i + 1) % per_line == 0 || i + 1 == n ? "\n" : "");
}

// The ROMs of sv_tables() as native constant arrays of the HLS model (an HLS tool maps each to a ROM).
std::string hls_tables() {
  std::ostringstream o;
  o << "// ROMs of the famc HLS decoder: the CABAC tables of ITU-T H.264 (Table 9-44 rangeTabLPS, Table 9-45\n"
       "// transIdxLPS / transIdxMPS) and the 65-word Q14 cosine ROM of docs/fixed_point.md (\"Cosine ROM\").\n"
       "// Held as native constant arrays: an HLS tool maps each to a ROM.\n"
       "// Generated by famc_spec_gen from the C model's tables (cmodel/common/cabac_tables.cpp, idct.cpp):\n"
       "// do not edit. Regenerate with cmake --build build --target famc_spec_files (spec/README.md).\n"
       "#pragma once\n\n#include <cstdint>\n\nnamespace famc_hls {\n\n";
  o << "// rangeTabLPS[pStateIdx][qCodIRangeIdx]\n"
    << "inline constexpr uint8_t kRangeLps[" << famc::kNumCabacStates << "][4] = {\n";
  for (int s = 0; s < famc::kNumCabacStates; ++s) {
    const uint8_t* r = famc::kRangeTabLps[s];
    o << "    {" << +r[0] << ", " << +r[1] << ", " << +r[2] << ", " << +r[3] << "},\n";
  }
  o << "};\n\n";
  o << "inline constexpr uint8_t kTransLps[" << famc::kNumCabacStates << "] = {\n";
  cpp_numbers(o, famc::kTransIdxLps, famc::kNumCabacStates, 16);
  o << "};\n\ninline constexpr uint8_t kTransMps[" << famc::kNumCabacStates << "] = {\n";
  cpp_numbers(o, famc::kTransIdxMps, famc::kNumCabacStates, 16);
  o << "};\n\n// kCos[i] = round(2^14 cos(i pi / 128)), i = 0 .. 64 (15-bit words).\n"
       "inline constexpr uint16_t kCos[65] = {\n";
  cpp_numbers(o, famc::kCosRom, 65, 13);
  o << "};\n\n}  // namespace famc_hls\n";
  return o.str();
}

// famc_pkg's @@knobs@@: the knobs as its localparams (famc_dec_top's parameters default to the
// standard values).
std::string sv_knobs() {
  std::ostringstream o;
  for (size_t i = 0; i < kKnobRows.size(); ++i) {
    const KnobRow& k = kKnobRows[i];
    o << "  // " << k.name << ": " << k.meaning << "\n"
      << "  localparam int unsigned " << k.rtl_name << " = " << k.standard << ";\n"
      << "  localparam int unsigned " << k.rtl_name << "_MIN = " << k.min << ";\n"
      << "  localparam int unsigned " << k.rtl_name << "_MAX = " << k.max << ";"
      << (k.power_of_two ? "  // a power of two" : "") << (i + 1 < kKnobRows.size() ? "\n" : "");
  }
  return o.str();
}

// famc_pkg's @@parser_states@@: the parser's state register (parser_state_e), the section module that
// acts in each state (state_owner) and the states that decode a multi-bin element (state_multi_bin).
std::string sv_parser_states() {
  std::ostringstream o;
  const std::vector<std::string> owners = parser_state_owners();
  o << "  typedef enum logic [" << width_for(static_cast<int>(kParserStateRows.size())) - 1 << ":0] {\n";
  for (size_t i = 0; i < kParserStateRows.size(); ++i)
    o << "    " << kParserStateRows[i].name << (i + 1 < kParserStateRows.size() ? "," : "") << "  // "
      << kParserStateRows[i].meaning << "\n";
  o << "  } parser_state_e;\n\n  // The stage (spec/stages.def) whose module acts in a state.\n"
    << "  typedef enum logic [" << width_for(static_cast<int>(owners.size())) - 1 << ":0] {\n";
  for (size_t i = 0; i < owners.size(); ++i)
    o << "    OWNER_" << upper(owners[i]) << (i + 1 < owners.size() ? ",\n" : "\n");
  // (yosys 0.23 resolves the package's own enum constants in its functions only by their full name.)
  o << "  } parser_owner_e;\n\n"
    << "  function automatic parser_owner_e state_owner(input parser_state_e state);\n"
    << "    unique case (state)\n";
  for (const auto& r : kParserStateRows)
    o << "      famc_pkg::" << r.name << ": state_owner = famc_pkg::OWNER_" << upper(r.owner) << ";\n";
  o << "      default: state_owner = famc_pkg::OWNER_" << upper(owners.front())
    << ";\n    endcase\n  endfunction\n\n"
    << "  // The states that decode a multi-bin element: the binarizer runs its bins first, the state's code\n"
    << "  // consumes the value in the step of the element's last bin.\n"
    << "  function automatic logic state_multi_bin(input parser_state_e state);\n"
    << "    unique case (state)\n";
  for (const auto& r : kParserStateRows)
    o << "      famc_pkg::" << r.name << ": state_multi_bin = 1'b" << (r.multi_bin ? 1 : 0) << ";\n";
  o << "      default: state_multi_bin = 1'b0;\n    endcase\n  endfunction";
  return o.str();
}

// famc_pkg's @@tokens@@: the link words' layout (spec/tokens.def): each field's width (_W) and lowest bit
// (_LSB) in the flat word, the word's width and its constructor. The fields after the kind share one
// width in the RTL's modules (TK_V_W for v0 .. v3, OUT_F_W for every field of an output word).
std::string sv_tokens() {
  std::ostringstream o;
  struct Family {
    const std::vector<SlotRow>& slots;
    const char *prefix, *word_w, *make, *what, *shared_w, *shared_from;
  };
  const Family families[] = {
      {kTokenSlotRows, "TK_", "TOKEN_W", "token", "Token", "TK_V_W", "v0"},
      {kOutSlotRows, "OUT_", "OUT_W", "out_word", "Output word", "OUT_F_W", "frame"},
  };
  for (const Family& f : families) {
    int total = 0;
    for (const auto& s : f.slots) total += s.bits;
    o << (f.make == std::string("token") ? "" : "\n") << "  // " << f.what << ": {";
    for (size_t i = 0; i < f.slots.size(); ++i)
      o << (i ? ", " : "") << f.slots[i].name << "[" << f.slots[i].bits - 1 << ":0]" << (f.slots[i].is_signed ? " signed" : "");
    o << "}.\n";
    bool shared = false;
    int shared_bits = 0;
    for (const auto& s : f.slots) {
      if (s.name == f.shared_from) shared = true, shared_bits = s.bits;
      if (shared && s.bits != shared_bits)
        throw std::runtime_error(std::string(f.what) + " field " + s.name + ": not of the width the RTL shares");
      if (!shared) o << "  localparam int unsigned " << f.prefix << upper(s.name) << "_W = " << s.bits << ";\n";
    }
    o << "  localparam int unsigned " << f.shared_w << " = " << shared_bits << ";  // every field from " << f.shared_from
      << " on\n  localparam int unsigned " << f.word_w << " = " << total << ";\n";
    int lsb = total;
    for (const auto& s : f.slots) {
      lsb -= s.bits;
      o << "  localparam int unsigned " << f.prefix << upper(s.name) << "_LSB = " << lsb << ";\n";
    }
    o << "  function automatic logic [" << f.word_w << "-1:0] " << f.make << "(";
    shared = false;
    for (size_t i = 0; i < f.slots.size(); ++i) {
      if (f.slots[i].name == f.shared_from) shared = true;
      const std::string w = shared ? f.shared_w : f.prefix + upper(f.slots[i].name) + "_W";
      o << (i ? ",\n" + std::string(35 + std::strlen(f.word_w) + std::strlen(f.make), ' ') : "") << "input logic ["
        << w << "-1:0] " << f.slots[i].name;
    }
    o << ");\n    " << f.make << " = {";
    for (size_t i = 0; i < f.slots.size(); ++i) o << (i ? ", " : "") << f.slots[i].name;
    o << "};\n  endfunction\n";
  }
  std::string text = o.str();
  text.pop_back();  // the template's line ends it
  return text;
}

// famc_pkg's @@assert_macros@@: rtl_sim/famc_assert.svh (FAMC_ASSERT_MACROS) word for word, so that a
// tool given the packages and then the modules, without famc_assert.svh and without an include path,
// has the modules' assertion macros (its include guard keeps one definition when both are read).
std::string sv_assert_macros() {
  std::ifstream in(FAMC_ASSERT_MACROS, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " FAMC_ASSERT_MACROS);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\n') text.pop_back();  // the template's line ends it
  return text;
}

// rtl_sim/famc_pkg.sv: its template (FAMC_PKG_TEMPLATE, rtl_sim/famc_pkg.sv.in) with every line
// `@@name@@` (indentation aside) replaced by that part of the tables.
std::string sv_pkg() {
  std::ifstream in(FAMC_PKG_TEMPLATE, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " FAMC_PKG_TEMPLATE);
  const std::pair<const char*, std::string (*)()> parts[] = {
      {"assert_macros", sv_assert_macros}, {"profile", sv_profile}, {"knobs", sv_knobs},
      {"parser_states", sv_parser_states}, {"tokens", sv_tokens}};
  std::ostringstream o;
  o << "// Generated by famc_spec_gen from rtl_sim/famc_pkg.sv.in and spec/*.def: do not edit; edit the\n"
       "// template and regenerate with cmake --build build --target famc_spec_files (spec/README.md).\n";
  std::string line;
  while (std::getline(in, line)) {
    const size_t at = line.find_first_not_of(' ');
    if (at != std::string::npos && line.compare(at, 2, "@@") == 0) {
      const std::string name = line.substr(at + 2, line.size() - at - 4);
      bool found = false;
      for (const auto& part : parts)
        if (name == part.first && line.compare(line.size() - 2, 2, "@@") == 0) {
          o << part.second() << "\n";
          found = true;
        }
      if (!found) throw std::runtime_error("famc_pkg.sv.in: no part " + line);
      continue;
    }
    o << line << "\n";
  }
  return o.str();
}

// The slots of a word (tokens.def's columns) as the HLS model names them.
const char* const kTokenSlots[] = {"a", "idx", "v0", "v1", "v2", "v3"};
const char* const kOutSlots[] = {"frame", "idx", "v0", "v1", "v2"};

// The words' layout for famc_hls_tokens.h (which includes this file): the structs Token and OutToken
// with the fields of spec/tokens.def in their widths, the slots by name, and get / set / clear of a
// slot.
std::string hls_token_layout() {
  std::ostringstream o;
  o << "// The link words of the HLS model as spec/tokens.def lays them out: Token and OutToken with their\n"
       "// fields in their widths, the slots (TokenSlot, OutSlot) and get(), set(), clear() of a slot, for\n"
       "// famc_hls_tokens.h, which includes this file.\n"
       "// Generated by famc_spec_gen from spec/tokens.def: do not edit. Regenerate with\n"
       "// cmake --build build --target famc_spec_files (spec/README.md).\n"
       "#pragma once\n\n#include <cstdint>\n\n#include \"famc_hls_types.h\"\n\n"
       "namespace famc_hls {\ninline namespace FAMC_HLS_NS {\n";
  struct Family {
    const std::vector<SlotRow>& slots;
    const char *word, *slot_type, *field_type, *value_type, *convert, *kind_comment;
  };
  const Family families[] = {
      {kTokenSlotRows, "Token", "TokenSlot", "TokenField", "int64_t", "to_i64", "famc::TokenKind"},
      {kOutSlotRows, "OutToken", "OutSlot", "OutField", "uint64_t", "to_u64", "famc::OutKind"},
  };
  for (const Family& f : families) {
    o << "\n// The widths of " << f.word << "'s fields.\nnamespace " << (f.word == std::string("Token") ? "token" : "out")
      << "_bits {\n";
    for (const auto& sl : f.slots) o << "inline constexpr int " << sl.name << " = " << sl.bits << ";\n";
    o << "}\nstruct " << f.word << " {\n";
    for (const auto& sl : f.slots)
      o << "  " << (sl.is_signed ? "int_t<" : "uint_t<") << (f.word == std::string("Token") ? "token" : "out")
        << "_bits::" << sl.name << "> " << sl.name << ";"
        << (sl.name == "kind" ? std::string("  // ") + f.kind_comment : "") << "\n";
    o << "};\n";
  }
  for (const Family& f : families) {
    std::vector<std::string> slots;
    for (const auto& sl : f.slots)
      if (sl.name != "kind") slots.push_back(sl.name);
    o << "\n// ---- " << f.word << "'s fields after its kind, by slot ----\nenum class " << f.slot_type << " : uint8_t {";
    for (size_t i = 0; i < slots.size(); ++i) o << (i ? ", " : " ") << slots[i];
    o << " };\nstruct " << f.field_type << " {\n  " << f.slot_type << " slot;\n};\n";
    o << "inline " << f.value_type << " get(const " << f.word << "& t, " << f.field_type << " f) {\n  switch (f.slot) {\n";
    for (size_t i = 0; i < slots.size(); ++i)
      o << "    " << (i + 1 < slots.size() ? "case " + std::string(f.slot_type) + "::" + slots[i] : std::string("default")) << ": return "
        << f.convert << "(t." << slots[i] << ");\n";
    o << "  }\n}\n";
    o << "inline void set(" << f.word << "& t, " << f.field_type << " f, " << f.value_type << " v) {\n  switch (f.slot) {\n";
    for (size_t i = 0; i < slots.size(); ++i)
      o << "    " << (i + 1 < slots.size() ? "case " + std::string(f.slot_type) + "::" + slots[i] : std::string("default")) << ": t."
        << slots[i] << " = v; break;\n";
    o << "  }\n}\n";
    o << "inline void clear(" << f.word << "& t) {\n";
    for (const auto& sl : slots) o << "  t." << sl << " = 0;\n";
    o << "}\n";
  }
  o << "\n}  // namespace FAMC_HLS_NS\n}  // namespace famc_hls\n";
  return o.str();
}

// For every kind with fields: a namespace of its fields (`token::<kind>::<field>`,
// `out::<kind>::<field>`) and a constructor with the fields in the order of its row.
std::string hls_tokens() {
  std::ostringstream o;
  o << "// The fields of the link words by their names in spec/tokens.def and one constructor per kind, for\n"
       "// famc_hls_tokens.h (\"the fields of the words by their names\"), which includes this file.\n"
       "// Generated by famc_spec_gen from spec/tokens.def: do not edit. Regenerate with\n"
       "// cmake --build build --target famc_spec_files (spec/README.md).\n"
       "#pragma once\n\n#include \"famc_hls_tokens.h\"\n\nnamespace famc_hls {\ninline namespace FAMC_HLS_NS {\n";
  struct Family {
    const std::vector<TokenRow>& rows;
    const char* const* slots;
    const char *ns, *field_type, *slot_type, *word_type, *suffix, *kind_type, *make, *value_type;
    size_t make_indent;  // the column of the arguments of "  return make_token("
  };
  const Family families[] = {
      {kTokenRows, kTokenSlots, "token", "TokenField", "TokenSlot", "Token", "_token", "famc::TokenKind", "make_token",
       "int64_t", 20},
      {kOutRows, kOutSlots, "out", "OutField", "OutSlot", "OutToken", "_word", "famc::OutKind", "make_word",
       "uint64_t", 19},
  };
  for (const Family& f : families) {
    o << "\nnamespace " << f.ns << " {\n";
    for (const auto& r : f.rows) {
      bool any = false;
      for (size_t i = 0; i < r.fields.size(); ++i) {
        if (r.fields[i] == "-") continue;
        if (!any) o << "namespace " << r.kind << " {\n";
        any = true;
        o << "inline constexpr " << f.field_type << " " << r.fields[i] << "{" << f.slot_type << "::" << f.slots[i]
          << "};\n";
      }
      if (any) o << "}  // namespace " << r.kind << "\n";
    }
    o << "}  // namespace " << f.ns << "\n";
  }
  o << "\n// ---- one constructor per kind, the fields in the order of spec/tokens.def -------------------------\n";
  for (const Family& f : families)
    for (const auto& r : f.rows) {
      const std::string head = std::string("inline ") + f.word_type + " " + r.kind + f.suffix + "(";
      std::vector<std::string> fields;
      for (const auto& field : r.fields)
        if (field != "-") fields.push_back(field);
      std::string params, values;
      size_t params_width = head.size();
      for (const auto& field : fields) params_width += std::strlen(f.value_type) + field.size() + 3;
      // one line when it fits in 110 columns, else a parameter a line
      const std::string params_sep = params_width <= 110 ? ", " : ",\n" + std::string(head.size(), ' ');
      for (const auto& field : fields) {
        params += std::string(params.empty() ? "" : params_sep) + f.value_type + " " + field;
        values += (values.empty() ? "" : ",\n" + std::string(f.make_indent + 1, ' ')) + "{" + f.ns + "::" + r.kind +
                  "::" + field + ", " + field + "}";
      }
      if (params.empty()) continue;
      o << head << params << ") {\n"
        << "  return " << f.make << "(" << f.kind_type << "::" << r.kind << ",\n"
        << std::string(f.make_indent, ' ') << "{" << values << "});\n}\n";
    }
  o << "\n}  // namespace FAMC_HLS_NS\n}  // namespace famc_hls\n";
  return o.str();
}

// The HLS model's section states (spec/parser_states.def, the rows it has): per owning stage a struct
// `parser_states::<stage>` with the enum of its states and, when it has one, multi_bin(state): the
// states that decode a multi-bin element. Each section FSM derives from its struct.
std::string hls_states() {
  std::ostringstream o;
  o << "// The states of the HLS model's parser FSMs by their names in spec/parser_states.def (one struct per\n"
       "// section FSM, which derives from it) and the states that decode a multi-bin element.\n"
       "// Generated by famc_spec_gen from spec/parser_states.def: do not edit. Regenerate with\n"
       "// cmake --build build --target famc_spec_files (spec/README.md).\n"
       "#pragma once\n\n#include <cstdint>\n\nnamespace famc_hls {\ninline namespace FAMC_HLS_NS {\n"
       "namespace parser_states {\n";
  for (const std::string& owner : parser_state_owners()) {
    std::vector<const ParserStateRow*> rows;
    for (const auto& r : kParserStateRows)
      if (r.owner == owner && r.hls) rows.push_back(&r);
    if (rows.empty()) continue;
    o << "\nstruct " << owner << " {\n  enum State : uint8_t {\n";
    for (const ParserStateRow* r : rows) o << "    " << r->name << ",  // " << r->meaning << "\n";
    o << "  };\n";
    std::string multi;
    for (const ParserStateRow* r : rows)
      if (r->multi_bin) multi += std::string(multi.empty() ? "" : " || ") + "state == " + r->name;
    if (!multi.empty())
      o << "  // The states that decode a multi-bin element: the parser runs its bins, then the state consumes\n"
           "  // its value.\n"
        << "  static bool multi_bin(unsigned state) {\n    return " << multi << ";\n  }\n";
    o << "};\n";
  }
  o << "\n}  // namespace parser_states\n}  // namespace FAMC_HLS_NS\n}  // namespace famc_hls\n";
  return o.str();
}

std::string md_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == '|') r += "\\|";
    else r += c;
  }
  return r;
}

std::string markdown() {
  std::ostringstream o;
  o << "# famc specification tables\n\n"
    << kHeader << "\n\n"
    << "The numbers every tier uses: the C model (`famc::` enums of `spec/famc_spec.h`), the HLS model, the "
       "RTL (`rtl_sim/famc_spec_pkg.sv`) and the tools (trace, verify, dumps). Semantics: "
       "`docs/bitstream.md`; dump formats: `docs/conformance.md`.\n\n"
    << "Contents: [Status codes](#status-codes) · [Errors](#errors) · [Syntax elements](#syntax-elements) · "
       "[Contexts](#contexts) · [Processes and stages](#processes-and-stages) · [Link words](#link-words) · "
       "[Parser states](#parser-states) · [Profile and levels](#profile-and-levels) · "
       "[Architecture knobs](#architecture-knobs)\n\n";

  o << "## Status codes\n\n| code | name | meaning |\n|---:|---|---|\n";
  for (const auto& r : kStatusRows) o << "| " << r.value << " | `" << r.name << "` | " << md_escape(r.meaning) << " |\n";

  o << "\n## Errors\n\nEvery check a decoder makes, in the order of `spec/errors.def`. The id is the message number "
       "of the hardware decoders' status output (and `famc::ErrorId`). Tiers: `all` every decoder; `cmodel` the C "
       "model only (coder1 and nary segments, the engine used on its own); `hw` the HLS model and the RTL (their "
       "hardware profile); `tb` their testbenches; `tool` famc's analysis tools.\n\n"
    << "| id | name | status | tiers | message |\n|---:|---|---|---|---|\n";
  for (size_t i = 0; i < kErrorRows.size(); ++i) {
    const auto& r = kErrorRows[i];
    o << "| " << i << " | `" << r.name << "` | `" << r.status << "` | " << r.tiers << " | " << md_escape(r.message)
      << " |\n";
  }

  o << "\n## Syntax elements\n\nThe id is the element word of `syntax.hex`. Contexts are of the section's context "
       "layout (below).\n\n| id | element | section | descriptor | binarization | contexts |\n|---:|---|---|---|---|---|\n";
  for (const auto& r : kSyntaxRows)
    o << "| " << r.id << " | `" << r.name << "` | " << r.section << " | " << md_escape(r.descriptor) << " | "
      << r.binarization << " | " << (r.ctx == "none" ? "-" : "`" + r.ctx + "`") << " |\n";

  o << "\n## Contexts\n\nGlobal numbering (the `ctx` of the bin dumps): the sets end to end.\n\n"
    << "| set | layout | global | contexts | initialised |\n|---|---|---|---:|---|\n";
  for (const auto& r : kCtxSetRows)
    o << "| `" << r.display << "` | " << r.layout << " | " << r.base << " .. " << r.base + r.count - 1 << " | " << r.count
      << " | every " << r.section << " section |\n";
  o << "\n| layout | index | context | entries | used by |\n|---|---|---|---|---|\n";
  for (const auto& r : kCtxRows) {
    const int n = r.rows * r.cols;
    std::string range = n == 1 ? std::to_string(r.index)
                               : std::to_string(r.index) + " .. " + std::to_string(r.index + n - 1);
    std::string entries = r.rows > 1   ? "[" + std::to_string(r.rows) + "][" + std::to_string(r.cols) + "]"
                          : r.cols > 1 ? "[" + std::to_string(r.cols) + "]"
                                       : "1";
    o << "| " << r.layout << " | " << range << " | `" << r.name << "` | " << entries << " | " << md_escape(r.used_by)
      << " |\n";
  }

  o << "\n## Processes and stages\n\nOne name per stage in every tier. A process is one dataflow process of the "
       "hardware decoders; its id is the `source` of a hardware status.\n\n"
    << "| id | process | HLS class | RTL module |\n|---:|---|---|---|\n";
  for (const auto& r : kProcessRows)
    o << "| " << r.id << " | `" << r.name << "` | " << (r.hls_class == "-" ? "-" : "`" + r.hls_class + "`") << " | "
      << (r.rtl_module == "-" ? "-" : "`" + r.rtl_module + "`") << " |\n";
  o << "\n| stage | process | docs/bitstream.md | C model | HLS model (`hls/`) | RTL module (`rtl_sim/`) | dump |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : kStageRows)
    o << "| `" << r.name << "` | " << r.process << " | " << md_escape(r.spec_section) << " | " << md_escape(r.cmodel)
      << " | `" << r.hls_file << "` | `" << r.rtl_module << "` | " << r.dump << " |\n";

  o << "\n## Link words\n\nThe in-band command stream of the hardware decoders (parser → delta → dequant_idct → "
       "recon): what each field of a token holds. ";
  const auto slot_list = [&](const std::vector<SlotRow>& slots) {
    std::string t;
    for (size_t i = 0; i < slots.size(); ++i)
      t += (i ? ", `" : "`") + slots[i].name + "` " + std::to_string(slots[i].bits) + (slots[i].is_signed ? " signed" : "");
    return t;
  };
  o << "A token's fields from its most significant bits, in bits: " << slot_list(kTokenSlotRows)
    << ".\n\n| kind | value | a | idx | v0 | v1 | v2 | v3 |\n"
       "|---|---:|---|---|---|---|---|---|\n";
  for (const auto& r : kTokenRows) {
    o << "| `" << r.kind << "` | " << r.value;
    for (const auto& f : r.fields) o << " | " << f;
    o << " |\n";
  }
  o << "\nThe output words, their fields in bits: " << slot_list(kOutSlotRows) << ".\n\n| kind | value | frame | idx | v0 | v1 | v2 |\n|---|---:|---|---|---|---|---|\n";
  for (const auto& r : kOutRows) {
    o << "| `" << r.kind << "` | " << r.value;
    for (const auto& f : r.fields) o << " | " << f;
    o << " |\n";
  }

  o << "\n## Parser states\n\nThe states of the hardware decoders' parser (`spec/parser_states.def`): the RTL's "
       "`famc_pkg::parser_state_e` and `state_owner()`, the HLS model's section FSMs (`hls/famc_hls_parser_states.h`), "
       "`famc::ParserState` of the cycle estimator's step rules. Multi-bin: the binarizer runs the element's bins in "
       "consecutive steps and the state consumes its value in the last one.\n\n"
       "| state | owner | elements | multi-bin | HLS | what |\n|---|---|---|---|---|---|\n";
  for (const auto& r : kParserStateRows) {
    std::string elements;
    for (const auto& e : kStateElementRows)
      if (e.state == r.name) elements += (elements.empty() ? "`" : ", `") + e.element + "`";
    o << "| `" << r.name << "` | " << r.owner << " | " << (elements.empty() ? "-" : elements) << " | "
      << (r.multi_bin ? "yes" : "no") << " | " << (r.hls ? "yes" : "no") << " | " << md_escape(r.meaning) << " |\n";
  }

  o << "\n## Profile and levels\n\nThe v1 bitstream profile (`spec/profile.def`, `famc::profile::k<name>`, the RTL's "
       "`famc_pkg::V1_<NAME>`):\n\n| limit | value | meaning |\n|---|---:|---|\n";
  for (const auto& r : kLimitRows) o << "| `" << r.name << "` | " << r.value << " | " << md_escape(r.meaning) << " |\n";
  o << "\nThe hardware levels (`famc::profile::level(n)`, the RTL's `famc_pkg::LEVEL<n>_*`); the limits a level does not "
       "name are the profile's:\n\n| level | vertices | triangles | neighbour weights | vertex memory | what |\n"
       "|---:|---:|---:|---:|---|---|\n";
  for (const auto& r : kLevelRows)
    o << "| " << r.limits.level << " | " << r.limits.max_vertices << " | " << r.limits.max_triangles << " | "
      << r.limits.max_weights << " | " << r.vertex_memory << " | " << md_escape(r.meaning) << " |\n";
  o << "\nThe HLS model is built for level " << famc::profile::decoder_level::hls
    << ", the RTL decoder (and the cycle estimator, which models it) for level " << famc::profile::decoder_level::rtl << ".\n";

  o << "\n## Architecture knobs\n\nThe knobs of the hardware decoders (`spec/knobs.def`; `famc::cycles::ArchConfig`, the "
       "config files' keys; the RTL's `famc_pkg::<RTL name>`, `_MIN`, `_MAX`):\n\n"
       "| knob | RTL name | range | standard | meaning |\n|---|---|---|---:|---|\n";
  for (const auto& k : kKnobRows)
    o << "| `" << k.name << "` | `" << k.rtl_name << "` | " << k.min << " .. " << k.max
      << (k.power_of_two ? ", a power of two" : "") << " | " << k.standard << " | " << md_escape(k.meaning) << " |\n";
  o << "\nThe named configurations:\n\n| name |";
  for (const auto& k : kKnobRows) o << " `" << k.name << "` |";
  o << " what |\n|---|";
  for (size_t i = 0; i < kKnobRows.size(); ++i) o << "---:|";
  o << "---|\n";
  for (int p = 0; p < famc::knobs::kNumPresets; ++p) {
    o << "| `" << famc::knobs::kPresets[p].name << "` |";
    for (const auto& k : famc::knobs::kKnobs) o << " " << famc::knobs::kPresets[p].values.*k.member << " |";
    o << " " << md_escape(kPresetMeanings[static_cast<size_t>(p)]) << " |\n";
  }
  return o.str();
}

bool write(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc == 3 ? argv[1] : "";
  if (what != "--sv" && what != "--sv-tables" && what != "--sv-pkg" && what != "--hls-tables" &&
      what != "--hls-tokens" && what != "--hls-states" && what != "--hls-token-layout" &&
      what != "--markdown") {
    std::fprintf(stderr,
                 "usage: famc_spec_gen --sv FILE | --sv-tables FILE | --sv-pkg FILE | --hls-tables FILE | "
                 "--hls-tokens FILE | --hls-token-layout FILE | --hls-states FILE | --markdown FILE\n");
    return 2;
  }
  std::string text;
  try {
    text = what == "--sv"           ? sv_package()
                           : what == "--sv-tables"  ? sv_tables()
                           : what == "--sv-pkg"     ? sv_pkg()
                           : what == "--hls-tables" ? hls_tables()
                           : what == "--hls-tokens" ? hls_tokens()
                           : what == "--hls-states" ? hls_states()
                           : what == "--hls-token-layout" ? hls_token_layout()
                                                    : markdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "famc_spec_gen: %s\n", e.what());
    return 1;
  }
  if (!write(argv[2], text)) {
    std::fprintf(stderr, "famc_spec_gen: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
