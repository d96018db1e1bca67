// `famc trace`: a readable syntax trace of a stream, in the spirit of the JM/HM trace files: every
// syntax element with its bit position and value, section by section; optionally every bin under
// its element, and the row and vertex results of the DCT stage.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/status.h"

namespace famc::vectors {

struct TraceOptions {
  bool bins = false;      // every bin under its element
  bool rows = true;       // per DCT row: p, f, levels, coefficients, inverse DCT output
  bool vertices = false;  // per vertex and frame: prediction and reconstruction
};

// Writes the trace to `out`; returns the decoder's status (the trace stops at an error, which it reports).
Status trace_stream(const std::vector<uint8_t>& stream, const TraceOptions& options, std::string& out);

}  // namespace famc::vectors
