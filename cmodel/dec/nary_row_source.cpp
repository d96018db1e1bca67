#include "dec/nary_row_source.h"

namespace famc {

void NaryRowSource::read_header(SegmentHeaderFields& f, uint32_t expected_frames) {
  f.num_frames = dec_.decode_bits(6) + 1;
  f.log2_dct_length = static_cast<int>(dec_.decode_bits(3));
  check_frames(f.num_frames, f.log2_dct_length, expected_frames);
  for (uint32_t& q : f.step) {
    const uint32_t high = dec_.decode_bits(8);
    q = (high << 16) | dec_.decode_bits(16);
    check_step(q);
  }
  n_ = f.log2_dct_length <= profile::kMaxLog2DctLength ? 1u << f.log2_dct_length : 1;
  for (DeltaHistory& h : history_) h = DeltaHistory(n_);
}

void NaryRowSource::next_row(int array, int32_t* levels, RowSideInfo& info) {
  NaryModels& m = models_[array == 0 ? 0 : 1];
  DeltaHistory& hist = history_[array];
  int32_t residual[profile::kMaxDctLength] = {};
  const uint32_t rows = hist.rows();
  const uint32_t p_limit = rows < profile::kMaxDeltaOffset ? rows : profile::kMaxDeltaOffset;
  const int32_t p = m.p.decode(dec_, profile::kMaxDeltaOffset + 1);
  uint32_t f = 0;
  if (dec_.ok() && (p < 0 || static_cast<uint32_t>(p) > p_limit))
    dec_.fail(ErrorId::nary_delta_offset);
  if (dec_.ok() && p > 0) {
    const int32_t f_minus1 = m.f_minus1.decode(dec_, profile::kMaxDctLength);
    if (dec_.ok() && (f_minus1 < 0 || static_cast<uint32_t>(f_minus1) >= n_))
      dec_.fail(ErrorId::nary_f_range);
    f = static_cast<uint32_t>(f_minus1 + 1);
  }
  for (uint32_t k = 0; k < n_ && dec_.ok(); ++k) {
    const int32_t r = m.coefficient.decode(dec_);
    if (r > 2 * profile::kMaxAbsLevel || r < -2 * profile::kMaxAbsLevel)
      dec_.fail(ErrorId::nary_level_residual);
    else
      residual[k] = r;
  }
  if (!dec_.ok()) {
    for (uint32_t k = 0; k < n_; ++k) residual[k] = 0;
    hist.add_row(residual, 0, 0, levels);
    info = {};
    return;
  }
  info = {static_cast<uint32_t>(p), f};
  if (!hist.add_row(residual, static_cast<uint32_t>(p), f, levels))
    dec_.fail(ErrorId::level_delta);
}

}  // namespace famc
