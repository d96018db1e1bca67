// The golden decoder on arbitrary bytes: it must return a status for every input, never crash, read
// out of bounds or hang. Each input is decoded twice: plainly, and with an observer (the hooks of famc
// trace, the stage dumps and famc efficiency), which must change nothing and must report every regular
// bin with a context of the global numbering and every element with a name. The segment-parallel
// decode has its own target (fuzz_parallel_decode.cpp): its threads would cost this one ten times its
// speed. Mutations are structure-aware (stream_mutator.h).
#include <cstddef>
#include <cstdint>

#include "checksum_sink.h"
#include "dec/decoder.h"
#include "dec/decoder_observer.h"
#include "stream_mutator.h"

namespace {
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
  famc_fuzz::ChecksumSink sink;
  const famc::Status st = famc::decode_stream(src, sink);
  if (st.message == nullptr) __builtin_trap();  // every status carries a message

  famc::MemoryByteSource again(data, size);
  famc_fuzz::ChecksumSink observed;
  CheckingObserver observer;
  const famc::Status st2 = famc::decode_stream(again, observed, &observer);
  if (st2.code != st.code || st2.error != st.error || observed.checksum != sink.checksum) __builtin_trap();
  return 0;
}
