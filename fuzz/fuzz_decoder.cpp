// The golden decoder on arbitrary bytes: it must return a status for every input, never crash, read
// out of bounds or hang. Each input is decoded three times: plainly, with an observer (the hooks of
// famc trace, the stage dumps and famc efficiency), which must change nothing and must report every
// regular bin with a context of the global numbering and every element with a name, and with the
// segment-parallel decode on 2 threads, which must give the same status and output. Seed corpus: the
// conformance vectors and the frozen streams.
#include <cstddef>
#include <cstdint>

#include "codec/parallel_decode.h"
#include "dec/decoder.h"
#include "dec/decoder_observer.h"

namespace {
// Touches every output so that the sanitizers see any uninitialised or out-of-bounds result.
class Sink final : public famc::DecoderSink {
 public:
  void on_segment(const famc::SegmentOutput& s) override {
    for (const auto& p : s.positions) checksum += p[0] ^ p[1] ^ p[2];
  }
  unsigned checksum = 0;
};

class CheckingObserver final : public famc::DecoderObserver {
 public:
  void on_section(const famc::SectionEvent& s) override { last_bit_ = s.byte_offset * 8; }
  void on_syntax(const famc::SyntaxEvent& e) override {
    if (famc::syntax_name(e.id) == nullptr) __builtin_trap();
  }
  void on_bin(const famc::BinEvent& b) override {
    const bool regular = b.kind == famc::BinKind::regular;
    if (regular ? b.ctx < 0 || b.ctx >= famc::kNumTracedContexts : b.ctx != -1) __builtin_trap();
    if (b.bit_position < last_bit_) __builtin_trap();  // positions never go back within a section
    last_bit_ = b.bit_position;
  }

 private:
  uint64_t last_bit_ = 0;
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::MemoryByteSource src(data, size);
  Sink sink;
  const famc::Status st = famc::decode_stream(src, sink);
  if (st.message == nullptr) __builtin_trap();  // every status carries a message

  famc::MemoryByteSource again(data, size);
  Sink observed;
  CheckingObserver observer;
  const famc::Status st2 = famc::decode_stream(again, observed, &observer);
  if (st2.code != st.code || observed.checksum != sink.checksum) __builtin_trap();

  famc::MemoryByteSource third(data, size);
  Sink parallel;
  const famc::Status st3 = famc::decode_stream_parallel(third, parallel, 2);
  if (st3.code != st.code || st3.error != st.error || parallel.checksum != sink.checksum) __builtin_trap();
  return 0;
}
