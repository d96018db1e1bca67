// Differential fuzzing of the HLS model (plain C++ build, <cstdint> types) against the golden C model on
// arbitrary bytes: both must end with the same status code, and on success with the same positions,
// except where the HLS decoder's own limits refuse a stream the C model decodes (hw_limit; the
// software-only configurations nary and coder1, and the bitstream versions after 1, which only the C
// model decodes, refused with unsupported_version). A disagreement
// traps, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dec/decoder.h"
#include "famc_hls_decoder.h"
#include "famc_hls_output.h"
#include "stream_mutator.h"

namespace {

class CodedPositions final : public famc::DecoderSink {
 public:
  void on_imesh(const famc::ImeshOutput& im) override {
    for (const auto& p : im.positions) pos.insert(pos.end(), p.begin(), p.end());
  }
  void on_segment(const famc::SegmentOutput& s) override {
    for (const auto& p : s.positions) pos.insert(pos.end(), p.begin(), p.end());
  }
  std::vector<uint16_t> pos;  // frame-major, coded vertex, x y z: the HLS model's output order
};

famc_hls::Decoder& hls_decoder() {
  static famc_hls::Decoder* d = new famc_hls::Decoder;  // large static arrays: one instance
  return *d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  famc::MemoryByteSource src(data, size);
  CodedPositions c;
  const famc::Status golden = famc::decode_stream(src, c);

  famc_hls::Decoded out;
  famc_hls::Collector sink(out);
  const famc_hls::DecodeReport report = hls_decoder().decode(data, size, sink, famc_hls::Depths::standard, 50000000);
  if (report.deadlock || report.watchdog) __builtin_trap();  // no input may hang the hardware model
  const uint32_t code = static_cast<uint32_t>(report.status.code);
  const bool software_only =
      size >= 6 && (data[5] < 2 || (data[4] > famc::kBitstreamVersion && data[4] <= famc::kBitstreamVersionMax));
  if (code == famc_hls::to_word(famc::StatusCode::hw_limit) ||
      (software_only && code == famc_hls::to_word(famc::StatusCode::unsupported_version)))
    return 0;
  if (code != static_cast<uint32_t>(golden.code)) __builtin_trap();
  if (golden.ok() && out.pos != c.pos) __builtin_trap();
  return 0;
}
