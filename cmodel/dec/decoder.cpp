// The golden decoder's top level: the order of the sections in the stream (docs/bitstream.md,
// "Stream"), the sink told about each, and the one place that picks the trace policy (dec/trace.h)
// from the observer. Each stage is a file named after it: dec/stream_header, dec/section_framer,
// dec/imesh_section, dec/skinning_section, dec/segment_decoder (and its row sources, dec/segment_header,
// dec/dct_row, dec/delta, dec/row_transform).
#include "dec/decoder.h"

#include "dec/imesh_section.h"
#include "dec/imesh_section_v2.h"
#include "dec/segment_decoder.h"
#include "dec/skinning_section.h"
#include "dec/stream_header.h"
#include "dec/trace.h"

namespace famc {

namespace {

using detail::NoTrace;
using detail::ParseTrace;
using detail::Trace;

// The only place where the observer is looked at: it picks the instantiation `decode` runs with.
template <class Decode>
Status with_trace(DecoderObserver* observer, Decode&& decode) {
  if (BinLog* log = observer ? observer->bin_log() : nullptr) {
    ParseTrace trace{*observer, *log};
    return decode(trace);
  }
  if (observer) {
    Trace trace{*observer};
    return decode(trace);
  }
  NoTrace trace;
  return decode(trace);
}

}  // namespace

Status decode_stream_header(ByteSource& src, StreamHeader& header, DecoderObserver* observer) {
  const uint64_t begin = src.position();
  const Status st = read_stream_header(src, header);
  if (!st.ok()) return st;
  return with_trace(observer, [&](auto& trace) {
    detail::report_stream_header(trace, header, begin);
    return Status::success();
  });
}

Status decode_imesh_section(const SectionBytes& section, const StreamHeader& header, ImeshOutput& out,
                            DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) {
    return header.version == 2 ? detail::decode_imesh_v2(section, header, out, trace)
                               : detail::decode_imesh(section, header, out, trace);
  });
}

Status decode_skinning_section(const SectionBytes& section, const StreamHeader& header, SkinningOutput& out,
                               DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) { return detail::decode_skinning(section, header, out, trace); });
}

Status decode_stream_start(ByteSource& src, DecoderSink& sink, StreamStart& start, DecoderObserver* observer) {
  Status st = decode_stream_header(src, start.header, observer);
  if (!st.ok()) return st;
  sink.on_header(start.header);
  SectionBytes b;
  if (!read_section(src, b)) return Status::of(ErrorId::imesh_truncated);
  st = decode_imesh_section(b, start.header, start.imesh, observer);
  if (!st.ok()) return st;
  sink.on_imesh(start.imesh);
  if (!read_section(src, b)) return Status::of(ErrorId::skinning_truncated);
  st = decode_skinning_section(b, start.header, start.skinning, observer);
  if (!st.ok()) return st;
  sink.on_skinning(start.skinning);
  return st;
}

Status SegmentDecoder::decode(const SectionBytes& section, uint32_t index, SegmentOutput& out, DecoderObserver* observer) {
  return with_trace(observer, [&](auto& trace) { return detail::decode_segment(start_, buffers_, section, index, out, trace); });
}

Status check_stream_end(ByteSource& src) {
  uint8_t extra;
  if (src.next_byte(extra)) return Status::of(ErrorId::trailing_bytes);
  return Status::success();
}

Status decode_stream(ByteSource& src, DecoderSink& sink, DecoderObserver* observer) {
  StreamStart start;
  Status st = decode_stream_start(src, sink, start, observer);
  if (!st.ok()) return st;
  SegmentDecoder segments(start);
  SectionBytes bytes;
  SegmentOutput out;
  for (uint32_t i = 0; i < start.header.num_segments(); ++i) {
    if (!read_section(src, bytes)) return Status::of(ErrorId::segment_truncated);
    st = segments.decode(bytes, i, out, observer);
    if (!st.ok()) return st;
    sink.on_segment(out);
  }
  return check_stream_end(src);
}

}  // namespace famc
