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

#include "cycles/arch_config.h"
#include "dec/decoder_observer.h"
#include "famc_hls_output.h"
#include "famc_rtl_random.h"

namespace famc_rtl {

// What the runs reached: the parser states that did work, and each context's decoded zeros and
// ones (the global numbering of dec/decoder_observer.h). Accumulates over runs.
struct Coverage {
  std::vector<uint64_t> state_steps = std::vector<uint64_t>(64, 0);
  std::vector<uint64_t> ctx_zeros = std::vector<uint64_t>(512, 0), ctx_ones = std::vector<uint64_t>(512, 0);
};

struct RunOptions {
  // The configuration the decoder runs with (famc_dec_top's cfg_*_i inputs): within the build's
  // hardware (Decoder::hardware()); the standard one is the HLS model's.
  famc::cycles::ArchConfig arch;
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
  // DecodeReport::phases: what the probes attribute to each phase (rtl_sim/probes/famc_phase_probe.sv).
  using Phase = famc_hls::PhaseReport;
  bool ok() const { return famc_hls::DecodeReport::ok() && assertion_failures == 0; }
};

// One build of the RTL decoder (rtl_sim/CMakeLists.txt verilates famc_dec_top with the parameters of
// its hardware: the most bypass bins, IDCT lanes and FIFO depths; a run chooses its configuration
// within them, RunOptions::arch).
class Decoder {
 public:
  virtual ~Decoder() = default;
  // Decodes one stream from reset. Throws std::invalid_argument when opt.arch does not fit hardware().
  virtual Report decode(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) = 0;
  // Decodes one stream without a reset first: the processes restart by themselves after a stream's
  // end, so streams can follow each other (the first call after construction, and a call with
  // another configuration than the last, start from reset).
  virtual Report decode_next(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) = 0;
  virtual const char* name() const = 0;         // "famc", "coverage", "user"
  virtual const char* description() const = 0;  // its hardware
  // The most the build has of each knob (a user's decoder: the standard configuration only).
  virtual const famc::cycles::ArchConfig& hardware() const = 0;
  // Its hardware level of spec/profile.def (famc_dec_top's LEVEL; a user's decoder: the RTL's default).
  virtual int level() const = 0;
  virtual bool can_trace() const = 0;
  // The famc RTL's probes: per-process counters, FIFO peaks, stage dumps, coverage. Without them
  // (a user's decoder behind famc_dec_top's ports) a report holds the status, the cycles and the
  // output only.
  virtual bool has_probes() const = 0;  // Rebuilds the model with every register, memory and X assignment drawn from seed (Verilator's
  // randReset 2, randSeed): reset bugs and registers read before they are written then change the
  // output or the cycles. Only a build verilated with --x-assign unique --x-initial unique (xrand)
  // draws anything; the others start from zeros whatever the seed. The next decode starts from reset.
  virtual void randomise_initial_state(uint32_t seed) = 0;
};

// The builds (rtl_sim/CMakeLists.txt, FAMC_RTL_BUILDS), in their order: "famc" first.
std::vector<std::string> build_names();
// nullptr for an unknown name.
std::unique_ptr<Decoder> make_decoder(const std::string& build = "famc");

}  // namespace famc_rtl
