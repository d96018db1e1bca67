// spec/*.def: the tables are consistent among themselves (context sets tile the global numbering,
// contexts tile their sets, every element's context exists in its section's layout, messages are
// unique), and the tables the docs quote by hand agree with them (docs/bitstream.md's context tables
// and error messages).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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
  std::string name, section, binarization, ctx;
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
  {id, #name, #section, #binarization, #ctx},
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
  EXPECT_EQ(next, 298);  // 12 + 6 + 2 x 136 + 2 x 4, docs/bitstream.md "Contexts"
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
      {"imesh", {"imesh"}}, {"skinning", {"skinning"}}, {"segment", {"dct", "coder1"}}, {"any", {}}, {"header", {}}};
  for (const auto& e : kSyntax) {
    const bool has_ctx = e.binarization == "decision" || e.binarization == "fl_ctx" || e.binarization == "uegk" ||
                         e.binarization == "suegk" || e.binarization == "bitplanes";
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

}  // namespace
