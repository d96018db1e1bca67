// The CABAC arithmetic decoding engine of the golden decoder (ITU-T H.264 clause 9.3.1.2
// initialisation, 9.3.3.2 decoding: DecodeDecision, DecodeBypass, DecodeTerminate, RenormD), with a
// 9-bit codIRange and 9-bit codIOffset. The literal engine it is checked against, bin by bin, is
// common/cabac_decoder_ref.h.
//
// It decodes one CABAC segment held in memory. The bits of codIOffset and the next unread bits of
// the segment share one 64-bit window, refilled six bytes at a time, so a bin costs a table lookup,
// a compare and two shifts. It reads ahead only inside the segment's
// bytes and counts the bits it has consumed, so consumed_bytes() is the specification's count
// (every byte of which the engine has used at least one bit: docs/bitstream.md, "CABAC segment
// framing") whatever it has prefetched.
//
// Needing a bit past the end of the data is an error, not undefined behaviour: the engine supplies
// zero bits from there on and status() is StatusCode::truncated from the first bin that used one
// (sticky); every later call stays bounded. Callers test ok() at syntax-element boundaries.
//
// The decode functions are inline so that a syntax decoder that copies the engine into a local
// variable keeps its registers in machine registers across a row of bins.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/cabac_tables.h"
#include "common/context_model.h"
#include "common/status.h"

// A syntax decoder that holds the engine in a local variable (the DCT row decoder) is compiled with
// every call in it inlined (GCC and Clang: flatten), so that no call takes the local's address and the
// engine's registers stay in machine registers across its bins. Other compilers inline as they see
// fit; the result is the same. The bin decoders themselves are always inlined (a call per bin would
// cost more than the bin), and the likely path of a decision is marked for the compiler's layout.
#if defined(__GNUC__)
#define FAMC_INLINE_CALLS __attribute__((flatten))
#define FAMC_ALWAYS_INLINE __attribute__((always_inline)) inline
#define FAMC_LIKELY(x) __builtin_expect(!!(x), 1)
#else
#define FAMC_INLINE_CALLS
#define FAMC_ALWAYS_INLINE inline
#define FAMC_LIKELY(x) (x)
#endif

namespace famc {

namespace detail {
// The tables of cabac_tables.h arranged for the decoder, one 16-byte row per pStateIdx s, so that one
// load of the row gives everything a bin needs and no load waits for the bin's outcome: in bits
// 16q..16q+15 of lps, rangeTabLPS[s][q] (low byte) and the renormalisation shift after it (the
// standard's RenormD loop count); in bits 16(2 valMPS + lps)..+15 of next, the context after the bin
// (transIdxMPS / transIdxLPS and the MPS switch of pStateIdx 0) as pStateIdx | valMPS << 8.
struct CabacDecodeRow {
  uint64_t lps;
  uint64_t next;
};
struct CabacDecodeTable {
  CabacDecodeRow row[kNumCabacStates];
};
const CabacDecodeTable& cabac_decode_table();  // built on first use
}  // namespace detail

// The engine registers, as a hardware implementation would expose them for verification.
struct CabacDecoderState {
  uint16_t codIRange;    // 9 bits, 256..510 between bins
  uint16_t codIOffset;   // 9 bits, < codIRange between bins
  uint64_t bit_position; // bits consumed from the start of the segment
};

class CabacDecoder {
 public:
  // Starts on the `size` bytes at `data` (clause 9.3.1.2: codIRange = 510, codIOffset = the first
  // 9 bits). `size` may be smaller than the segment's byte count when the data ends early: the engine
  // then reports truncated where it needs the first missing bit. Precondition: the bytes stay valid
  // and unchanged while the engine is used. A first codIOffset of 510 or 511 is corrupt.
  CabacDecoder(const uint8_t* data, size_t size);

  int decode_decision(ContextModel& ctx);  // regular bin
  // The engine is a value: a syntax decoder may run a string of bins on a copy of it and of their
  // context (in machine registers) and assign them back (common/binarization.h).
  static constexpr bool kRunsOnCopies = true;
  int decode_bypass();                     // equiprobable bin
  int decode_terminate();                  // returns 1 at the end of the coded data
  // After decode_terminate() returned 1: consumes the remaining bits of the current byte, which must
  // be zero (byte alignment of a famc CABAC segment).
  void finish_segment();

  bool ok() const { return status_.ok() && !past_end(); }
  Status status() const { return status_.ok() && past_end() ? Status::of(ErrorId::cabac_data_ended) : status_; }
  // Records a syntax-level error found by a caller (the first error wins, truncation included).
  void fail(ErrorId error) {
    if (ok()) status_ = Status::of(error);
  }
  uint64_t bit_position() const { return 8 * uint64_t{pos_} - static_cast<uint64_t>(bits_); }
  // Bytes of which at least one bit was consumed (after finish_segment: the whole segment).
  uint64_t consumed_bytes() const { return (bit_position() + 7) / 8; }
  CabacDecoderState state() const {
    return {static_cast<uint16_t>(range_), static_cast<uint16_t>(value_ >> kOffsetShift), bit_position()};
  }

