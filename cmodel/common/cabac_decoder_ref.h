// The reference CABAC decoding engine: the engine of docs/cabac.md written as the specification
// states it (ITU-T H.264 clause 9.3.1.2 initialisation, 9.3.3.2 DecodeDecision, DecodeBypass,
// DecodeTerminate, RenormD in one step), reading its input through a ByteSource one byte at a time,
// only when it first needs one of that byte's bits. It is the reference the fast engine
// (common/cabac_decoder.h) is checked against bin by bin (tests/common/test_engine.cpp) and the
// baseline of bench/bench_cabac; the golden decoder uses the fast engine.
//
// Reading past the end of the data records StatusCode::truncated (sticky) and supplies zero bits,
// exactly as the fast engine does.
#pragma once

#include <cstdint>

#include "common/byte_source.h"
#include "common/cabac_decoder.h"
#include "common/context_model.h"
#include "common/status.h"

namespace famc {

class CabacDecoderRef {
 public:
  // Reads the first 9 bits (clause 9.3.1.2). Precondition: `source` outlives the decoder.
  // A first codIOffset of 510 or 511 is a corrupt stream (the standard forbids it).
  explicit CabacDecoderRef(ByteSource& source);

  int decode_decision(ContextModel& ctx);  // regular bin
  int decode_bypass();                     // equiprobable bin
  int decode_terminate();                  // returns 1 at the end of the coded data
  // After decode_terminate() returned 1: consumes the remaining bits of the current byte, which must
  // be zero.
  void finish_segment();

  bool ok() const { return status_.ok(); }
  Status status() const { return status_; }
  void fail(ErrorId error) {
    if (status_.ok()) status_ = Status::of(error);
  }
  CabacDecoderState state() const { return {range_, offset_, bytes_read_ * 8 - cache_bits_}; }

 private:
  uint32_t read_bits(int n);  // n <= 24

  ByteSource& source_;
  uint16_t range_ = 510;
  uint16_t offset_ = 0;
  uint32_t cache_ = 0;     // not yet consumed bits, right-aligned
  int cache_bits_ = 0;     // how many (0..31)
  uint64_t bytes_read_ = 0;
  Status status_;
};

}  // namespace famc
