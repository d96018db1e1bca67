// The CABAC arithmetic decoding engine (ITU-T H.264 clause 9.3.1.2 initialisation, 9.3.3.2 decoding:
// DecodeDecision, DecodeBypass, DecodeTerminate, RenormD), with a 9-bit codIRange and 9-bit codIOffset.
//
// Input arrives through a ByteSource, one byte when the engine first needs one of its bits; the engine
// never reads ahead, so after a terminating bin it has consumed exactly the bytes of its segment.
// Reading past the end of the data is an error, not undefined behaviour: the engine records
// StatusCode::truncated (sticky), supplies zero bits from then on, and every later call stays bounded.
// Callers test ok() at syntax-element boundaries.
#pragma once

#include <cstdint>

#include "common/byte_source.h"
#include "common/context_model.h"
#include "common/status.h"

namespace famc {

// The engine registers, as a hardware implementation would expose them for verification.
struct CabacDecoderState {
  uint16_t codIRange;    // 9 bits, 256..510 between bins
  uint16_t codIOffset;   // 9 bits, < codIRange between bins
  uint64_t bit_position; // bits consumed from the start of the source
};

// Optional bin observer (traces and conformance dumps, cmodel/dec/decoder_observer.h): told about
// every bin after it is decoded. Without one (the default) each bin costs one null-pointer test, and
// an observer never changes what is decoded.
struct CabacBinTrace {
  enum Kind : uint8_t { regular = 0, bypass = 1, terminate = 2 };
  Kind kind;
  const ContextModel* ctx;    // the context of a regular bin, else nullptr
  ContextModel before, after; // its state before and after the update (regular bins)
  int bin;
  uint16_t codIRange, codIOffset;  // after the bin (after renormalisation)
  uint64_t bit_position;           // bits consumed after the bin
};

class CabacBinObserver {
 public:
  virtual ~CabacBinObserver() = default;
  virtual void on_bin(const CabacBinTrace& bin) = 0;
};

class CabacDecoder {
 public:
  // Reads the first 9 bits (clause 9.3.1.2). Precondition: `source` outlives the decoder.
  // A first codIOffset of 510 or 511 is a corrupt stream (the standard forbids it).
  explicit CabacDecoder(ByteSource& source);

  int decode_decision(ContextModel& ctx);  // regular bin
  int decode_bypass();                     // equiprobable bin
  int decode_terminate();                  // returns 1 at the end of the coded data
  // After decode_terminate() returned 1: consumes the remaining bits of the current byte, which must
  // be zero (byte alignment of a famc CABAC segment).
  void finish_segment();

  bool ok() const { return status_.ok(); }
  Status status() const { return status_; }
  // Records a syntax-level error found by a caller (the first error wins).
  void fail(ErrorId error) {
    if (status_.ok()) status_ = Status::of(error);
  }
  void set_bin_observer(CabacBinObserver* observer) { observer_ = observer; }
  CabacDecoderState state() const {
    return {range_, offset_, bytes_read_ * 8 - cache_bits_};
  }

 private:
  uint32_t read_bits(int n);  // n <= 24

  ByteSource& source_;
  uint16_t range_ = 510;
  uint16_t offset_ = 0;
  uint32_t cache_ = 0;     // not yet consumed bits, right-aligned
  int cache_bits_ = 0;     // how many (0..31)
  uint64_t bytes_read_ = 0;
  Status status_;
  CabacBinObserver* observer_ = nullptr;
};

}  // namespace famc
