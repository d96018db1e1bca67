// Error vectors of the conformance suite: streams that a conforming decoder must reject, each with the
// error code the specification gives (docs/bitstream.md, "Errors"). Found deterministically by
// mutating valid stress streams (truncations, one appended byte, single-byte XORs in a fixed order)
// and keeping the first mutation that reaches each distinct check of the golden decoder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"

namespace famc::vectors {

struct ErrorVector {
  std::string name;       // err_<code>_<check>
  std::string base;       // the valid vector it was made from
  std::string mutation;   // e.g. "xor byte 57 with 0x80", "truncate to 40 bytes"
  std::vector<uint8_t> stream;
  StatusCode code;
  std::string message;    // the golden decoder's message: which check fails (informative)
  std::string last_element;  // the last syntax element the golden decoder reported before stopping
};

struct NamedStream {
  std::string name;
  std::vector<uint8_t> stream;
};

std::vector<ErrorVector> find_error_vectors(const std::vector<NamedStream>& bases);

}  // namespace famc::vectors
