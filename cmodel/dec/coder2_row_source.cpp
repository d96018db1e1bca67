#include "dec/coder2_row_source.h"

#include "common/binarization.h"
#include "dec/decoder_observer.h"
#include "dec/section_tracer.h"

namespace famc {

void Coder2RowSource::read_header(SegmentHeaderFields& f, uint32_t expected_frames) {
  uint64_t mark = tracer_ ? tracer_->mark() : 0;
  auto element = [&](SyntaxId id, int32_t i0, int64_t value) {
    if (!tracer_) return;
    tracer_->element(id, i0, -1, -1, value, mark);
    mark = tracer_->mark();
  };
  f.num_frames = decode_fl(dec_, BinContexts::bypass(), 6) + 1;
  element(SyntaxId::n_frames_minus1, -1, f.num_frames - 1);
  f.log2_dct_length = static_cast<int>(decode_fl(dec_, BinContexts::bypass(), 3));
  element(SyntaxId::log2_dct_length, -1, f.log2_dct_length);
  check_frames(f.num_frames, f.log2_dct_length, expected_frames);
  for (int i = 0; i < 3; ++i) {
    f.step[i] = decode_fl(dec_, BinContexts::bypass(), 24);
    element(i == 0 ? SyntaxId::step_d : i == 1 ? SyntaxId::step_b : SyntaxId::step_residual, -1, f.step[i]);
    check_step(f.step[i]);
  }
  const int log2n = f.log2_dct_length <= profile::kMaxLog2DctLength ? f.log2_dct_length : 0;
  for (int i = 0; i < 4; ++i) {
    LevelCoding c;
    c.k = static_cast<uint8_t>(decode_fl(dec_, BinContexts::bypass(), 3) + 1);
    element(SyntaxId::level_k_minus1, i, c.k - 1);
    c.two_prefix_ctx = dec_.decode_bypass();
    element(SyntaxId::level_two_prefix_ctx, i, c.two_prefix_ctx);
    arrays_[i] = std::make_unique<DctArrayDecoder>(log2n, f_shift_, c);
    arrays_[i]->set_tracer(tracer_, i == 0 ? kArrayMotion : kArrayRx + (i - 1));
  }
  ctx_[0].init();
  ctx_[1].init();
  if (tracer_) {
    tracer_->add_context_set(&ctx_[0], 136, kMotionCtxBase);
    tracer_->add_context_set(&ctx_[1], 136, kResidualCtxBase);
  }
}

void Coder2RowSource::next_row(int array, int32_t* levels, RowSideInfo& info) {
  DctRowSyntax syntax;
  arrays_[array]->decode_row(dec_, ctx_[array == 0 ? 0 : 1], levels, &syntax);
  info = {syntax.p, syntax.f};
}

}  // namespace famc
