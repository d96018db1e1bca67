// The CABAC encoder side, on one interface with two back ends:
//  - CabacWriter: the arithmetic encoding engine of ITU-T H.264 clause 9.3.4.2 (EncodeDecision,
//    RenormE, PutBit with outstanding bits, EncodeBypass, EncodeTerminate, EncodeFlush), writing bytes;
//  - CabacRateEstimator: no bits, only the cost of the same bins in 2^-15 bit units, under the same
//    context models, which it adapts exactly as the writer does.
// The encoder's rate decisions therefore use the very context states the writer will code with.
// Snapshot and restore of context states: ContextSet / ContextModel are value types (copy, assign back).
#pragma once

#include <cstdint>
#include <vector>

#include "common/context_model.h"

namespace famc {

// Bin counts kept by every back end (the cost of a decoder is mostly a function of these).
struct BinCounts {
  uint64_t regular = 0;
  uint64_t bypass = 0;
  uint64_t terminate = 0;
};

class BinEncoder {
 public:
  virtual ~BinEncoder() = default;
  virtual void encode_decision(ContextModel& ctx, int bin) = 0;
  virtual void encode_bypass(int bin) = 0;
  virtual void encode_terminate(int bin) = 0;
  const BinCounts& bin_counts() const { return counts_; }

 protected:
  BinCounts counts_;
};

class CabacWriter final : public BinEncoder {
 public:
  // Bytes are appended to `out`. Precondition: `out` outlives the writer.
  explicit CabacWriter(std::vector<uint8_t>& out) : out_(out) {}

  void encode_decision(ContextModel& ctx, int bin) override;
  void encode_bypass(int bin) override;
  // encode_terminate(1) flushes (EncodeFlush) and pads to a byte boundary with zero bits: the segment
  // is complete; no further bins may be coded with this writer.
  void encode_terminate(int bin) override;

  // Bits written so far, counting the outstanding bits not yet resolved (so it is the coded length
  // at any point, up to the few bits the flush adds).
  uint64_t bits_written() const { return bits_ + outstanding_; }

 private:
  void renorm();
  void put_bit(uint32_t b);
  void write_bit(uint32_t b);

  std::vector<uint8_t>& out_;
  uint32_t low_ = 0;      // codILow: 10 bits
  uint32_t range_ = 510;  // codIRange: 9 bits
  bool first_bit_ = true;
  uint64_t outstanding_ = 0;
  uint64_t bits_ = 0;
  uint32_t byte_ = 0;  // bits of the byte being assembled
  int byte_bits_ = 0;
};

class CabacRateEstimator final : public BinEncoder {
 public:
  void encode_decision(ContextModel& ctx, int bin) override;
  void encode_bypass(int bin) override;
  void encode_terminate(int bin) override;

  // Accumulated cost in 2^-15 bit (Q15, see kCostFracBits).
  uint64_t cost() const { return cost_; }
  void reset_cost() { cost_ = 0; }

 private:
  uint64_t cost_ = 0;
};

// Q15 cost of one regular bin in the given state (no update).
uint32_t bin_cost(const ContextModel& ctx, int bin);

}  // namespace famc
