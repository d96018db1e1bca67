// The segment-parallel decode (codec/parallel_decode.h, what famc decode --threads runs) on arbitrary
// bytes against the sequential golden decoder: the same status, the same error and the same output.
// Mutations are structure-aware (stream_mutator.h).
#include <cstddef>
#include <cstdint>

#include "checksum_sink.h"
#include "codec/parallel_decode.h"
#include "dec/decoder.h"
#include "stream_mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::MemoryByteSource src(data, size);
  famc_fuzz::ChecksumSink sink;
  const famc::Status st = famc::decode_stream(src, sink);

  famc::MemoryByteSource again(data, size);
  famc_fuzz::ChecksumSink parallel;
  const famc::Status st2 = famc::decode_stream_parallel(again, parallel, 2);
  if (st2.code != st.code || st2.error != st.error || parallel.checksum != sink.checksum) __builtin_trap();
  return 0;
}
