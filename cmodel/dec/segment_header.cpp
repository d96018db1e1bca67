#include "dec/segment_header.h"

#include "common/binarization.h"
#include "dec/trace.h"

namespace famc::detail {

template <class S>
void read_segment_header(S& section, uint32_t expected_frames, SegmentHeaderFields& f, LevelCoding (&coding)[4]) {
  typename S::Bins& dec = section.bins();
  auto element = [&](SyntaxId id, int32_t i0, auto decode) { return detail::element(section, id, i0, -1, -1, decode); };
  f.num_frames = element(SyntaxId::n_frames_minus1, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 6); }) + 1;
  f.log2_dct_length =
      static_cast<int>(element(SyntaxId::log2_dct_length, -1, [&] { return decode_fl(dec, BinContexts::bypass(), 3); }));
  check_segment_frames(dec, f.num_frames, f.log2_dct_length, expected_frames);
  static constexpr SyntaxId kStepIds[3] = {SyntaxId::step_d, SyntaxId::step_b, SyntaxId::step_residual};
  for (int i = 0; i < 3; ++i) {
    f.step[i] = element(kStepIds[i], -1, [&] { return decode_fl(dec, BinContexts::bypass(), 24); });
    check_segment_step(dec, f.step[i]);
  }
  for (int i = 0; i < 4; ++i) {
    coding[i].k =
        static_cast<uint8_t>(element(SyntaxId::level_k_minus1, i, [&] { return decode_fl(dec, BinContexts::bypass(), 3); }) + 1);
    coding[i].two_prefix_ctx = element(SyntaxId::level_two_prefix_ctx, i, [&] { return dec.decode_bypass(); });
  }
}

template void read_segment_header(NoTrace::Section&, uint32_t, SegmentHeaderFields&, LevelCoding (&)[4]);
template void read_segment_header(Trace::Section&, uint32_t, SegmentHeaderFields&, LevelCoding (&)[4]);
template void read_segment_header(ParseTrace::Section&, uint32_t, SegmentHeaderFields&, LevelCoding (&)[4]);

}  // namespace famc::detail
