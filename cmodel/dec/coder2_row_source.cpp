#include "dec/coder2_row_source.h"

#include "common/binarization.h"
#include "dec/decoder_observer.h"
#include "dec/trace.h"

namespace famc {

template <class S>
void Coder2RowSource<S>::read_header(SegmentHeaderFields& f, uint32_t expected_frames) {
  typename S::Bins& dec = section_.bins();
  auto element = [&](SyntaxId id, int32_t i0, auto decode) { return detail::element(section_, id, i0, -1, -1, decode); };
  f.num_frames = element(SyntaxId::n_frames_minus1, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 6); }) + 1;
  f.log2_dct_length =
      static_cast<int>(element(SyntaxId::log2_dct_length, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 3); }));
  check_segment_frames(dec, f.num_frames, f.log2_dct_length, expected_frames);
  static constexpr SyntaxId kStepIds[3] = {SyntaxId::step_d, SyntaxId::step_b, SyntaxId::step_residual};
  for (int i = 0; i < 3; ++i) {
    f.step[i] = element(kStepIds[i], -1, [&] { return decode_fl(dec, BinContexts::bypass(), 24); });
    check_segment_step(dec, f.step[i]);
  }
  const int log2n = f.log2_dct_length <= profile::kMaxLog2DctLength ? f.log2_dct_length : 0;
  for (int i = 0; i < 4; ++i) {
    LevelCoding c;
    c.k = static_cast<uint8_t>(element(SyntaxId::level_k_minus1, i, [&] { return decode_fl(dec, BinContexts::bypass(), 3); }) + 1);
    c.two_prefix_ctx = element(SyntaxId::level_two_prefix_ctx, i, [&] { return dec.decode_bypass(); });
    arrays_[i] = std::make_unique<DctArrayDecoder>(log2n, f_shift_, c, i == 0 ? kArrayMotion : kArrayRx + (i - 1));
  }
  ctx_[0].init();
  ctx_[1].init();
  section_.add_context_set(&ctx_[0], 136, kMotionCtxBase);
  section_.add_context_set(&ctx_[1], 136, kResidualCtxBase);
}

template class Coder2RowSource<detail::NoTrace::Section>;
template class Coder2RowSource<detail::Trace::Section>;
template class Coder2RowSource<detail::ParseTrace::Section>;

}  // namespace famc
