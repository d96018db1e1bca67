// Outside the synthesizable part: message texts, stream operators for sc_fifo, and (in the SystemC
// datatype build of the plain C++ model) the sc_main that libsystemc's main() refers to.
#include "famc_hls_tokens.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

const char* status_name(unsigned code) {
  switch (code) {
    case kOk: return "ok";
    case kTruncated: return "truncated";
    case kBadMagic: return "bad_magic";
    case kUnsupportedVersion: return "unsupported_version";
    case kProfileViolation: return "profile_violation";
    case kCorrupt: return "corrupt";
    case kIoError: return "io_error";
    case kHwLimit: return "hw_limit";
    default: return "unknown";
  }
}

const char* message_text(unsigned msg) {
  static const char* const kText[kNumMsgs] = {
      "ok",
      "stream shorter than its magic number",
      "stream header truncated",
      "not a famc stream (magic 'FAMC' missing)",
      "unknown bitstream version",
      "entropy_coder is not nary, coder1, coder2 or coder3",
      "reserved header bits are not zero",
      "grid_bits outside 4..16",
      "weight_bits outside 1..12",
      "f_shift above 5",
      "segment_frames outside 1..64",
      "num_vertices outside 1..2^20",
      "num_triangles above 2^21",
      "num_p_frames above 2^20",
      "num_vertices above the hardware profile of this decoder (16384)",
      "num_triangles above the hardware profile of this decoder (32768)",
      "entropy_coder nary and coder1 are decoded by the C model only",
      "I mesh section truncated",
      "skinning section truncated",
      "segment truncated",
      "CABAC: initial codIOffset 510 or 511",
      "Exp-Golomb prefix too long",
      "UEGk magnitude exceeds 31 bits",
      "vertex order is not a permutation",
      "I mesh position outside the grid",
      "triangle references a vertex that does not exist",
      "(symbol, run): symbol out of range",
      "(symbol, run): run passes the end of the vector",
      "too many adjacent clusters",
      "adjacent cluster list not increasing, out of range or self",
      "skinning weights of a vertex sum above 2^Qw",
      "segment frame count or DCT length inconsistent with the header",
      "dequantisation step of zero",
      "delta prediction offset p exceeds the rows above (or 32)",
      "dimRes out of range",
      "dimRes gives no admissible f",
      "coefficient residual magnitude out of range",
      "quantised level exceeds 17 bits after delta prediction",
      "dequantised coefficient exceeds 32 bits",
      "section does not end where its terminating bin should be",
      "CABAC: non-zero alignment bits after the terminating bin",
      "section byte count does not match its coded data",
      "bytes after the last segment",
      "testbench: no process can make progress (deadlock)",
      "testbench: cycle budget exhausted",
  };
  return msg < kNumMsgs ? kText[msg] : "unknown message";
}

const char* source_name(unsigned src) {
  switch (src) {
    case kSrcParser: return "parser";
    case kSrcDelta: return "delta";
    case kSrcIdct: return "dequant_idct";
    case kSrcRecon: return "recon";
    case kSrcTestbench: return "testbench";
    default: return "unknown";
  }
}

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
