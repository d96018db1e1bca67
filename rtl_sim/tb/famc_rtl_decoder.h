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
//
// Memory: the m_axi_* port is answered by the memory model (famc_axi_mem.h) over docs/memory.md's
// window at RunOptions::memory.base; its protocol failures and accesses outside the window fail the
// run as an assertion does, and at a level with on-chip vertex memory any request at all does.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "cycles/arch_config.h"
#include "dec/decoder_observer.h"
#include "famc_axi_mem.h"
#include "famc_hls_output.h"
#include "famc_rtl_random.h"
#include "spec/famc_profile.h"

namespace famc_rtl {

// What the runs reached: the parser states that did work, and each context's decoded zeros and
// ones (the global numbering of dec/decoder_observer.h). Accumulates over runs.
struct Coverage {
  std::vector<uint64_t> state_steps = std::vector<uint64_t>(64, 0);
  std::vector<uint64_t> ctx_zeros = std::vector<uint64_t>(512, 0), ctx_ones = std::vector<uint64_t>(512, 0);
};

// The testbench's memory behind the m_axi_* port (famc_axi_mem.h; docs/memory.md). The defaults are
// the deterministic memory `famc cycles --mem-latency` models: no gap, no jitter.
struct MemoryOptions {
  uint32_t latency = 20;      // cycles from an AR handshake to its first R beat, and from a last W beat to its B
  uint32_t jitter = 0;        // random extra latency of each burst, 0 .. jitter
  double ready_gap = 0.0;     // probability per cycle of arready, awready, wready low and of an R beat or B withheld
  uint32_t outstanding = 16;  // read bursts, and write bursts, outstanding at most
  uint32_t base = 0x80000000;  // the window's byte address (cfg_mem_base_i): a multiple of 4096
};

// docs/memory.md's memory map at hardware level `level`: SLOT (32 bytes a vertex), PCLUSTER (a byte a
// vertex), PWEIGHT (2 bytes a neighbour weight), each at a multiple of 4096 since Vmax is one.
inline std::vector<AxiRegion> memory_map(int level) {
  const uint64_t v = famc::profile::level(level).max_vertices, w = famc::profile::level(level).max_weights;
  return {{"SLOT", 0, 32 * v}, {"PCLUSTER", 32 * v, v}, {"PWEIGHT", 33 * v, 2 * w}};
}
inline uint64_t memory_window_bytes(int level) {
  const AxiRegion last = memory_map(level).back();
  return last.offset + last.size;
}
// "" if the memory options fit a decoder of `level`, else why not.
inline std::string check_memory(const MemoryOptions& m, int level) {
  if (m.base % 4096 != 0) return "the memory base must be a multiple of 4096 (docs/memory.md)";
  if (m.base + memory_window_bytes(level) > (uint64_t{1} << 32))
    return "the memory window (" + std::to_string(memory_window_bytes(level)) + " bytes at level " +
           std::to_string(level) + ") must end within the 32-bit address space";
  if (m.latency < 1 || m.outstanding < 1) return "memory latency and outstanding bursts are at least 1";
  return "";
}

struct RunOptions {
  // The configuration the decoder runs with (famc_dec_top's cfg_*_i inputs): within the build's
  // hardware (Decoder::hardware()); the standard one is the HLS model's.
  famc::cycles::ArchConfig arch;
  uint64_t seed = 1;        // input gaps, output back-pressure and the memory's random timing
  double stall = 0.0;       // probability of a gap in the input and of a not-ready output, per cycle
  uint64_t max_cycles = 0;  // watchdog: 0 = none
  famc::DecoderObserver* observer = nullptr;
  Coverage* coverage = nullptr;
  std::string trace_path;   // FST waveform ("" = none)
  // Breaks the input's valid/ready rule on purpose (a byte offered and not taken is replaced by
  // another in the next cycle): the testbench's check that the protocol assertions fire.
  bool break_input_protocol = false;
  MemoryOptions memory;
};

// What the memory model saw (a build without the m_axi_* port, a user's decoder, has none).
struct MemoryReport {
  bool port = false;
  int data_w = 0;  // the build's MEM_DATA_W
  uint64_t base = 0, size = 0;
  std::vector<AxiRegion> regions;
  AxiCounts total;
  std::vector<AxiCounts> per_region;  // as regions
  uint32_t peak_reads = 0, peak_writes = 0;
  uint64_t failures = 0;  // protocol failures and accesses outside the window
  std::vector<std::string> messages;  // the first few
};

// The result: the HLS model's report (status, cycles, per-process counters, FIFO peaks), filled from
// the RTL's probes so that famc_rtl_run prints the same table as famc_hls_run; and the number of
// SystemVerilog assertions that failed during the run, and the memory's traffic and failures.
struct Report : famc_hls::DecodeReport {
  int assertion_failures = 0;
  // Each process's stalls as famc cycles counts them (its process table; the DecodeReport's stall
  // fields are the HLS model's, zero here): of the cycles up to its last busy one, those holding a
  // word the next FIFO has no slot for (out) and the others (in). Indexed as famc::cycles::Process.
  struct Stalls {
    uint64_t in = 0, out = 0;
  };
  Stalls stalls[4];
  // The same per phase (DecodeReport::phases' numbering): a cycle's stall belongs to the phase the
  // process's probe is in (famc_phase_probe.sv).
  std::vector<std::array<Stalls, 4>> phase_stalls;
  MemoryReport memory;
  // DecodeReport::phases: what the probes attribute to each phase (rtl_sim/probes/famc_phase_probe.sv).
  using Phase = famc_hls::PhaseReport;
  bool ok() const { return famc_hls::DecodeReport::ok() && assertion_failures == 0 && memory.failures == 0; }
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
  // Its per-vertex state on chip (famc_dec_top's VERTICES_ON_CHIP: then m_axi_* stays idle) or in the
  // external memory.
  virtual bool vertices_on_chip() const = 0;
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
