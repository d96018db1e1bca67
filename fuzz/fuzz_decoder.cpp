// The golden decoder on arbitrary bytes: it must return a status for every input, never crash, read
// out of bounds or hang. Seed corpus: the conformance vectors and the frozen streams.
#include <cstddef>
#include <cstdint>

#include "dec/decoder.h"

namespace {
// Touches every output so that the sanitizers see any uninitialised or out-of-bounds result.
class Sink final : public famc::DecoderSink {
 public:
  void on_segment(const famc::SegmentOutput& s) override {
    for (const auto& p : s.positions) checksum += p[0] ^ p[1] ^ p[2];
  }
  unsigned checksum = 0;
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::MemoryByteSource src(data, size);
  Sink sink;
  const famc::Status st = famc::decode_stream(src, sink);
  if (st.message == nullptr) __builtin_trap();  // every status carries a message
  return 0;
}
