// The testbench of the famc RTL decoder (famc_dec_top, Verilated): it feeds a stream into the decoder
// word by word (its bytes, then the end-of-stream word), takes the output words, counts cycles, and
// reads the designs' probes for the stage dumps and the per-process counters.
//
// Cycles are counted as the HLS cycle model counts them (hls/famc_hls_decoder.cpp): cycle 1 is the
// first clock edge at which the decoder takes a byte, the count is the edge at which the end word
// leaves the decoder. With no input gaps and no output back-pressure the counts equal famc_hls_run's.
//
// Dumps: with an observer, every bin, DCT row (levels, coefficients, inverse DCT output) and vertex
// frame (prediction, position) is reported as the golden decoder's observer reports them
// (dec/decoder_observer.h), so cmodel/vectors writes the RTL's dumps in the vectors' formats.
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "dec/decoder_observer.h"
#include "famc_hls_output.h"

namespace famc_rtl {

// What the runs reached: the parser states that did work, and each context's decoded zeros and
// ones (the global numbering of dec/decoder_observer.h). Accumulates over runs.
struct Coverage {
  std::vector<uint64_t> state_steps = std::vector<uint64_t>(64, 0);
  std::vector<uint64_t> ctx_zeros = std::vector<uint64_t>(512, 0), ctx_ones = std::vector<uint64_t>(512, 0);
};

struct RunOptions {
  uint64_t seed = 1;        // input gaps and output back-pressure
  double stall = 0.0;       // probability of a gap in the input and of a not-ready output, per cycle
  uint64_t max_cycles = 0;  // watchdog: 0 = none
  famc::DecoderObserver* observer = nullptr;
  Coverage* coverage = nullptr;
  std::string trace_path;   // FST waveform ("" = none)
  // Breaks the input's valid/ready rule on purpose (a byte offered and not taken is replaced by
  // another in the next cycle): the testbench's check that the protocol assertions fire.
  bool break_input_protocol = false;
};

// The result: the HLS model's report (status, cycles, per-process counters, FIFO peaks), filled from
// the RTL's probes so that famc_rtl_run prints the same table as famc_hls_run; and the number of
// SystemVerilog assertions that failed during the run.
struct Report : famc_hls::DecodeReport {
  int assertion_failures = 0;
  bool ok() const { return famc_hls::DecodeReport::ok() && assertion_failures == 0; }
};

// Deterministic random numbers for the stall patterns (splitmix64).
class Random {
 public:
  explicit Random(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  bool chance(double p) { return p > 0 && static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }

 private:
  uint64_t s_;
};

// One configuration of the RTL decoder (rtl_sim/CMakeLists.txt verilates famc_dec_top once per
// configuration, with its parameters).
class Decoder {
 public:
  virtual ~Decoder() = default;
  // Decodes one stream from reset.
  virtual Report decode(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) = 0;
  // Decodes one stream without a reset first: the processes restart by themselves after a stream's
  // end, so streams can follow each other (the first call after construction starts from reset).
  virtual Report decode_next(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) = 0;
  virtual const char* name() const = 0;         // "standard", "minimal", ...
  virtual const char* description() const = 0;  // its parameters
  virtual bool can_trace() const = 0;
  // The famc RTL's probes: per-process counters, FIFO peaks, stage dumps, coverage. Without them
  // (a user's decoder behind famc_dec_top's ports) a report holds the status, the cycles and the
  // output only.
  virtual bool has_probes() const = 0;
};

// The configurations this build has (rtl_sim/CMakeLists.txt, FAMC_RTL_CONFIGS), in their order.
std::vector<std::string> configuration_names();
// nullptr for an unknown name.
std::unique_ptr<Decoder> make_decoder(const std::string& name);

}  // namespace famc_rtl
