// spec/*.def: the tables are consistent among themselves (context sets tile the global numbering,
// contexts tile their sets, every element's context exists in its section's layout, messages are
// unique), the tables the docs quote by hand agree with them (docs/bitstream.md's context tables
// and error messages), and every column of the stage table (stages.def) names what exists: the
// section of the docs, the C model's symbols in their files, the HLS model's file and process class,
// the RTL module and the vectors' dump; the parser state table (parser_states.def) puts every
// element the hardware decodes in one state of the right kind, in the modules of its owner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "spec/famc_profile.h"
#include "spec/famc_spec.h"
#include "spec/famc_spec_text.h"

namespace {

struct CtxSetRow {
  std::string set, display, layout;
  int base, count;
};
struct CtxRow {
  std::string layout, name;
  int index, rows, cols;
};
struct SyntaxRow {
  int id;
  std::string name, section, binarization, ctx, descriptor;
};

const std::vector<CtxSetRow> kSets = {
#define FAMC_CTX_SET(set, display, layout, base, count, section) {#set, display, #layout, base, count},
#include "spec/contexts.def"
#undef FAMC_CTX_SET
};
const std::vector<CtxRow> kCtx = {
#define FAMC_CTX(layout, name, index, rows, cols, used_by) {#layout, #name, index, rows, cols},
#include "spec/contexts.def"
#undef FAMC_CTX
};
const std::vector<SyntaxRow> kSyntax = {
#define FAMC_SYNTAX(id, name, section, binarization, bits, k, ucoff, ctx, descriptor) \
  {id, #name, #section, #binarization, #ctx, descriptor},
#include "spec/syntax.def"
#undef FAMC_SYNTAX
};

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(SpecTables, ContextSetsTileTheGlobalNumbering) {
  int next = 0;
  for (const auto& s : kSets) {
    EXPECT_EQ(s.base, next) << "set " << s.set << " does not start where the previous one ends";
    next = s.base + s.count;
  }
  EXPECT_EQ(next, 614);  // 12 + 6 + 2 x 136 + 2 x 4, docs/bitstream.md "Contexts"; + 316 of version 2's I mesh
}

TEST(SpecTables, ContextsTileTheirLayout) {
  for (const auto& s : kSets) {
    std::vector<int> owner(static_cast<size_t>(s.count), 0);
    for (const auto& c : kCtx) {
      if (c.layout != s.layout) continue;
      for (int i = c.index; i < c.index + c.rows * c.cols; ++i) {
        ASSERT_LT(i, s.count) << c.layout << "." << c.name << " runs past its set " << s.set;
        ++owner[static_cast<size_t>(i)];
      }
    }
    for (int i = 0; i < s.count; ++i) EXPECT_EQ(owner[static_cast<size_t>(i)], 1) << s.set << " index " << i;
  }
}

TEST(SpecTables, EveryElementContextExistsInItsLayout) {
  const std::map<std::string, std::vector<std::string>> layouts = {
      {"imesh", {"imesh", "imesh_v2"}}, {"skinning", {"skinning"}}, {"segment", {"dct", "coder1"}}, {"any", {}}, {"header", {}}};
  for (const auto& e : kSyntax) {
    const bool has_ctx = e.binarization == "decision" || e.binarization == "fl_ctx" || e.binarization == "uegk" ||
                         e.binarization == "suegk" || e.binarization == "bitplanes" || e.binarization == "tu" ||
                         e.binarization == "adaptive_class";
    EXPECT_EQ(e.ctx != "none", has_ctx) << e.name << ": context column and binarization disagree";
    if (e.ctx == "none") continue;
    bool found = false;
    for (const auto& layout : layouts.at(e.section))
      for (const auto& c : kCtx) found = found || (c.layout == layout && c.name == e.ctx);
    EXPECT_TRUE(found) << e.name << ": context " << e.ctx << " is not in the " << e.section << " layouts";
  }
}

TEST(SpecTables, SyntaxIdsAreUniqueAndNamed) {
  std::set<int> ids;
  for (const auto& e : kSyntax) {
    EXPECT_TRUE(ids.insert(e.id).second) << "id " << e.id << " twice";
    EXPECT_STREQ(famc::syntax_name(static_cast<famc::SyntaxId>(e.id)), e.name.c_str());
    EXPECT_TRUE(famc::syntax_spec(static_cast<famc::SyntaxId>(e.id)).defined);
  }
  for (int id = 0; id < famc::kNumSyntaxIds; ++id)
    EXPECT_EQ(ids.count(id) == 1, famc::syntax_name(static_cast<famc::SyntaxId>(id)) != nullptr) << id;
}

TEST(SpecTables, ErrorMessagesAreUnique) {
  std::map<std::string, int> seen;
  for (int e = 0; e < famc::kNumErrorIds; ++e) {
    const std::string m = famc::error_message(static_cast<famc::ErrorId>(e));
    EXPECT_TRUE(seen.emplace(m, e).second) << "message of error " << e << " repeats error " << seen[m] << ": " << m;
  }
}

// The context tables of docs/bitstream.md ("Contexts"): every row's index (or index range) and name
// equal the table's.
TEST(SpecDocs, BitstreamContextTablesMatchContextsDef) {
  const std::string doc = read_file(FAMC_DOCS_DIR "/bitstream.md");
  ASSERT_FALSE(doc.empty());
  const size_t from = doc.find("\n## Contexts");
  const size_t to = doc.find("\n## ", from + 1);
  ASSERT_NE(from, std::string::npos);
  std::istringstream in(doc.substr(from, to - from));
  const std::map<std::string, std::string> heading_layout = {
      {"ImeshContexts", "imesh"}, {"SkinningContexts", "skinning"}, {"DctContexts", "dct"}};
  const std::regex heading(R"(^\*\*(\w+)\*\*)");
  const std::regex row(R"(^\| (\d+)(?: – (\d+))? \| `(\w+))");
  std::string line, layout;
  int rows_checked = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      layout = heading_layout.count(m[1]) ? heading_layout.at(m[1]) : "";
      continue;
    }
    if (layout.empty() || !std::regex_search(line, m, row)) continue;
    const int first = std::stoi(m[1]);
    const int last = m[2].matched ? std::stoi(m[2]) : first;
    const std::string name = m[3];
    bool found = false;
    for (const auto& c : kCtx)
      if (c.layout == layout && c.name == name) {
        found = true;
        EXPECT_EQ(first, c.index) << layout << "." << name;
        EXPECT_EQ(last, c.index + c.rows * c.cols - 1) << layout << "." << name;
      }
    EXPECT_TRUE(found) << "docs/bitstream.md names context " << layout << "." << name << ", not in spec/contexts.def";
    ++rows_checked;
  }
  EXPECT_EQ(rows_checked, 15);  // 2 + 6 + 7 rows in the three tables
}

