#include "dec/dct_row.h"

#include "common/binarization.h"
#include "common/delta_prediction.h"
#include "dec/trace.h"

namespace famc {

DctRowDecoder::DctRowDecoder(int log2n, int f_shift, LevelCoding coding, int32_t array_id)
    : n_(1u << log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)), coding_(coding),
      array_id_(array_id), f_pred_(f_max_), history_(1u << log2n) {}

template <class S>
void DctRowDecoder::parse_side_info(S& s, typename S::Bins& dec, DctContexts& ctx, RowSideInfo& info) {
  const int32_t row = static_cast<int32_t>(history_.rows());
  auto element = [&](SyntaxId id, auto decode) { return detail::element(s, id, array_id_, row, -1, decode); };
  const bool skip = element(SyntaxId::skip_flag, [&] { return dec.decode_decision(ctx.skip_flag); });
  if (skip) {
    info = {p_prev_, f_pred_};
    return;
  }
  const UegkParams ueg0{0, kSideInfoUcoff, false};
  const int64_t p = element(SyntaxId::p, [&] { return decode_uegk(dec, {ctx.p_prefix, 2}, ueg0); });
  const uint32_t p_limit = history_.rows() < profile::kMaxDeltaOffset ? history_.rows() : profile::kMaxDeltaOffset;
  if (p > p_limit) {
    dec.fail(ErrorId::delta_offset);
    return;
  }
  info = {static_cast<uint32_t>(p), f_pred_};
  if (info.p == 0) return;
  const int64_t dimres_abs = element(SyntaxId::abs_dim_res, [&] { return decode_uegk(dec, {ctx.dimres_prefix, 2}, ueg0); });
  if (dimres_abs > static_cast<int64_t>(f_max_)) {
    dec.fail(ErrorId::dimres_range);
    return;
  }
  if (dimres_abs != 0) {
    const uint32_t mag = static_cast<uint32_t>(dimres_abs);
    const DimResSign opt = dimres_sign_options(f_pred_, mag, f_shift_, f_max_);
    bool negative;
    if (opt.pos_admissible && opt.neg_admissible) {
      negative = element(SyntaxId::dim_res_sign, [&] { return dec.decode_bypass(); });
    } else if (opt.pos_admissible || opt.neg_admissible) {
      negative = opt.neg_admissible;  // the sign is inferred
    } else {
      dec.fail(ErrorId::dimres_sign);
      return;
    }
    const uint32_t delta = mag << f_shift_;
    info.f = negative ? f_pred_ - delta : f_pred_ + delta;
  }
  f_pred_ = info.f;
}

template <class S>
void DctRowDecoder::parse_coefficients(S& s, typename S::Bins& dec, DctContexts& ctx, int32_t* residual) {
  const int32_t row = static_cast<int32_t>(history_.rows());
  auto element = [&](SyntaxId id, int32_t k, auto decode) { return detail::element(s, id, array_id_, row, k, decode); };
  if (!element(SyntaxId::coded_block_flag, -1, [&] { return dec.decode_decision(ctx.coded_block_flag); })) return;
  uint8_t significant[profile::kMaxDctLength];
  uint32_t num_sig = 0;
  uint32_t k = 0;
  for (; k + 1 < n_; ++k) {
    if (element(SyntaxId::significant_coeff_flag, static_cast<int32_t>(k), [&] { return dec.decode_decision(ctx.significant_coeff_flag[k]); })) {
      significant[num_sig++] = static_cast<uint8_t>(k);
      if (element(SyntaxId::last_significant_coeff_flag, static_cast<int32_t>(k),
                  [&] { return dec.decode_decision(ctx.last_significant_coeff_flag[k]); }))
        break;
    }
  }
  if (k + 1 == n_) significant[num_sig++] = static_cast<uint8_t>(n_ - 1);  // inferred (reached the end)
  const UegkParams level_params{coding_.k, profile::kLevelPrefixLength, false};
  const BinContexts prefix{ctx.abs_level_prefix, coding_.two_prefix_ctx ? 2u : 1u};
  for (uint32_t i = num_sig; i-- > 0;) {  // levels in reverse scan order, as in H.264
    const int32_t at = significant[i];
    const int64_t abs_minus1 = element(SyntaxId::abs_level_minus1, at, [&] { return decode_uegk(dec, prefix, level_params); });
    if (abs_minus1 >= 2 * profile::kMaxAbsLevel) {
      dec.fail(ErrorId::level_residual);
      return;
    }
    const int32_t mag = static_cast<int32_t>(abs_minus1 + 1);
    const int negative = element(SyntaxId::coeff_sign_flag, at, [&] { return dec.decode_bypass(); });
    residual[at] = negative ? -mag : mag;
  }
}

template <class S>
FAMC_INLINE_CALLS void DctRowDecoder::decode_row(S& s, DctContexts& ctx, int32_t* levels, RowSideInfo& info) {
  // The engine in a local variable for the row: its registers stay in machine registers (the context
  // stores through ctx could otherwise alias them).
  typename S::Bins dec = s.bins();
  int32_t residual[profile::kMaxDctLength];  // its first N entries are the row (N = n_ <= kMaxDctLength)
  for (uint32_t k = 0; k < n_; ++k) residual[k] = 0;
  info = {};
  parse_side_info(s, dec, ctx, info);
  if (dec.ok()) parse_coefficients(s, dec, ctx, residual);
  p_prev_ = info.p;
  if (!dec.ok())
    for (uint32_t k = 0; k < n_; ++k) residual[k] = 0;
  if (!history_.add_row(residual, info.p, info.f, levels))
    dec.fail(ErrorId::level_delta);
  s.bins() = dec;
}

template void DctRowDecoder::decode_row(detail::NoTrace::Section&, DctContexts&, int32_t*, RowSideInfo&);
template void DctRowDecoder::decode_row(detail::Trace::Section&, DctContexts&, int32_t*, RowSideInfo&);
template void DctRowDecoder::decode_row(detail::ParseTrace::Section&, DctContexts&, int32_t*, RowSideInfo&);

}  // namespace famc
