// A decoder sink for the fuzz targets: it touches every decoded position, so that the sanitizers see
// any uninitialised or out-of-bounds result, and sums them, so that two decodes can be compared.
#pragma once

#include "dec/decoder.h"

namespace famc_fuzz {

class ChecksumSink final : public famc::DecoderSink {
 public:
  void on_segment(const famc::SegmentOutput& s) override {
    for (const auto& p : s.positions) checksum += p[0] ^ p[1] ^ p[2];
  }
  unsigned checksum = 0;
};

}  // namespace famc_fuzz
