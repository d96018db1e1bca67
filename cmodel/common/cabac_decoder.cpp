#include "common/cabac_decoder.h"

#include "common/cabac_tables.h"

namespace famc {

CabacDecoder::CabacDecoder(ByteSource& source) : source_(source) {
  offset_ = static_cast<uint16_t>(read_bits(9));
  if (ok() && offset_ >= 510) fail(ErrorId::init_offset);
}

uint32_t CabacDecoder::read_bits(int n) {
  while (cache_bits_ < n) {
    uint8_t byte = 0;
    if (!source_.next_byte(byte)) {
      fail(ErrorId::cabac_data_ended);
      byte = 0;  // zero bits from here on; the status tells the caller
    }
    ++bytes_read_;
    cache_ = (cache_ << 8) | byte;
    cache_bits_ += 8;
  }
  cache_bits_ -= n;
  const uint32_t bits = (cache_ >> cache_bits_) & ((1u << n) - 1);
  cache_ &= (1u << cache_bits_) - 1;
  return bits;
}

int CabacDecoder::decode_decision(ContextModel& ctx) {
  const ContextModel before = ctx;
  const uint32_t q = (range_ >> 6) & 3;
  const uint32_t lps = kRangeTabLps[ctx.pStateIdx][q];
  uint32_t range = range_ - lps;
  uint32_t offset = offset_;
  int bin;
  if (offset >= range) {  // LPS path
    bin = !ctx.valMPS;
    offset -= range;
    range = lps;
  } else {
    bin = ctx.valMPS;
  }
  update_context(ctx, bin);
  if (range < 256) {
    // RenormD in one step: the shift that brings range back to 256..510. range >= 2 here, so the
    // shift is 1..7 (clz of a 32-bit value in 2..255 is 24..30).
    const int shift = __builtin_clz(range) - 23;
    range <<= shift;
    offset = (offset << shift) | read_bits(shift);
  }
  range_ = static_cast<uint16_t>(range);
  offset_ = static_cast<uint16_t>(offset);
  if (observer_)
    observer_->on_bin({CabacBinTrace::regular, &ctx, before, ctx, bin, range_, offset_, state().bit_position});
  return bin;
}

int CabacDecoder::decode_bypass() {
  uint32_t offset = (static_cast<uint32_t>(offset_) << 1) | read_bits(1);
  int bin = 0;
  if (offset >= range_) {
    bin = 1;
    offset -= range_;
  }
  offset_ = static_cast<uint16_t>(offset);
  if (observer_)
    observer_->on_bin({CabacBinTrace::bypass, nullptr, {}, {}, bin, range_, offset_, state().bit_position});
  return bin;
}

int CabacDecoder::decode_terminate() {
  uint32_t range = range_ - 2u;
  uint32_t offset = offset_;
  if (offset >= range) {
    // No renormalisation after the terminating bin (clause 9.3.3.2.2.3): the last bit the engine read
    // is the final "1" bit written by the encoder's flush.
    range_ = static_cast<uint16_t>(range);
    if (observer_)
      observer_->on_bin({CabacBinTrace::terminate, nullptr, {}, {}, 1, range_, offset_, state().bit_position});
    return 1;
  }
  if (range < 256) {
    range <<= 1;
    offset = (offset << 1) | read_bits(1);
  }
  range_ = static_cast<uint16_t>(range);
  offset_ = static_cast<uint16_t>(offset);
  if (observer_)
    observer_->on_bin({CabacBinTrace::terminate, nullptr, {}, {}, 0, range_, offset_, state().bit_position});
  return 0;
}

void CabacDecoder::finish_segment() {
  if (cache_bits_ > 0 && read_bits(cache_bits_) != 0)
    fail(ErrorId::alignment);
}

}  // namespace famc