// Every message quoted in docs/bitstream.md as ("...") is a message of spec/errors.def, unless it
// names a section of the docs.
TEST(SpecDocs, BitstreamQuotesTheTableMessages) {
  const std::string doc = read_file(FAMC_DOCS_DIR "/bitstream.md");
  const std::string cabac = read_file(FAMC_DOCS_DIR "/cabac.md");
  std::set<std::string> messages;
  for (int e = 0; e < famc::kNumErrorIds; ++e) messages.insert(famc::error_message(static_cast<famc::ErrorId>(e)));
  const std::regex quote(R"re(\("([^"]+)"\))re");
  int quoted = 0;
  for (std::sregex_iterator it(doc.begin(), doc.end(), quote), end; it != end; ++it) {
    const std::string q = std::regex_replace(std::string((*it)[1]), std::regex(R"(\s+)"), " ");  // lines wrap
    const bool is_heading = doc.find("# " + q + "\n") != std::string::npos || cabac.find("# " + q + "\n") != std::string::npos;
    if (is_heading) continue;
    EXPECT_EQ(messages.count(q), 1u) << "docs/bitstream.md quotes \"" << q << "\", which is no message of spec/errors.def";
    ++quoted;
  }
  EXPECT_GE(quoted, 10);
}

// ---- stages.def: every column against the files it names ----------------------------------------

struct StageRow {
  std::string name;
  famc::ProcessId process;  // a process of the table: a misspelt one does not compile
  std::string spec_section, cmodel, hls_file, rtl_module, dump;
};
struct ProcessRow {
  std::string name, hls_class, rtl_module;
};
const std::vector<StageRow> kStages = {
#define FAMC_STAGE(name, process, spec_section, cmodel, hls_file, rtl_module, dump) \
  {#name, famc::ProcessId::process, spec_section, cmodel, hls_file, #rtl_module, #dump},
#include "spec/stages.def"
#undef FAMC_STAGE
};
const std::vector<ProcessRow> kProcesses = {
#define FAMC_PROCESS(id, name, hls_class, rtl_module) {#name, #hls_class, #rtl_module},
#include "spec/stages.def"
#undef FAMC_PROCESS
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The line (from `from` on) that declares or defines function or variable `name`: `name(` after a
// type (`Status decode_imesh(`, `FAMC_INLINE_CALLS void A::f(`), not a call (`x = f(`, `return f(`,
// `f(` alone); -1 if none.
int declaring_line(const std::vector<std::string>& lines, const std::string& name, size_t from = 0) {
  const std::regex decl("^\\s*(?:[\\w:<>,]+[\\s*&]+)+" + name + "\\s*\\(");
  const std::regex call("^\\s*return\\b");
  for (size_t i = from; i < lines.size(); ++i)
    if (std::regex_search(lines[i], decl) && !std::regex_search(lines[i], call)) return static_cast<int>(i);
  return -1;
}

// Whether `text` declares `symbol`: a function, a class (`class X`, `struct X`), or `Class::member`
// (defined out of line, or declared after the class's head).
bool declares(const std::string& text, const std::string& symbol) {
  const std::vector<std::string> lines = lines_of(text);
  const size_t sep = symbol.find("::");
  if (sep == std::string::npos) {
    const std::regex type("^\\s*(?:class|struct)\\s+" + symbol + "\\b");
    for (const std::string& line : lines)
      if (std::regex_search(line, type)) return true;
    return declaring_line(lines, symbol) >= 0;
  }
  if (declaring_line(lines, symbol) >= 0) return true;
  const std::regex head("^\\s*(?:class|struct)\\s+" + symbol.substr(0, sep) + "\\b");
  for (size_t i = 0; i < lines.size(); ++i)
    if (std::regex_search(lines[i], head)) return declaring_line(lines, symbol.substr(sep + 2), i + 1) >= 0;
  return false;
}

// The C model column: "a, b (dir/file); c (dir/file)" -> {file, symbols}.
std::vector<std::pair<std::string, std::vector<std::string>>> cmodel_groups(const std::string& column) {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  const std::regex group(R"(^([\w:, ]+) \(([\w/.]+)\)$)");
  size_t at = 0;
  while (at <= column.size()) {
    const size_t end = std::min(column.find("; ", at), column.size());
    const std::string g = column.substr(at, end - at);
    std::smatch m;
    if (!std::regex_match(g, m, group)) {
      groups.push_back({"", {g}});  // reported as malformed
    } else {
      std::vector<std::string> symbols;
      std::istringstream in{std::string(m[1])};
      for (std::string sym; std::getline(in, sym, ',');) symbols.push_back(sym.substr(sym.find_first_not_of(' ')));
      groups.push_back({m[2], symbols});
    }
    at = end + 2;
  }
  return groups;
}

TEST(SpecStages, CModelColumnNamesSymbolsDeclaredInTheirFiles) {
  size_t checked = 0;
  for (const StageRow& s : kStages) {
    const auto groups = cmodel_groups(s.cmodel);
    EXPECT_FALSE(groups.empty()) << s.name;
    for (const auto& [file, symbols] : groups) {
      ASSERT_FALSE(file.empty()) << "stage " << s.name << ": \"" << symbols.front() << "\" is not \"symbols (file)\"";
      const std::string text = read_file(FAMC_SOURCE_DIR "/cmodel/" + file);
      EXPECT_FALSE(text.empty()) << "stage " << s.name << ": cmodel/" << file << " does not exist";
      for (const std::string& sym : symbols) {
        EXPECT_TRUE(declares(text, sym)) << "stage " << s.name << ": cmodel/" << file << " declares no " << sym;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, kStages.size());
}

// The checker itself: it finds declarations and definitions, not calls, comments or other classes'
// members.
TEST(SpecStages, DeclarationSearchTellsDeclarationsFromUses) {
  const std::string text =
      "// decode_a(x) in a comment\n"
      "template <class T>\n"
      "Status decode_b(const T& t, int n);\n"
      "  const int v = decode_c(dec, 3);\n"
      "  return decode_d(dec);\n"
      "  decode_e(dec);\n"
      "FAMC_INLINE_CALLS void Rows::decode_row(S& s) {\n"
      "class Other {\n"
      "  void add_row(int);\n"
      "};\n"
      "struct History {\n"
      "  bool push(const int32_t* r) {\n";
  EXPECT_FALSE(declares(text, "decode_a"));
  EXPECT_TRUE(declares(text, "decode_b"));
  EXPECT_FALSE(declares(text, "decode_c"));
  EXPECT_FALSE(declares(text, "decode_d"));
  EXPECT_FALSE(declares(text, "decode_e"));
  EXPECT_TRUE(declares(text, "Rows::decode_row"));
  EXPECT_TRUE(declares(text, "Other"));
  EXPECT_TRUE(declares(text, "History::push"));
  EXPECT_FALSE(declares(text, "History::add_row"));
  EXPECT_FALSE(declares(text, "Missing"));
}

// "Heading" (docs/bitstream.md), "Heading, step 3.2" (item 2 of item 3 of its numbered list),
// "docs/file.md" or "docs/file.md, Heading".
TEST(SpecStages, SpecSectionColumnNamesHeadingsOfTheDocs) {
  const std::regex form(R"(^(?:(docs/[\w.]+\.md)(?:, (.+))?|([^,]+?)(?:, step (\d+)\.(\d+))?)$)");
  for (const StageRow& s : kStages) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(s.spec_section, m, form)) << "stage " << s.name << ": " << s.spec_section;
    const std::string file = m[1].matched ? std::string(m[1]) : "docs/bitstream.md";
    const std::string heading = m[1].matched ? std::string(m[2]) : std::string(m[3]);
    const std::vector<std::string> lines = lines_of(read_file(FAMC_SOURCE_DIR "/" + file));
    ASSERT_FALSE(lines.empty()) << "stage " << s.name << ": " << file << " does not exist";
    if (heading.empty()) continue;
    size_t at = lines.size();
    for (size_t i = 0; i < lines.size() && at == lines.size(); ++i) {
      const size_t text = lines[i].find_first_not_of('#');
      if (text >= 2 && text != std::string::npos && lines[i].substr(text) == " " + heading) at = i;
    }
    ASSERT_LT(at, lines.size()) << "stage " << s.name << ": " << file << " has no heading \"" << heading << "\"";
    if (!m[4].matched) continue;
    bool item = false, sub_item = false;  // the list's item m[4], then its sub-item m[5], before the next heading
    for (size_t i = at + 1; i < lines.size() && lines[i].rfind("#", 0) != 0 && !sub_item; ++i) {
      if (lines[i].rfind(std::string(m[4]) + ". ", 0) == 0) item = true;
      else if (item && lines[i].rfind("   " + std::string(m[5]) + ". ", 0) == 0) sub_item = true;
    }
    EXPECT_TRUE(sub_item) << "stage " << s.name << ": \"" << heading << "\" has no step " << m[4] << "." << m[5];
  }
}

TEST(SpecStages, HlsRtlAndDumpColumnsNameExistingFiles) {
  for (const StageRow& s : kStages) {
    EXPECT_FALSE(read_file(FAMC_SOURCE_DIR "/hls/" + s.hls_file).empty())
        << "stage " << s.name << ": hls/" << s.hls_file << " does not exist";
    const std::string rtl = read_file(FAMC_SOURCE_DIR "/rtl_sim/" + s.rtl_module + ".sv");
    EXPECT_TRUE(std::regex_search(rtl, std::regex("(^|\\n)module " + s.rtl_module + "\\b")))
        << "stage " << s.name << ": rtl_sim/" << s.rtl_module << ".sv has no module " << s.rtl_module;
    size_t vectors_with_dump = 0;
    for (const auto& v : std::filesystem::directory_iterator(FAMC_SOURCE_DIR "/vectors"))
      vectors_with_dump += std::filesystem::exists(v.path() / (s.dump + ".txt"));
    EXPECT_GT(vectors_with_dump, 0u) << "stage " << s.name << ": no vector has the dump " << s.dump << ".txt";
  }
}

TEST(SpecStages, ProcessColumnsNameTheHlsClassAndTheRtlModule) {
  std::string hls;  // every header of the model
  for (const auto& f : std::filesystem::directory_iterator(FAMC_SOURCE_DIR "/hls"))
    if (f.path().extension() == ".h") hls += read_file(f.path().string());
  size_t hardware = 0;
  for (const ProcessRow& p : kProcesses) {
    EXPECT_EQ(p.hls_class == "-", p.rtl_module == "-") << "process " << p.name << ": in one hardware tier only";
    if (p.hls_class == "-") continue;
    EXPECT_TRUE(std::regex_search(hls, std::regex("\\nclass " + p.hls_class + " : public ")))
        << "process " << p.name << ": no process class " << p.hls_class << " in hls/";
    const std::string rtl = read_file(FAMC_SOURCE_DIR "/rtl_sim/" + p.rtl_module + ".sv");
    EXPECT_TRUE(std::regex_search(rtl, std::regex("(^|\\n)module " + p.rtl_module + "\\b")))
        << "process " << p.name << ": rtl_sim/" << p.rtl_module << ".sv has no module " << p.rtl_module;
    ++hardware;
  }
  EXPECT_EQ(hardware, kProcesses.size() - 1);  // all but the testbench
}

// ---- parser states (parser_states.def) ----------------------------------------------------------
struct ParserStateRow {
  std::string name;
  famc::StageId owner;  // a stage of the table: a misspelt one does not compile
  bool multi_bin, hls;
};
struct StateElementRow {
  famc::ParserState state;  // a state of the table
  famc::SyntaxId element;   // an element of syntax.def
};
const std::vector<ParserStateRow> kParserStates = {
#define FAMC_PARSER_STATE(name, owner, multi_bin, hls, meaning) {#name, famc::StageId::owner, multi_bin != 0, hls != 0},
#include "spec/parser_states.def"
#undef FAMC_PARSER_STATE
};
const std::vector<StateElementRow> kStateElements = {
#define FAMC_STATE_ELEMENT(state, element) {famc::ParserState::state, famc::SyntaxId::element},
#include "spec/parser_states.def"
#undef FAMC_STATE_ELEMENT
};

// Every element of version 1 that the hardware decodes (all but the coder1-only ones; version 2's
// I mesh begins at gate_symbol) is in exactly one state, and famc::parser_state_of finds it there.
TEST(SpecParserStates, EveryHardwareElementIsDecodedInExactlyOneState) {
  std::map<int, int> states_of;
  for (const StateElementRow& r : kStateElements) ++states_of[static_cast<int>(r.element)];
  for (const SyntaxRow& e : kSyntax) {
    const bool hardware = e.id < static_cast<int>(famc::SyntaxId::gate_symbol) &&
                          e.descriptor.find("coder1 only") == std::string::npos;
    EXPECT_EQ(states_of[e.id], hardware ? 1 : 0) << e.name << " is decoded in " << states_of[e.id] << " states";
    EXPECT_EQ(famc::has_parser_state(static_cast<famc::SyntaxId>(e.id)), hardware) << e.name;
  }
  for (const StateElementRow& r : kStateElements)
    EXPECT_EQ(famc::parser_state_of(r.element), r.state) << famc::syntax_name(r.element);
}

// A multi-bin state decodes elements of several bins (FL, UEGk, sUEGk); a single-bin state takes its
// elements a bin per step (one bypass, regular or terminating bin; a bit plane's bins; raw bytes).
TEST(SpecParserStates, MultiBinStatesDecodeTheMultiBinBinarizations) {
  const std::set<std::string> multi = {"fl_bypass", "fl_ctx", "uegk", "suegk"};
  for (const StateElementRow& r : kStateElements) {
    const SyntaxRow* e = nullptr;
    for (const SyntaxRow& row : kSyntax)
      if (row.id == static_cast<int>(r.element)) e = &row;
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(famc::parser_state_spec(r.state).multi_bin, multi.count(e->binarization) == 1)
        << famc::parser_state_name(r.state) << " decodes " << e->name << " (" << e->binarization << ")";
  }
}

// Each state's owner is a stage of the parser process whose RTL module acts in it (names it as
// famc_pkg::<state>), and whose HLS file names it when the HLS model has it.
TEST(SpecParserStates, OwnersAreParserStagesWhoseModulesNameTheirStates) {
  std::set<std::string> names;
  for (const ParserStateRow& r : kParserStates) {
    EXPECT_TRUE(names.insert(r.name).second) << r.name << " twice";
    const StageRow& stage = kStages[static_cast<size_t>(r.owner)];
    ASSERT_EQ(stage.process, famc::ProcessId::parser) << r.name << ": owner " << stage.name << " is not the parser's";
    const std::string rtl = read_file(FAMC_SOURCE_DIR "/rtl_sim/" + stage.rtl_module + ".sv");
    EXPECT_TRUE(std::regex_search(rtl, std::regex("famc_pkg::" + r.name + "\\b")))
        << r.name << ": rtl_sim/" << stage.rtl_module << ".sv does not name it";
    const std::string hls = read_file(FAMC_SOURCE_DIR "/hls/" + stage.hls_file);
    EXPECT_EQ(std::regex_search(hls, std::regex("[^\\w:]" + r.name + "\\b")), r.hls)
        << r.name << ": hls/" << stage.hls_file << (r.hls ? " does not name it" : " names it");
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(famc::kNumParserStates));
}

}  // namespace

namespace {

// The numbers of spec/profile.def that a tier could copy by hand, those of 1000 or more (a smaller
// one, 64 or 12, has too many other meanings in the code to be told from a limit by its value):
// `shifted`, the limits of the v1 profile (profile.def writes them as shifts); `decimal`, those and
// the level columns profile.def writes as numbers (level 1's). A level column written as an
// expression of the limits (level 2's, W = 8 V: 2^23, also a rounding of the Q24 fixed point) is
// left out: its value alone does not tell it from other numbers.
struct ProfileNumbers {
  std::set<uint64_t> decimal, shifted;
};
ProfileNumbers profile_numbers() {
  ProfileNumbers n;
  for (uint64_t x : {
#define FAMC_LIMIT(type, name, value, meaning) static_cast<uint64_t>(famc::profile::k##name),
#include "spec/profile.def"
#undef FAMC_LIMIT
       })
    if (x >= 1000) n.decimal.insert(x), n.shifted.insert(x);
  for (const std::string& column : {
#define FAMC_LEVEL(level, max_vertices, max_triangles, max_weights, vertex_memory, meaning) \
  std::string(#max_vertices), std::string(#max_triangles), std::string(#max_weights),
#include "spec/profile.def"
#undef FAMC_LEVEL
       })
    if (std::all_of(column.begin(), column.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
        std::stoull(column) >= 1000)
      n.decimal.insert(std::stoull(column));
  return n;
}

// The text without its comments (// to the end of the line, /* ... */).
std::string without_comments(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      for (size_t j = i; j < std::min(end, text.size()); ++j)
        if (text[j] == '\n') out += '\n';  // keep the line numbers
      if (end == std::string::npos) break;
      i = end + 1;
    } else {
      out += text[i];
    }
  }
  return out;
}

// Where `code` writes one of `numbers` by hand, one "line N: text" each: as a decimal number (also a
// SystemVerilog sized decimal, 20'sd131071) of numbers.decimal, or as a shift of one (1 << 20,
// 1u << 21, uint64_t{1} << 20, 21'd1 << 20) that is one of numbers.shifted, or is one of them plus
// one and less one follows ((1 << 17) - 1).
std::vector<std::string> hand_written_numbers(const std::string& code, const ProfileNumbers& numbers) {
  std::vector<std::string> hits;
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> l;
    std::istringstream in(code);
    for (std::string s; std::getline(in, s);) l.push_back(s);
    return l;
  }();
  static const std::regex shift(R"((?:\b1[uUlL]*|\{1\}|'s?[dD]1)\s*<<\s*(\d+)\b(\s*\)\s*-\s*1\b)?)");
  for (size_t n = 0; n < lines.size(); ++n) {
    const std::string& s = lines[n];
    auto hit = [&](const std::string& what) { hits.push_back("line " + std::to_string(n + 1) + ": " + what + " in `" + s + "`"); };
    for (size_t i = 0; i < s.size();) {
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      // a number of its own, or the digits of a sized decimal ('d, 'sd); not a part of a name or a hex literal
      const bool sized = i >= 2 && (s[i - 1] == 'd' || s[i - 1] == 'D') &&
                         (s[i - 2] == '\'' || (i >= 3 && (s[i - 2] == 's' || s[i - 2] == 'S') && s[i - 3] == '\''));
      const bool in_word = i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_');
      if ((sized || !in_word) && j - i <= 19 && numbers.decimal.count(std::stoull(s.substr(i, j - i)))) hit(s.substr(i, j - i));
      i = j;
    }
    for (std::sregex_iterator m(s.begin(), s.end(), shift), end; m != end; ++m) {
      const int e = std::stoi((*m)[1].str());
      if (e >= 64) continue;
      const uint64_t p = uint64_t{1} << e;
      if (numbers.shifted.count(p) || ((*m)[2].matched && numbers.shifted.count(p - 1))) hit(m->str());
    }
  }
  return hits;
}

}  // namespace

// The search below finds what it must, and only that.
TEST(SpecLiterals, TheSearchFindsAHandWrittenLimitAndNothingElse) {
  const ProfileNumbers n = profile_numbers();
  ASSERT_TRUE(n.shifted.count(famc::profile::kMaxVertices) && n.shifted.count(famc::profile::kMaxAbsLevel) &&
              n.decimal.count(famc::profile::level(1).max_vertices));
  const std::string v = std::to_string(famc::profile::level(1).max_vertices);
  const std::string level = std::to_string(famc::profile::kMaxAbsLevel);
  for (const std::string& code : std::vector<std::string>{"x < " + v + ";", "localparam logic signed [19:0] M = 20'sd" + level + ";", "n = 1u << 20;",
        "if ((21'd1 << 20) < x)", "k = (int64_t{1} << 31) - 1;", "m = (1 << 17) - 1;", "t = 2 * " + v + ";"})
    EXPECT_EQ(hand_written_numbers(without_comments(code), n).size(), 1u) << code;
  for (const std::string& code : std::vector<std::string>{"x = int64_t{1} << 24;", "k" + v + " = 0;", "x = 'h" + v + ";", "y = 1 << 23;", "// at most " + v,
        "z = 3; /* " + v + " */", "w = 64;", "q = (1 << 24) - 2;"})
    EXPECT_EQ(hand_written_numbers(without_comments(code), n), std::vector<std::string>{}) << code;
}

// The hardware models (hls/, rtl_sim/ with its probes and proofs) and the cycle estimator
// (cmodel/cycles/) take every limit of spec/profile.def from its generated name (famc::profile,
// hls/famc_hls_limits.h, famc_pkg's V1_* and level_*()), never from a number written by hand. The
// generated files hold the numbers; the testbenches (hls/tb/, rtl_sim/tb/) size their own buffers.
TEST(SpecLiterals, NoTierWritesAProfileLimitByHand) {
  const ProfileNumbers numbers = profile_numbers();
  std::set<std::string> generated;
  {
    std::istringstream in(FAMC_SPEC_GENERATED);
    for (std::string f; std::getline(in, f, '|');) generated.insert(std::filesystem::path(f).lexically_normal().string());
  }
  ASSERT_FALSE(generated.empty());
  const std::set<std::string> kinds = {".h", ".cpp", ".sv", ".svh", ".in"};
  size_t files = 0;
  for (const char* folder : {"hls", "rtl_sim", "cmodel/cycles"}) {
    const std::filesystem::path root = std::filesystem::path(FAMC_SOURCE_DIR) / folder;
    for (const auto& f : std::filesystem::recursive_directory_iterator(root)) {
      const std::filesystem::path rel = f.path().lexically_relative(root);
      if (!f.is_regular_file() || !kinds.count(f.path().extension().string()) || *rel.begin() == "tb") continue;
      const std::string path = f.path().lexically_normal().string();
      if (generated.count(path)) continue;
      ++files;
      for (const std::string& h : hand_written_numbers(without_comments(read_file(path)), numbers))
        ADD_FAILURE() << std::string(folder) + "/" + rel.string() << " " << h;
    }
  }
  EXPECT_GT(files, 50u);  // the folders were found
}
