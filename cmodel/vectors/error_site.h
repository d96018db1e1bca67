// Where the golden decoder stops on a stream it rejects: the check that fired (its id, the errors.def
// name) and the position (section, byte, bin) at which it fired. This is what error.txt records after
// the code and the message, and what `famc verify` holds a candidate decoder to (docs/conformance.md,
// "What conformant means").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"

namespace famc::vectors {

struct ErrorSite {
  Status status;
  std::string section;  // "header", "imesh", "skinning", "seg<s>", or "stream" (bytes after the last segment)
  uint64_t byte = 0;    // stream offset of the byte the check is about (below)
  uint64_t bin = 0;     // bins of `section` decoded before the check fired (0 in the header)
};

// Decodes `stream` with the golden decoder. `byte` is, for a header check, the first byte of the field
// it checks (bad_magic: the first wrong byte; a header cut short: the stream's length); for a check in
// a section, the byte holding the last bit the arithmetic decoder had read (the 9 start bits
// included); for bytes after the last segment, the first of them.
ErrorSite find_error_site(const std::vector<uint8_t>& stream);

// "check <id> at <section> byte <B> bin <N>": the third line of error.txt.
std::string error_site_line(const ErrorSite& s);

// A check line parsed back (from a golden or a candidate error.txt). Fields a line leaves out stay
// unset: `id` empty, `section` empty, `byte` / `bin` negative. "check ID position unknown" is the line
// of a decoder that cannot report where its check fired (the HLS model's and the RTL's status holds the
// code, the check's number and the process, no position): `position_unknown`.
struct ReportedCheck {
  std::string id;  // the errors.def name, also accepted as its number
  std::string section;
  int64_t byte = -1, bin = -1;
  bool position_unknown = false;
};
// Finds the line starting with "check " in `error_txt`; false when there is none or it is malformed.
bool parse_check_line(const std::string& error_txt, ReportedCheck& out);

}  // namespace famc::vectors
