// Comparisons of an RTL run with the HLS model's, shared by the RTL tests (tests/rtl) and the
// differential run (famc_rtl_fuzz): the counters field by field, the output word by word, and the
// watchdog budget of a damaged stream.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "famc_hls_limits.h"
#include "famc_hls_output.h"
#include "famc_hls_report.h"
#include "famc_rtl_decoder.h"

namespace famc_rtl {

// Empty when the RTL's counters equal the HLS model's, else every field that differs. With timing
// (a configuration the HLS model models) also the cycles, busy counts and FIFO peaks; the work (bins,
// bytes, levels, multiplications) is the same in every configuration, up to the parser's own errors.
inline std::string counter_difference(const famc_hls::DecodeReport& hls, const Report& rtl, bool timing = true) {
  std::ostringstream o;
  auto field = [&](const char* name, uint64_t h, uint64_t r) {
    if (h != r) o << " " << name << " " << r << " (HLS " << h << ")";
  };
  using famc_hls::busy;
  field("status", static_cast<unsigned>(hls.status.code), static_cast<unsigned>(rtl.status.code));
  field("message", static_cast<unsigned>(hls.status.error), static_cast<unsigned>(rtl.status.error));
  field("source", static_cast<unsigned>(hls.status.process), static_cast<unsigned>(rtl.status.process));
  // An error found after the parser (dequant_idct, recon) ends the stream when its end word leaves the
  // decoder, and how far the parser has got by then is a matter of timing: the work is compared only
  // where the timing is too.
  if (!timing && static_cast<unsigned>(rtl.status.code) != 0 &&
      static_cast<unsigned>(rtl.status.process) != static_cast<unsigned>(famc::ProcessId::parser))
    return o.str();
  field("regular bins", hls.parser.bins_regular, rtl.parser.bins_regular);
  field("bypass bins", hls.parser.bins_bypass, rtl.parser.bins_bypass);
  field("terminating bins", hls.parser.bins_terminate, rtl.parser.bins_terminate);
  field("section bytes", hls.parser.bytes, rtl.parser.bytes);
  field("levels", hls.delta.levels, rtl.delta.levels);
  field("predicted adds", hls.delta.adds, rtl.delta.adds);
  field("dequant mults", hls.dequant_idct.dequant_mults, rtl.dequant_idct.dequant_mults);
  field("IDCT MACs", hls.dequant_idct.idct_macs, rtl.dequant_idct.idct_macs);
  field("recon MACs", hls.recon.macs, rtl.recon.macs);
  field("assertion failures", 0, static_cast<uint64_t>(rtl.assertion_failures));
  if (timing) {
    field("cycles", hls.cycles, rtl.cycles);
    field("parser busy", busy(hls.parser.steps, hls.parser.stall_in, hls.parser.stall_out), rtl.parser.steps);
    field("delta busy", busy(hls.delta.steps, hls.delta.stall_in, hls.delta.stall_out), rtl.delta.steps);
    field("dequant_idct busy", busy(hls.dequant_idct.steps, hls.dequant_idct.stall_in, hls.dequant_idct.stall_out), rtl.dequant_idct.steps);
    field("recon busy", busy(hls.recon.steps, hls.recon.stall_in, hls.recon.stall_out), rtl.recon.steps);
    field("parse FIFO peak", hls.fifo_parse.peak, rtl.fifo_parse.peak);
    field("levels FIFO peak", hls.fifo_levels.peak, rtl.fifo_levels.peak);
    field("samples FIFO peak", hls.fifo_samples.peak, rtl.fifo_samples.peak);
    field("out FIFO peak", hls.fifo_out.peak, rtl.fifo_out.peak);
  }
  return o.str();
}

// The watchdog budget of a damaged stream, as the HLS tests set it: ten times the cycles of the
// intact stream plus 100 cycles per vertex of the hardware profile.
inline uint64_t budget_for(uint64_t intact_cycles) { return 10 * intact_cycles + 100 * uint64_t{famc_hls::kMaxVertices}; }

// Every output word of a run in order (kind, frame, index, three values), passed on to another sink.
// Two decoders that end a stream alike give the same words, the words before an error included
// (a streaming decoder's output is final when written, docs/hls.md).
class WordLog final : public famc_hls::OutputSink {
 public:
  explicit WordLog(famc_hls::OutputSink& next) : next_(next) {}
  void on_token(const famc_hls::OutToken& t) override {
    words.push_back({static_cast<uint32_t>(t.kind), static_cast<uint32_t>(t.frame), static_cast<uint32_t>(t.idx),
                     static_cast<uint32_t>(t.v0), static_cast<uint32_t>(t.v1), static_cast<uint32_t>(t.v2)});
    next_.on_token(t);
  }
  struct Word {
    uint32_t kind, frame, idx, v0, v1, v2;
    bool operator==(const Word& o) const {
      return kind == o.kind && frame == o.frame && idx == o.idx && v0 == o.v0 && v1 == o.v1 && v2 == o.v2;
    }
  };
  std::vector<Word> words;

 private:
  famc_hls::OutputSink& next_;
};

// Empty when the two word sequences are equal, else the first difference (a: the reference, b: the
// decoder under test).
inline std::string word_divergence(const std::vector<WordLog::Word>& a, const std::vector<WordLog::Word>& b,
                                   const char* a_name = "HLS") {
  const size_t n = a.size() < b.size() ? a.size() : b.size();
  auto show = [](const WordLog::Word& w) {
    std::ostringstream o;
    o << "{kind " << w.kind << ", frame " << w.frame << ", index " << w.idx << ", " << w.v0 << " " << w.v1 << " "
      << w.v2 << "}";
    return o.str();
  };
  for (size_t i = 0; i < n; ++i)
    if (!(a[i] == b[i])) return "output word #" + std::to_string(i) + " " + show(b[i]) + " vs " + show(a[i]) + " (" + a_name + ")";
  if (a.size() != b.size())
    return std::to_string(b.size()) + " output words, " + a_name + " " + std::to_string(a.size());
  return {};
}

}  // namespace famc_rtl
