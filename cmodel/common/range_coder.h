// The N-ary (multi-symbol) adaptive arithmetic coder of famc's `nary` configuration: the baseline the
// paper compares CABAC against (the original FAMC's "N-ary arithmetic coder with an a priori unknown
// maximum alphabet size"). Software only (C model); the HLS model and the RTL decode coder2/coder3.
//
// Engine: a 32-bit range coder with carry propagation (the scheme of LZMA's range coder): the encoder
// keeps a 33-bit low, a 32-bit range, a cached byte and a count of pending 0xFF bytes; normalisation
// when range < 2^24. The decoder reads 5 bytes at the start and one per normalisation shift, so it
// consumes exactly the bytes the encoder wrote (the first is always 0).
//
// Model: AdaptiveSymbolModel, the frequency counts of the values seen so far plus an escape symbol.
// A value not yet in the model is coded as the escape followed by the value itself (signed Exp-Golomb
// of order 0 in equiprobable bits), and then added; the alphabet grows as needed. Counts grow by 24 per
// occurrence and are halved (rounding up) when the total passes 2^16; the escape keeps a count of 8.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/byte_source.h"
#include "common/status.h"

namespace famc {

class RangeEncoder {
 public:
  explicit RangeEncoder(std::vector<uint8_t>& out) : out_(out) {}
  // Codes the interval [cum, cum + freq) of total. Preconditions: freq >= 1, cum + freq <= total <= 2^16.
  void encode(uint32_t cum, uint32_t freq, uint32_t total);
  void encode_bits(uint32_t value, int nbits);  // equiprobable bits, MSB first, nbits <= 16
  void finish();                                // flushes: the section is complete
  uint64_t bytes_written() const { return out_.size() + cache_size_; }

 private:
  void shift_low();
  std::vector<uint8_t>& out_;
  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t cache_size_ = 1;
};

class RangeDecoder {
 public:
  explicit RangeDecoder(ByteSource& src);
  // The cumulative count the next symbol falls in, for a model of `total`; then consume(cum, freq).
  uint32_t peek(uint32_t total);
  void consume(uint32_t cum, uint32_t freq);
  uint32_t decode_bits(int nbits);
  bool ok() const { return status_.ok(); }
  Status status() const { return status_; }
  void fail(ErrorId error) {
    if (status_.ok()) status_ = Status::of(error);
  }

 private:
  uint8_t next();
  ByteSource& src_;
  uint32_t range_ = 0xFFFFFFFFu;
  uint32_t code_ = 0;
  uint32_t total_ = 1;  // of the last peek
  Status status_;
};

// Symbols are kept in order of first appearance; a Fenwick tree over their counts gives cumulative
// counts and the symbol of a cumulative count in O(log n). The escape sits above all symbols.
class AdaptiveSymbolModel {
 public:
  void encode(RangeEncoder& enc, int32_t value);
  // Fails (corrupt) on an escaped value already in the model, or on an escaped value whose magnitude
  // is 2^30 or more; max_symbols bounds the alphabet (profile_violation past it).
  int32_t decode(RangeDecoder& dec, uint32_t max_symbols = 1u << 18);
  size_t alphabet_size() const { return values_.size(); }

 private:
  static constexpr uint32_t kIncrement = 24, kEscape = 8, kMaxTotal = 1u << 16;
  uint32_t prefix(size_t n) const;   // sum of counts of symbols 0..n-1
  size_t find(uint32_t cum) const;   // the symbol whose interval holds cum
  void add(size_t i, int64_t delta);
  void bump(size_t i);               // count of symbol i += kIncrement, halving all when needed
  void append(int32_t value);        // a new symbol, counted once
  std::vector<int32_t> values_;
  std::vector<uint32_t> counts_;
  std::vector<uint32_t> tree_;       // Fenwick tree of counts_, 1-based
  std::unordered_map<int32_t, uint32_t> index_;
  uint32_t symbol_total_ = 0;
};

}  // namespace famc
