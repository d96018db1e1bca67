// The plain C++ model of the famc HLS decoder: the four processes of famc_hls_top.h run concurrently,
// one step() each per clock cycle, connected by fixed-depth FIFOs (famc_hls_stream.h). This is the
// testbench side (not synthesized): it feeds the byte stream, hands every output word to a sink, counts
// cycles and each phase's figures, detects a deadlock (a cycle in which nothing can move) and enforces
// a cycle budget.
//
// The model allocates no memory: the Decoder object holds every process state and FIFO (several MB:
// make it static or allocate it once), and the sink receives words by value (only the report's list of
// phases grows, when asked for: Decoder::count_phases).
#pragma once

#include <cstddef>
#include <cstdint>
#ifndef __SYNTHESIS__
#include <vector>
#endif

#include "famc_hls_top.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void on_token(const OutToken& t) = 0;
};

// FIFO depth sets the model can run with.
enum class Depths : uint8_t {
  standard,  // famc_hls_limits.h
  minimal,   // every FIFO of depth 1 (shows that the chain needs no buffering to make progress)
  deep,      // 4096 everywhere (shows how far each producer runs ahead when nothing holds it back)
};
const char* depths_name(Depths d);

struct FifoReport {
  int depth = 0;
  int peak = 0;
  uint64_t words = 0;
};

#ifndef __SYNTHESIS__
// A phase of the stream as `famc cycles` numbers them (docs/cycles.md: 0 the header, 1 the I mesh, 2
// the skinning section, 3 + s segment s, then the end) and what a run spends on it. A process's cycle
// belongs to the phase of the word it works on (the phase of the last word it took: rtl_sim/probes/
// famc_phase_probe.sv's rule); the parser's to the section it parses, a section's phase beginning at
// the first step of its byte count, the end's at the first step after the last section.
struct PhaseReport {
  uint64_t end = 0;  // the last cycle in which recon worked on the phase (famc cycles' end_cycle)
  uint64_t bins_regular = 0, bins_bypass = 0, bins_terminate = 0;
  uint64_t parser_steps = 0;     // the parser's completed steps on the phase's sections
  uint64_t busy[3] = {0, 0, 0};  // the busy cycles of delta, dequant_idct and recon
};
#endif

struct DecodeReport {
  StatusOut status;
  bool deadlock = false;
  bool watchdog = false;
  uint64_t cycles = 0;
  FifoReport fifo_in, fifo_parse, fifo_levels, fifo_samples, fifo_out;
#ifndef __SYNTHESIS__
  ParserStats parser;
  DeltaStats delta;
  DequantIdctStats dequant_idct;
  ReconStats recon;
  std::vector<PhaseReport> phases;  // with Decoder::count_phases(true); else empty
#endif
  bool ok() const { return !deadlock && !watchdog && status.code == to_word(famc::StatusCode::ok); }
};

template <int DB, int DP, int DL, int DS, int DO>
struct FifoSet {
  Stream<InByte, DB> in;
  Stream<Token, DP> parse;
  Stream<Token, DL> levels;
  Stream<Token, DS> samples;
  Stream<OutToken, DO> out;
  void reset() {
    in.reset();
    parse.reset();
    levels.reset();
    samples.reset();
    out.reset();
  }
};

class Decoder {
 public:
  // Decodes `size` bytes. max_cycles = 0: no budget. Returns the status and the counters.
  DecodeReport decode(const uint8_t* data, size_t size, OutputSink& sink, Depths depths = Depths::standard,
                      uint64_t max_cycles = 0);
  // Whether a decode reports every phase's figures (DecodeReport::phases, a list that grows with the
  // phases: off, decoding allocates no memory).
  void count_phases(bool on) { count_phases_ = on; }
  // Attaches verification probes to the four processes (nullptr detaches).
  void set_probe(Probe* p) {
    parser_.probe = p;
    delta_.probe = p;
    dequant_idct_.probe = p;
    recon_.probe = p;
  }

 private:
  template <class F>
  DecodeReport run(F& fifos, const uint8_t* data, size_t size, OutputSink& sink, uint64_t max_cycles);

  bool count_phases_ = false;
  Parser parser_;
  Delta delta_;
  DequantIdct dequant_idct_;
  Recon recon_;
  FifoSet<kDepthBytes, kDepthParse, kDepthLevels, kDepthSamples, kDepthOut> standard_;
  FifoSet<1, 1, 1, 1, 1> minimal_;
  FifoSet<4096, 4096, 4096, 4096, 4096> deep_;
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
