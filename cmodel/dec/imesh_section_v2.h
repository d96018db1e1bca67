// The I mesh section of bitstream version 2 (docs/bitstream.md, "Version 2: I mesh section"): the
// connectivity as a traversal (gate symbols on the boundary of the triangles decoded so far), each new
// vertex's position as a residual of its parallelogram prediction (adaptive-class binarization), the
// isolated vertices, then the optional vertex order (coded order to the user's).
#pragma once

#include "common/status.h"
#include "common/stream_format.h"
#include "dec/decoder.h"

namespace famc::detail {

// Decodes the version 2 I mesh section `b` into `out` (coded order = the traversal's order; the
// identity order when none is coded; the triangles in traversal order, each with the winding coded).
// T: a trace policy of dec/trace.h (instantiated for NoTrace, Trace, ParseTrace).
// Precondition: `h` was validated by read_stream_header and h.version == 2.
template <class T>
Status decode_imesh_v2(const SectionBytes& b, const StreamHeader& h, ImeshOutput& out, T& trace);

}  // namespace famc::detail
