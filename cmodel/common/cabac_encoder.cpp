#include "common/cabac_encoder.h"

#include "common/cabac_tables.h"

namespace famc {

void CabacWriter::write_bit(uint32_t b) {
  byte_ = (byte_ << 1) | b;
  ++bits_;
  if (++byte_bits_ == 8) {
    out_.push_back(static_cast<uint8_t>(byte_));
    byte_ = 0;
    byte_bits_ = 0;
  }
}

void CabacWriter::put_bit(uint32_t b) {
  if (first_bit_) {
    first_bit_ = false;  // the first PutBit of a segment carries no information (clause 9.3.4.2)
  } else {
    write_bit(b);
  }
  for (; outstanding_ > 0; --outstanding_) write_bit(1 - b);
}

void CabacWriter::renorm() {
  while (range_ < 256) {
    if (low_ < 256) {
      put_bit(0);
    } else if (low_ >= 512) {
      low_ -= 512;
      put_bit(1);
    } else {
      low_ -= 256;
      ++outstanding_;
    }
    range_ <<= 1;
    low_ <<= 1;
  }
}

void CabacWriter::encode_decision(ContextModel& ctx, int bin) {
  ++counts_.regular;
  const uint32_t lps = kRangeTabLps[ctx.pStateIdx][(range_ >> 6) & 3];
  range_ -= lps;
  if (bin != ctx.valMPS) {
    low_ += range_;
    range_ = lps;
  }
  update_context(ctx, bin);
  renorm();
}

void CabacWriter::encode_bypass(int bin) {
  ++counts_.bypass;
  low_ <<= 1;
  if (bin) low_ += range_;
  if (low_ >= 1024) {
    put_bit(1);
    low_ -= 1024;
  } else if (low_ < 512) {
    put_bit(0);
  } else {
    low_ -= 512;
    ++outstanding_;
  }
}

void CabacWriter::encode_terminate(int bin) {
  ++counts_.terminate;
  range_ -= 2;
  if (!bin) {
    renorm();
    return;
  }
  // EncodeFlush (clause 9.3.4.5), then zero bits to the byte boundary.
  low_ += range_;
  range_ = 2;
  renorm();
  put_bit((low_ >> 9) & 1);
  write_bit((low_ >> 8) & 1);
  write_bit(1);  // ((low >> 7) & 3) | 1: the second bit is the stop bit
  while (byte_bits_ != 0) write_bit(0);
}

uint32_t bin_cost(const ContextModel& ctx, int bin) {
  return bin == ctx.valMPS ? kCostMps[ctx.pStateIdx] : kCostLps[ctx.pStateIdx];
}

void CabacRateEstimator::encode_decision(ContextModel& ctx, int bin) {
  ++counts_.regular;
  cost_ += bin_cost(ctx, bin);
  update_context(ctx, bin);
}

void CabacRateEstimator::encode_bypass(int) {
  ++counts_.bypass;
  cost_ += 1u << kCostFracBits;
}

// A terminate bin of value 0 costs about -log2(1 - 2/range) (negligible, taken as 0); the final one
// costs the flush, about 7 bits plus alignment, which a rate decision never depends on: counted as 0.
void CabacRateEstimator::encode_terminate(int) { ++counts_.terminate; }

}  // namespace famc
