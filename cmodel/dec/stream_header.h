// The stream header (docs/bitstream.md, "Stream header") as the golden decoder reports it: the header
// is read and validated by read_stream_header (common/stream_format.h); this tells an observer its
// fields as syntax elements of SectionKind::header.
#pragma once

#include <cstdint>

#include "common/stream_format.h"

namespace famc::detail {

// Reports the fields of `h`, read from the stream at byte offset `start`, to `trace` (a policy of
// dec/trace.h, instantiated for NoTrace, Trace, ParseTrace). The header is raw bytes: each field's bit
// position is 8 x its byte offset.
template <class T>
void report_stream_header(T& trace, const StreamHeader& h, uint64_t start);

}  // namespace famc::detail
