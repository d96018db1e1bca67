#include "dec/stream_header.h"

#include "dec/trace.h"

namespace famc::detail {

template <class T>
void report_stream_header(T& trace, const StreamHeader& h, uint64_t start) {
  const uint64_t b = start * 8;
  auto e = [&](SyntaxId id, uint32_t offset, int64_t value) {
    trace.syntax({SectionKind::header, 0, id, {-1, -1, -1}, value, b + 8 * offset});
  };
  trace.section({SectionKind::header, 0, start, kStreamHeaderBytes});
  e(SyntaxId::magic, 0, 0x434d4146);  // 'F' 'A' 'M' 'C' read as u32le
  e(SyntaxId::version, 4, h.version);
  e(SyntaxId::entropy_coder, 5, static_cast<int64_t>(h.entropy_coder));
  e(SyntaxId::grid_bits, 6, h.grid_bits);
  e(SyntaxId::weight_bits, 7, h.weight_bits);
  e(SyntaxId::f_shift, 8, h.f_shift);
  e(SyntaxId::segment_frames, 9, h.segment_frames);
  e(SyntaxId::reserved_zero_16bits, 10, 0);
  e(SyntaxId::num_vertices, 12, h.num_vertices);
  e(SyntaxId::num_triangles, 16, h.num_triangles);
  e(SyntaxId::num_p_frames, 20, h.num_p_frames);
  e(SyntaxId::bbox_min_x, 24, h.bbox_min_bits[0]);
  e(SyntaxId::bbox_min_y, 28, h.bbox_min_bits[1]);
  e(SyntaxId::bbox_min_z, 32, h.bbox_min_bits[2]);
  e(SyntaxId::grid_step, 36, h.grid_step_bits);
}

template void report_stream_header(NoTrace&, const StreamHeader&, uint64_t);
template void report_stream_header(Trace&, const StreamHeader&, uint64_t);
template void report_stream_header(ParseTrace&, const StreamHeader&, uint64_t);

}  // namespace famc::detail
