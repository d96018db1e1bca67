#include "common/range_coder.h"

namespace famc {

// --- Range encoder (carry propagation through a cached byte and pending 0xFF bytes). ---------------
void RangeEncoder::shift_low() {
  if (low_ < 0xFF000000u || low_ > 0xFFFFFFFFu) {
    const uint8_t carry = static_cast<uint8_t>(low_ >> 32);
    uint8_t byte = cache_;
    do {
      out_.push_back(static_cast<uint8_t>(byte + carry));
      byte = 0xFF;
    } while (--cache_size_ != 0);
    cache_ = static_cast<uint8_t>(low_ >> 24);
  }
  ++cache_size_;
  low_ = (low_ & 0x00FFFFFFu) << 8;
}

void RangeEncoder::encode(uint32_t cum, uint32_t freq, uint32_t total) {
  const uint32_t r = range_ / total;
  low_ += uint64_t{r} * cum;
  range_ = r * freq;
  while (range_ < (1u << 24)) {
    range_ <<= 8;
    shift_low();
  }
}

void RangeEncoder::encode_bits(uint32_t value, int nbits) { encode(value, 1, 1u << nbits); }

void RangeEncoder::finish() {
  for (int i = 0; i < 5; ++i) shift_low();
}

// --- Range decoder. --------------------------------------------------------------------------------
RangeDecoder::RangeDecoder(ByteSource& src) : src_(src) {
  if (next() != 0) fail(ErrorId::nary_first_byte);
  for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next();
}

uint8_t RangeDecoder::next() {
  uint8_t b = 0;
  if (!src_.next_byte(b)) {
    fail(ErrorId::nary_data_ended);
    return 0;
  }
  return b;
}

uint32_t RangeDecoder::peek(uint32_t total) {
  total_ = total;
  range_ /= total;
  const uint32_t v = code_ / range_;
  return v < total ? v : total - 1;  // only a corrupt stream can give total or more
}

void RangeDecoder::consume(uint32_t cum, uint32_t freq) {
  code_ -= cum * range_;
  range_ *= freq;
  while (range_ < (1u << 24)) {
    range_ <<= 8;
    code_ = (code_ << 8) | next();
  }
}

uint32_t RangeDecoder::decode_bits(int nbits) {
  const uint32_t v = peek(1u << nbits);
  consume(v, 1);
  return v;
}

// --- Adaptive model with escape. -------------------------------------------------------------------
uint32_t AdaptiveSymbolModel::prefix(size_t n) const {
  uint32_t s = 0;
  for (size_t i = n; i > 0; i -= i & (~i + 1)) s += tree_[i];
  return s;
}

size_t AdaptiveSymbolModel::find(uint32_t cum) const {
  size_t pos = 0;
  size_t step = 1;
  while (step * 2 <= values_.size()) step *= 2;
  for (; step > 0; step /= 2) {
    if (pos + step <= values_.size() && tree_[pos + step] <= cum) {
      pos += step;
      cum -= tree_[pos];
    }
  }
  return pos;  // 0-based symbol index
}

void AdaptiveSymbolModel::add(size_t i, int64_t delta) {
  for (size_t j = i + 1; j < tree_.size(); j += j & (~j + 1)) tree_[j] = static_cast<uint32_t>(tree_[j] + delta);
}

void AdaptiveSymbolModel::bump(size_t i) {
  counts_[i] += kIncrement;
  add(i, kIncrement);
  symbol_total_ += kIncrement;
  if (symbol_total_ + kEscape <= kMaxTotal) return;
  symbol_total_ = 0;
  tree_.assign(values_.size() + 1, 0);
  for (size_t j = 0; j < counts_.size(); ++j) {
    counts_[j] = (counts_[j] + 1) / 2;
    symbol_total_ += counts_[j];
    add(j, counts_[j]);
  }
}

void AdaptiveSymbolModel::append(int32_t value) {
  index_.emplace(value, static_cast<uint32_t>(values_.size()));
  values_.push_back(value);
  counts_.push_back(0);
  // The new tree node covers symbols (j - lowbit(j), j] (1-based); those below j are in place.
  const size_t j = values_.size();
  tree_.resize(j + 1, 0);
  tree_[j] = 0;
  for (size_t k = j - (j & (~j + 1)); k + 1 < j; ++k) tree_[j] += counts_[k];
  bump(j - 1);
}

namespace {
uint32_t zigzag(int32_t v) { return v < 0 ? 2u * static_cast<uint32_t>(-int64_t{v}) - 1 : 2u * static_cast<uint32_t>(v); }
int32_t unzigzag(uint32_t u) { return (u & 1) ? -static_cast<int32_t>((u + 1) / 2) : static_cast<int32_t>(u / 2); }
}  // namespace

void AdaptiveSymbolModel::encode(RangeEncoder& enc, int32_t value) {
  const uint32_t total = symbol_total_ + kEscape;
  auto it = index_.find(value);
  if (it != index_.end()) {
    enc.encode(prefix(it->second), counts_[it->second], total);
    bump(it->second);
    return;
  }
  enc.encode(symbol_total_, kEscape, total);
  // The value in Exp-Golomb order 0 of its zigzag map: prefix of ones, a zero, then the suffix bits.
  const uint64_t u = uint64_t{zigzag(value)} + 1;
  int len = 0;
  while ((u >> (len + 1)) != 0) ++len;
  for (int i = 0; i < len; ++i) enc.encode_bits(1, 1);
  enc.encode_bits(0, 1);
  for (int i = len; i > 0;) {
    const int n = i > 16 ? 16 : i;
    i -= n;
    enc.encode_bits(static_cast<uint32_t>((u >> i) & ((1u << n) - 1)), n);
  }
  append(value);
}

int32_t AdaptiveSymbolModel::decode(RangeDecoder& dec, uint32_t max_symbols) {
  const uint32_t total = symbol_total_ + kEscape;
  const uint32_t cum = dec.peek(total);
  if (cum < symbol_total_) {
    const size_t i = find(cum);
    dec.consume(prefix(i), counts_[i]);
    bump(i);
    return values_[i];
  }
  dec.consume(symbol_total_, kEscape);
  int len = 0;
  while (dec.decode_bits(1)) {
    if (++len > 31 || !dec.ok()) {
      dec.fail(ErrorId::nary_escape_length);
      return 0;
    }
  }
  uint64_t u = 1;
  for (int i = len; i > 0;) {
    const int n = i > 16 ? 16 : i;
    i -= n;
    u = (u << n) | dec.decode_bits(n);
  }
  const uint64_t z = u - 1;
  if (z >= (uint64_t{1} << 31)) {
    dec.fail(ErrorId::nary_escape_range);
    return 0;
  }
  const int32_t value = unzigzag(static_cast<uint32_t>(z));
  if (index_.count(value)) {
    dec.fail(ErrorId::nary_escape_known);
    return 0;
  }
  if (values_.size() >= max_symbols) {
    dec.fail(ErrorId::nary_alphabet);
    return 0;
  }
  append(value);
  return value;
}

}  // namespace famc
