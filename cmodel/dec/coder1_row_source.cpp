#include "dec/coder1_row_source.h"

#include "common/binarization.h"
#include "dec/trace.h"

namespace famc {

// The tracer numbers contexts by their place in the struct (dec/trace.h): a plain array of
// ContextModels in the order of docs/bitstream.md's index column.
static_assert(sizeof(Coder1Contexts) == 4 * sizeof(ContextModel), "Coder1Contexts: 4 contexts");

namespace {
// |residual| <= 2^18 - 2, so |r| - 1 needs at most 18 bit planes.
constexpr uint8_t kMaxMagnitudePlanes = 18;
}  // namespace

template <class S>
void Coder1RowSource<S>::element(SyntaxId id, int32_t i0, int32_t i1, int32_t i2, int64_t value) {
  section_.element(id, i0, i1, i2, value, mark_);
  mark_ = section_.mark();
}

template <class S>
void Coder1RowSource<S>::parse_row(int array, Coder1Contexts& ctx) {
  const UegkParams ueg0{0, kSideInfoUcoff, false};
  const uint32_t row = static_cast<uint32_t>(rows_[array].size());
  Row r{0, 0, 0};
  const int64_t p = decode_uegk(dec_, BinContexts::one(ctx.p_prefix), ueg0);
  element(SyntaxId::p, array, static_cast<int32_t>(row), -1, p);
  if (dec_.ok() && p > (row < profile::kMaxDeltaOffset ? row : profile::kMaxDeltaOffset))
    dec_.fail(ErrorId::coder1_delta_offset);
  if (dec_.ok() && p > 0) {
    const int64_t f_minus1 = decode_uegk(dec_, BinContexts::one(ctx.f_prefix), ueg0);
    element(SyntaxId::f_minus1, array, static_cast<int32_t>(row), -1, f_minus1);
    if (dec_.ok() && f_minus1 >= n_) dec_.fail(ErrorId::coder1_f_range);
    r.p = static_cast<uint8_t>(p);
    r.f = static_cast<uint8_t>(f_minus1 + 1);
  }
  for (uint32_t k = 0; k < n_ && dec_.ok(); ++k) {
    const int significant = dec_.decode_decision(ctx.significant);
    element(SyntaxId::significant_coeff_flag, array, static_cast<int32_t>(row), static_cast<int32_t>(k), significant);
    if (significant) r.significant |= uint64_t{1} << k;
  }
  rows_[array].push_back(r);
}

template <class S>
void Coder1RowSource<S>::read_header(SegmentHeaderFields& f, uint32_t expected_frames) {
  mark_ = section_.mark();
  f.num_frames = decode_fl(dec_, BinContexts::bypass(), 6) + 1;
  element(SyntaxId::n_frames_minus1, -1, -1, -1, f.num_frames - 1);
  f.log2_dct_length = static_cast<int>(decode_fl(dec_, BinContexts::bypass(), 3));
  element(SyntaxId::log2_dct_length, -1, -1, -1, f.log2_dct_length);
  check_segment_frames(dec_, f.num_frames, f.log2_dct_length, expected_frames);
  static constexpr SyntaxId kStepIds[3] = {SyntaxId::step_d, SyntaxId::step_b, SyntaxId::step_residual};
  for (int i = 0; i < 3; ++i) {
    f.step[i] = decode_fl(dec_, BinContexts::bypass(), 24);
    element(kStepIds[i], -1, -1, -1, f.step[i]);
    check_segment_step(dec_, f.step[i]);
  }
  uint8_t planes[4];
  for (int a = 0; a < 4; ++a) {
    planes[a] = static_cast<uint8_t>(decode_fl(dec_, BinContexts::bypass(), 5));
    element(SyntaxId::magnitude_planes, a, -1, -1, planes[a]);
    if (dec_.ok() && planes[a] > kMaxMagnitudePlanes)
      dec_.fail(ErrorId::coder1_planes);
  }
  if (!dec_.ok()) return;
  n_ = 1u << f.log2_dct_length;
  for (DeltaHistory& h : history_) h = DeltaHistory(n_);
  Coder1Contexts ctx[2];  // motion, residual
  ctx[0].init();
  ctx[1].init();
  section_.add_context_set(&ctx[0], 4, kCoder1MotionCtxBase);
  section_.add_context_set(&ctx[1], 4, kCoder1ResidualCtxBase);
  for (uint32_t r = 0; r < motion_rows_ && dec_.ok(); ++r) parse_row(0, ctx[0]);
  for (uint32_t v = 0; v < vertices_ && dec_.ok(); ++v)
    for (int a = 1; a <= 3 && dec_.ok(); ++a) parse_row(a, ctx[1]);
  for (int a = 0; a < 4 && dec_.ok(); ++a) {
    size_t count = 0;
    for (const Row& r : rows_[a]) count += static_cast<size_t>(__builtin_popcountll(r.significant));
    magnitudes_[a].assign(count, 0);
    decode_bitplanes(dec_, BinContexts::one(ctx[a == 0 ? 0 : 1].magnitude), magnitudes_[a].data(), count, planes[a]);
    if (dec_.ok())
      for_each_significant(a, [&](size_t i, int32_t r, int32_t k) {
        element(SyntaxId::abs_level_minus1, a, r, k, magnitudes_[a][i]);
      });
    negative_[a].assign(count, 0);
    for_each_significant(a, [&](size_t i, int32_t r, int32_t k) {
      if (!dec_.ok()) return;
      negative_[a][i] = static_cast<uint8_t>(dec_.decode_bypass());
      element(SyntaxId::coeff_sign_flag, a, r, k, negative_[a][i]);
    });
  }
}

template <class S>
void Coder1RowSource<S>::next_row(int array, int32_t* levels, RowSideInfo& info) {
  int32_t residual[profile::kMaxDctLength] = {};
  Row r{0, 0, 0};
  if (dec_.ok() && next_row_[array] < rows_[array].size()) {
    r = rows_[array][next_row_[array]++];
    for (uint32_t k = 0; k < n_; ++k) {
      if (!((r.significant >> k) & 1)) continue;
      const size_t i = next_value_[array]++;
      const int32_t mag = static_cast<int32_t>(magnitudes_[array][i]) + 1;
      residual[k] = negative_[array][i] ? -mag : mag;
    }
  }
  info = {r.p, r.f};
  if (!history_[array].add_row(residual, r.p, r.f, levels))
    dec_.fail(ErrorId::level_delta);
}

template class Coder1RowSource<detail::NoTrace::Section>;
template class Coder1RowSource<detail::Trace::Section>;
template class Coder1RowSource<detail::ParseTrace::Section>;

}  // namespace famc
