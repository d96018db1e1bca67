// The estimate on several threads (cycles/cycle_model.h, estimate): the golden decoder's parse of a
// section needs only the stream header (and, for a segment, the skinning section: dec/decoder.h), so
// the calling thread decodes the I mesh, watched by the scheduler itself, while a decoder thread
// decodes the skinning section and the segments (on `threads` - 1 workers; 1: on the decoder thread),
// each into a recorder of its own (cycles/parser_steps.h, cycles/word_queue.h). Once the I mesh is
// decoded, the calling thread feeds the recorders' words to the scheduler's pipeline in stream order
// as they come. On 2 cores that is one thread per core, and the longer path (the I mesh, then the
// pipeline) does not wait for a thread to start.
#pragma once

#include "common/byte_source.h"
#include "common/status.h"
#include "cycles/arch_config.h"
#include "cycles/parser_steps.h"

namespace famc::cycles::detail {

// Decodes the stream of `src` into `main` (threads >= 2, or 0: every core); then main.finish() makes
// the estimate. The status is the first error in stream order, as the sequential decode reports it.
Status decode_in_parallel(ByteSource& src, const ArchConfig& arch, Scheduler& main, unsigned threads);

}  // namespace famc::cycles::detail
