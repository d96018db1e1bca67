// Outside the synthesizable part: stream operators for sc_fifo, and (in the SystemC datatype build of
// the plain C++ model) the sc_main that libsystemc's main() refers to.
#include "famc_hls_tokens.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

std::ostream& operator<<(std::ostream& o, const InByte& t) {
  if (t.eos) return o << "eos";
  return o << static_cast<unsigned>(t.data);
}
std::ostream& operator<<(std::ostream& o, const Token& t) {
  return o << "tok{" << static_cast<unsigned>(t.kind) << " a=" << static_cast<unsigned>(t.a)
           << " idx=" << static_cast<uint64_t>(t.idx) << " " << static_cast<int64_t>(t.v0) << " "
           << static_cast<int64_t>(t.v1) << " " << static_cast<int64_t>(t.v2) << " " << static_cast<int64_t>(t.v3)
           << "}";
}
std::ostream& operator<<(std::ostream& o, const OutToken& t) {
  return o << "out{" << static_cast<unsigned>(t.kind) << " f=" << static_cast<uint64_t>(t.frame)
           << " idx=" << static_cast<uint64_t>(t.idx) << " " << static_cast<uint64_t>(t.v0) << " "
           << static_cast<uint64_t>(t.v1) << " " << static_cast<uint64_t>(t.v2) << "}";
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls

#if !defined(FAMC_HLS_STDINT) && !defined(FAMC_HLS_SYSTEMC_MODEL)
// libsystemc.so defines main() and calls sc_main(); programs that only use the SystemC datatypes
// (the plain C++ model, its tests) provide their own main() and never reach it.
extern "C" __attribute__((weak)) int sc_main(int, char**) { return 1; }
#endif
