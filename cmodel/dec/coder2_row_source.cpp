#include "dec/coder2_row_source.h"

#include "dec/segment_header.h"
#include "dec/trace.h"

namespace famc {

// The tracer numbers contexts by their place in the struct (dec/trace.h): a plain array of
// ContextModels in the order of docs/bitstream.md's index column.
static_assert(sizeof(DctContexts) == 136 * sizeof(ContextModel), "DctContexts: 136 contexts");

template <class S>
void Coder2RowSource<S>::read_header(SegmentHeaderFields& f, uint32_t expected_frames) {
  LevelCoding coding[4];
  detail::read_segment_header(section_, expected_frames, f, coding);
  const int log2n = f.log2_dct_length <= profile::kMaxLog2DctLength ? f.log2_dct_length : 0;
  for (int i = 0; i < 4; ++i)
    arrays_[i] = std::make_unique<DctRowDecoder>(log2n, f_shift_, coding[i], i == 0 ? kArrayMotion : kArrayRx + (i - 1));
  ctx_[0].init();
  ctx_[1].init();
  section_.add_context_set(&ctx_[0], 136, kMotionCtxBase);
  section_.add_context_set(&ctx_[1], 136, kResidualCtxBase);
}

template class Coder2RowSource<detail::NoTrace::Section>;
template class Coder2RowSource<detail::Trace::Section>;
template class Coder2RowSource<detail::ParseTrace::Section>;

}  // namespace famc
