// The skinning section (docs/bitstream.md, "Skinning section"): the number of clusters, the vertex
// partition as (symbol, run) pairs, the cluster centres, each cluster's neighbours, and per vertex
// eta and the weights of its cluster's neighbours (one bit-plane coded list), each value checked as
// it is decoded.
#pragma once

#include "common/status.h"
#include "common/stream_format.h"
#include "dec/decoder.h"

namespace famc::detail {

// Decodes the skinning section `b` into `out` (coded vertex order). T: a trace policy of dec/trace.h
// (instantiated for NoTrace, Trace, ParseTrace). Precondition: `h` was validated by read_stream_header.
template <class T>
Status decode_skinning(const SectionBytes& b, const StreamHeader& h, SkinningOutput& out, T& trace);

}  // namespace famc::detail
