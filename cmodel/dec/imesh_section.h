// The I mesh section (docs/bitstream.md, "I mesh section"): the optional vertex order, the first
// frame's grid positions as per-axis deltas, and the triangles as corner deltas, each value checked
// against the header (no index or position out of range) as it is decoded.
#pragma once

#include "common/status.h"
#include "common/stream_format.h"
#include "dec/decoder.h"

namespace famc::detail {

// Decodes the I mesh section `b` into `out` (coded vertex order; the identity order when none is
// coded). T: a trace policy of dec/trace.h (instantiated for NoTrace, Trace, ParseTrace).
// Precondition: `h` was validated by read_stream_header.
template <class T>
Status decode_imesh(const SectionBytes& b, const StreamHeader& h, ImeshOutput& out, T& trace);

}  // namespace famc::detail
