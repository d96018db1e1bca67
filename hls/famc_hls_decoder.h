// The plain C++ model of the famc HLS decoder: the four processes of famc_hls_top.h run concurrently,
// one step() each per clock cycle, connected by fixed-depth FIFOs (famc_hls_stream.h). This is the
// testbench side (not synthesized): it feeds the byte stream, hands every output word to a sink, counts
// cycles, detects a deadlock (a cycle in which nothing can move) and enforces a cycle budget.
//
// Decoding allocates no memory: the Decoder object holds every process state and FIFO (several MB: make
// it static or allocate it once), and the sink receives words by value.
#pragma once

#include <cstddef>
#include <cstdint>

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
