// The container walk and the header parser on arbitrary bytes (structure-aware mutations:
// stream_mutator.h).
#include <cstddef>
#include <cstdint>

#include "codec/codec.h"
#include "stream_mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::MemoryByteSource src(data, size);
  famc::StreamInfo info;
  const famc::Status st = famc::read_stream_info(src, info);
  if (st.ok() && info.total_bytes != size) __builtin_trap();  // a valid walk accounts for every byte
  famc::MemoryByteSource again(data, size);
  famc::StreamHeader h;
  famc::read_stream_header(again, h);
  return 0;
}
