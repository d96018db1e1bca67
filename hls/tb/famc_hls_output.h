// Testbench side of the famc HLS decoder (not synthesized): collects the output words into the decoded
// stream (header fields, vertex order, triangles, positions frame-major), and reads / writes it as a
// dump file so that the SystemC simulation, the plain C++ model and the tests can exchange results.
//
// Dump file (little-endian): "FHLS", u32 status code, u32 error id, u32 process id, u32 V, u32 T, u32 F,
// u32 G, u32 vertex_order_present, u64 cycles, u32 position words received, then V x u32 coded_to_original, T x 3 x u32 triangles,
// (F + 1) x V x 3 x u16 positions (frame-major, coded vertex order: the md5 layout of
// tests/codec/frozen/md5.txt).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "famc_hls_decoder.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

struct Decoded {
  uint32_t code = 0, error = 0, process = 0;  // famc::StatusCode, ErrorId, ProcessId
  bool have_header = false;
  uint32_t V = 0, T = 0, F = 0, G = 0;
  uint32_t vertex_order_present = 0;
  uint64_t cycles = 0;
  std::vector<uint32_t> perm;                    // coded_to_original (identity when vertex_order_present = 0)
  std::vector<std::array<uint32_t, 3>> tri;
  std::vector<uint16_t> pos;                     // ((frame * V) + vertex) * 3 + axis
  uint64_t pos_words = 0, tri_words = 0, perm_words = 0;
  std::string protocol_error;                    // words out of range or out of order (empty: none)

  // The positions as the md5 of tests/codec/frozen/md5.txt is taken: u16 little-endian.
  std::vector<uint8_t> position_bytes() const;
  // Their md5 (hex): the conformance suite's output.md5, `famc decode --md5`.
  std::string position_md5() const;
};

// An OutputSink that fills a Decoded. preallocate() sizes the buffers from a stream's header fields
// before decoding (then on_token never allocates: the zero-allocation test relies on it).
class Collector final : public OutputSink {
 public:
  explicit Collector(Decoded& d) : d_(d) {}
  void preallocate(uint32_t V, uint32_t T, uint32_t F);
  void on_token(const OutToken& t) override;

 private:
  void size_for(uint32_t V, uint32_t T, uint32_t F);
  Decoded& d_;
};

// The name or message of a status field's value (spec/famc_spec_text.h); "unknown" for a value outside
// the tables (a damaged dump file).
const char* status_code_name(uint64_t code);
const char* error_message(uint64_t error);
const char* process_name(uint64_t process);

// The error.txt of a stream the decoder rejected, in the suite's form (docs/conformance.md): the code,
// the message, and "check ID position unknown" (the status names the check, not where it fired;
// `famc verify` then compares the code and the check). Precondition: d.code is not ok.
std::string error_txt(const Decoded& d);

// Header fields V, T, F read from a stream's bytes (0 when the stream is shorter).
void peek_header(const uint8_t* data, size_t size, uint32_t& V, uint32_t& T, uint32_t& F);

bool write_dump(const std::string& path, const Decoded& d);
bool read_dump(const std::string& path, Decoded& d);

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
