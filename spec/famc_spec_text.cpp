#include "spec/famc_spec_text.h"

#include <cstdio>
#include <cstring>

namespace famc {

std::string context_name(int g) {
  struct SetRow {
    const char* display;
    const char* layout;
    int base, count;
  };
  static constexpr SetRow kSets[] = {
#define FAMC_CTX_SET(set, display, layout, base, count, section) {display, #layout, base, count},
#include "spec/contexts.def"
#undef FAMC_CTX_SET
  };
  struct CtxRow {
    const char* layout;
    const char* name;
    int index, rows, cols;
  };
  static constexpr CtxRow kContexts[] = {
#define FAMC_CTX(layout, name, index, rows, cols, used_by) {#layout, #name, index, rows, cols},
#include "spec/contexts.def"
#undef FAMC_CTX
  };
  for (const SetRow& s : kSets) {
    if (g < s.base || g >= s.base + s.count) continue;
    const int local = g - s.base;
    for (const CtxRow& c : kContexts) {
      if (std::strcmp(c.layout, s.layout) != 0 || local < c.index || local >= c.index + c.rows * c.cols) continue;
      const int entry = local - c.index;
      char buf[96];
      if (c.rows > 1)
        std::snprintf(buf, sizeof buf, "%s.%s[%d][%d]", s.display, c.name, entry / c.cols, entry % c.cols);
      else if (c.cols > 1)
        std::snprintf(buf, sizeof buf, "%s.%s[%d]", s.display, c.name, entry);
      else
        std::snprintf(buf, sizeof buf, "%s.%s", s.display, c.name);
      return buf;
    }
  }
  return "?";
}

}  // namespace famc
