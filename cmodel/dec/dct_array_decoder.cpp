#include "dec/dct_array_decoder.h"

#include "common/binarization.h"
#include "common/delta_prediction.h"
#include "dec/section_tracer.h"

namespace famc {

uint64_t DctArrayDecoder::mark() const { return tracer_ ? tracer_->mark() : 0; }

void DctArrayDecoder::report(SyntaxId id, int32_t k, int64_t value, uint64_t mark) const {
  if (tracer_) tracer_->element(id, array_id_, static_cast<int32_t>(history_.rows()), k, value, mark);
}

DctArrayDecoder::DctArrayDecoder(int log2n, int f_shift, LevelCoding coding)
    : n_(1u << log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)),
      coding_(coding), f_pred_(f_max_), history_(1u << log2n) {}

void DctArrayDecoder::parse_side_info(CabacDecoder& dec, DctContexts& ctx, DctRowSyntax& s) {
  uint64_t m = mark();
  s.skip_flag = dec.decode_decision(ctx.skip_flag);
  report(SyntaxId::skip_flag, -1, s.skip_flag, m);
  if (s.skip_flag) {
    s.p = p_prev_;
    s.f = f_pred_;
    return;
  }
  const UegkParams ueg0{0, kSideInfoUcoff, false};
  m = mark();
  const int64_t p = decode_uegk(dec, {ctx.p_prefix, 2}, ueg0);
  report(SyntaxId::p, -1, p, m);
  const uint32_t p_limit = history_.rows() < profile::kMaxDeltaOffset ? history_.rows() : profile::kMaxDeltaOffset;
  if (p > p_limit) {
    dec.fail(ErrorId::delta_offset);
    return;
  }
  s.p = static_cast<uint32_t>(p);
  s.f = f_pred_;
  if (s.p == 0) return;
  m = mark();
  const int64_t dimres_abs = decode_uegk(dec, {ctx.dimres_prefix, 2}, ueg0);
  report(SyntaxId::abs_dim_res, -1, dimres_abs, m);
  if (dimres_abs > static_cast<int64_t>(f_max_)) {
    dec.fail(ErrorId::dimres_range);
    return;
  }
  if (dimres_abs != 0) {
    const uint32_t mag = static_cast<uint32_t>(dimres_abs);
    const DimResSign opt = dimres_sign_options(f_pred_, mag, f_shift_, f_max_);
    bool negative;
    if (opt.pos_admissible && opt.neg_admissible) {
      m = mark();
      negative = dec.decode_bypass();
      report(SyntaxId::dim_res_sign, -1, negative, m);
    } else if (opt.pos_admissible || opt.neg_admissible) {
      negative = opt.neg_admissible;  // the sign is inferred
    } else {
      dec.fail(ErrorId::dimres_sign);
      return;
    }
    const uint32_t delta = mag << f_shift_;
    s.f = negative ? f_pred_ - delta : f_pred_ + delta;
  }
  f_pred_ = s.f;
}

void DctArrayDecoder::parse_coefficients(CabacDecoder& dec, DctContexts& ctx, DctRowSyntax& s) {
  uint64_t m = mark();
  s.coded_block_flag = dec.decode_decision(ctx.coded_block_flag);
  report(SyntaxId::coded_block_flag, -1, s.coded_block_flag, m);
  if (!s.coded_block_flag) return;
  uint8_t significant[profile::kMaxDctLength];
  uint32_t num_sig = 0;
  uint32_t k = 0;
  for (; k + 1 < n_; ++k) {
    m = mark();
    const int sig = dec.decode_decision(ctx.significant_coeff_flag[k]);
    report(SyntaxId::significant_coeff_flag, static_cast<int32_t>(k), sig, m);
    if (sig) {
      significant[num_sig++] = static_cast<uint8_t>(k);
      m = mark();
      const int last = dec.decode_decision(ctx.last_significant_coeff_flag[k]);
      report(SyntaxId::last_significant_coeff_flag, static_cast<int32_t>(k), last, m);
      if (last) break;
    }
  }
  if (k + 1 == n_) significant[num_sig++] = static_cast<uint8_t>(n_ - 1);  // inferred (reached the end)
  const UegkParams level_params{coding_.k, profile::kLevelPrefixLength, false};
  const BinContexts prefix{ctx.abs_level_prefix, coding_.two_prefix_ctx ? 2u : 1u};
  for (uint32_t i = num_sig; i-- > 0;) {  // levels in reverse scan order, as in H.264
    m = mark();
    const int64_t abs_minus1 = decode_uegk(dec, prefix, level_params);
    report(SyntaxId::abs_level_minus1, significant[i], abs_minus1, m);
    if (abs_minus1 >= 2 * profile::kMaxAbsLevel) {
      dec.fail(ErrorId::level_residual);
      return;
    }
    const int32_t mag = static_cast<int32_t>(abs_minus1 + 1);
    m = mark();
    const int negative = dec.decode_bypass();
    report(SyntaxId::coeff_sign_flag, significant[i], negative, m);
    s.residual[significant[i]] = negative ? -mag : mag;
  }
}

void DctArrayDecoder::decode_row(CabacDecoder& dec, DctContexts& ctx, int32_t* levels, DctRowSyntax* syntax) {
  DctRowSyntax local;
  DctRowSyntax& s = syntax ? *syntax : local;
  s = DctRowSyntax{};
  parse_side_info(dec, ctx, s);
  if (dec.ok()) parse_coefficients(dec, ctx, s);
  p_prev_ = s.p;
  if (!dec.ok())
    for (uint32_t k = 0; k < n_; ++k) s.residual[k] = 0;
  if (!history_.add_row(s.residual, s.p, s.f, levels))
    dec.fail(ErrorId::level_delta);
}

}  // namespace famc