 private:
  // codIOffset is bits 62..54 of value_; below it the next bits_ unconsumed bits of the segment. Bit
  // 63 stays 0, so that the sign of a difference of two window values is the decision.
  static constexpr int kOffsetShift = 54;

  // Bits consumed beyond the available data (they were supplied as zeros).
  bool past_end() const { return bit_position() > 8 * uint64_t{size_}; }
  // Called when a renormalisation consumed more bits than the window held (bits_ < 0), or before a
  // bypass bin needs the next bit (bits_ == 0): loads the missing bits and the following ones, up to
  // 39..46 bits below codIOffset.
  void refill();

  const detail::CabacDecodeTable* table_;
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;       // bytes loaded into the window; past size_ counts zero bytes supplied
  uint64_t value_ = 0;
  int bits_ = -9;        // the 9 bits of the first codIOffset are consumed but not loaded yet
  uint32_t range_ = 510;
  Status status_;
};


inline CabacDecoder::CabacDecoder(const uint8_t* data, size_t size)
    : table_(&detail::cabac_decode_table()), data_(data), size_(size) {
  refill();
  if (ok() && (value_ >> kOffsetShift) >= 510) fail(ErrorId::init_offset);
}

inline void CabacDecoder::refill() {
  if (pos_ + 8 <= size_) {
    // Six whole bytes (of an eight-byte big-endian load), most significant first; their first bit
    // lands right below the bits_ valid ones (bits_ is -9..0 here, so nothing reaches bit 63).
    const uint8_t* p = data_ + pos_;
    const uint64_t w = uint64_t{p[0]} << 56 | uint64_t{p[1]} << 48 | uint64_t{p[2]} << 40 | uint64_t{p[3]} << 32 |
                       uint64_t{p[4]} << 24 | uint64_t{p[5]} << 16 | uint64_t{p[6]} << 8 | uint64_t{p[7]};
    value_ |= (w >> 16) << (6 - bits_);
    pos_ += 6;
    bits_ += 48;
    return;
  }
  while (bits_ <= 38) {  // the segment's last bytes, then zeros
    const uint64_t byte = pos_ < size_ ? data_[pos_] : 0;
    ++pos_;
    value_ |= byte << (46 - bits_);
    bits_ += 8;
  }
}

FAMC_ALWAYS_INLINE int CabacDecoder::decode_decision(ContextModel& ctx) {
  const uint32_t mps = ctx.valMPS;
  const detail::CabacDecodeRow& row = table_->row[ctx.pStateIdx];
  // rangeTabLPS[state][(codIRange >> 6) & 3] with its renormalisation shift, and the two contexts the
  // bin can leave: all from the row, loaded before codIRange and the outcome are known.
  const uint32_t entry = static_cast<uint32_t>(row.lps >> ((range_ >> 2) & 48));
  const uint64_t next = row.next >> (32 * mps);
  const uint32_t lps = entry & 255;
  const uint32_t mps_range = range_ - lps;
  const uint64_t scaled = uint64_t{mps_range} << kOffsetShift;
  // A branch on the outcome (the MPS path is the likely one): when it is predicted, the next bin's
  // context and codIRange are known before the compare that decides it, so consecutive bins overlap
  // (a branch-free select would chain every bin to the one before it through the compare).
  uint32_t shift, is_lps;
  if (FAMC_LIKELY(value_ < scaled)) {
    is_lps = 0;
    shift = (mps_range >> 8) ^ 1;  // after an MPS codIRange >= 128 needs at most one doubling
    range_ = mps_range << shift;
  } else {
    is_lps = 1;
    value_ -= scaled;
    shift = (entry >> 8) & 7;
    range_ = lps << shift;
  }
  const uint32_t after = static_cast<uint32_t>(next >> (16 * is_lps));
  ctx.pStateIdx = static_cast<uint8_t>(after);
  ctx.valMPS = static_cast<uint8_t>(after >> 8);
  value_ <<= shift;
  bits_ -= static_cast<int>(shift);
  if (bits_ < 0) refill();
  return static_cast<int>(mps ^ is_lps);
}

FAMC_ALWAYS_INLINE int CabacDecoder::decode_bypass() {
  // (codIOffset << 1) | bit is the window read one bit lower: compare it with codIRange there. The
  // bit must be in the window.
  if (bits_ == 0) refill();
  const uint64_t scaled = uint64_t{range_} << (kOffsetShift - 1);
  const bool bin = value_ >= scaled;
  value_ -= bin ? scaled : 0;
  value_ <<= 1;
  --bits_;
  return bin;
}

FAMC_ALWAYS_INLINE int CabacDecoder::decode_terminate() {
  range_ -= 2;
  const uint64_t scaled = uint64_t{range_} << kOffsetShift;
  // No renormalisation after a terminating bin of 1 (clause 9.3.3.2.2.3): the last bit the engine
  // used is the final "1" bit written by the encoder's flush.
  if (value_ >= scaled) return 1;
  if (range_ < 256) {
    range_ <<= 1;
    value_ <<= 1;
    if (--bits_ < 0) refill();
  }
  return 0;
}

}  // namespace famc
