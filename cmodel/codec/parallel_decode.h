// Segment-parallel decoding with the golden decoder. Segments are independent (docs/bitstream.md,
// "Random access"): the stream start (header, I mesh, skinning) is decoded first, then the segments on
// a pool of worker threads, each with its own SegmentDecoder, while the calling thread reads the next
// sections and hands the decoded segments to the sink in stream order.
//
// The sink sees exactly what decode_stream gives it: the same calls in the same order, on the calling
// thread, and the same status (a failing segment ends the decode after the segments before it were
// delivered; bytes after the last segment are checked once all segments decoded).
//
// Memory: the stream start and at most `threads` segments in flight, each its section's bytes, its
// output (6 n V bytes) and its decoder's state: threads x one segment, whatever the number of
// segments (docs/results.md measures it).
#pragma once

#include <functional>

#include "common/byte_source.h"
#include "common/status.h"
#include "dec/decoder.h"

namespace famc {

// Every core the machine reports (std::thread::hardware_concurrency), at least 1.
unsigned default_decode_threads();

// Decodes a whole stream with `threads` worker threads (0: default_decode_threads(); 1: decode_stream
// on the calling thread). The sections are read ahead of the sink calls, so src.position() does not
// say where a call stands; `position` (optional) does: it is set, before every sink call and on
// return, to the stream offset decode_stream reaches at that point (the end of the section just
// decoded, or where reading stopped), for any thread count.
//
// `observers` (optional) watches the decode (dec/decoder_observer.h) as decode_stream's observer
// would, split by thread: `start` sees the header, the I mesh and the skinning section on the calling
// thread; `segment(s)` is asked, on the calling thread, for segment s's observer before s is handed to
// a worker, which calls that observer alone while it decodes s; the sink's on_segment for s follows
// on the calling thread once s is done, in stream order, so the caller may merge and free it there.
// With observers and 1 thread the segments are decoded on the calling thread, each when it is read.
struct SegmentObservers {
  DecoderObserver* start = nullptr;
  std::function<DecoderObserver*(uint32_t segment)> segment;
};
Status decode_stream_parallel(ByteSource& src, DecoderSink& sink, unsigned threads, uint64_t* position = nullptr,
                              const SegmentObservers* observers = nullptr);

// The rest of a stream whose start is decoded (decode_stream_start or its parts, dec/decoder.h; src
// stands after the skinning section): its segments as decode_stream_parallel decodes them (the sink
// sees on_segment only; observers->start is not used), then the stream end.
Status decode_segments_parallel(ByteSource& src, const StreamStart& start, DecoderSink& sink, unsigned threads,
                                const SegmentObservers* observers = nullptr);

}  // namespace famc
