// A decoder sink for the benchmarks: touches every decoded coordinate once (xor), nothing else, so
// that the decoder's output is used but costs next to nothing.
#pragma once

#include <cstdint>

#include "dec/decoder.h"

namespace famc::bench {

class TouchSink final : public DecoderSink {
 public:
  void on_imesh(const ImeshOutput& im) override {
    for (const auto& p : im.positions) acc ^= static_cast<uint32_t>(p[0] ^ p[1] ^ p[2]);
  }
  void on_segment(const SegmentOutput& s) override {
    for (const auto& p : s.positions) acc ^= static_cast<uint32_t>(p[0] ^ p[1] ^ p[2]);
  }
  uint32_t acc = 0;
};

}  // namespace famc::bench
