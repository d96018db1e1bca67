// The estimator's pipeline (docs/cycles.md, "The model"): the four processes of the decoder as a
// max-plus system over their link words. The parser's words come with the parser step that emits
// each (cycles/parser_steps.h); the pipeline turns steps into clock edges, the parser's and every
// later process's, with the FIFOs between them (cycles/link.h, cycles/processes.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cycles/arch_config.h"
#include "cycles/cycle_model.h"
#include "cycles/link.h"
#include "cycles/processes.h"

namespace famc::cycles::detail {

class Pipeline {
 public:
  // `pairs`: the cluster pairs of each vertex's prediction (recon); `busy`, `end`, `stall_in` and
  // `stall_out`: per process (kProcesses of each), its busy cycles, last edge and stalls per phase,
  // extended by the caller as phases begin.
  Pipeline(const ArchConfig& a, const std::vector<uint8_t>& pairs, std::vector<uint64_t>* busy,
           std::vector<uint64_t>* end, std::vector<uint64_t>* stall_in, std::vector<uint64_t>* stall_out);
  // The parser emits w at its step `step` (0 = its first step, at edge 2: the first byte is readable
  // the cycle after it entered the input FIFO).
  void emit(const Word& w, uint64_t step) { pending_.push_back({w, step}); }
  // A recorder's block of words (their steps counted from `base`, of phase `phase`) after the words
  // emitted, then runs. The block's buffer becomes the pending one (no copy); `block` receives the
  // emptied pending buffer.
  void run_block(std::vector<RecordedWord>& block, uint64_t base, uint16_t phase);
  // The parser's last step (its total, for the counters).
  void set_parser_steps(uint64_t steps) { parser_steps_ = steps; }
  // Every process takes the words it can (until none of them can make progress).
  void run();
  uint64_t cycles() const { return recon_.end_edge() + 1; }
  // After the last word: the counters and FIFO figures into `e`.
  void finish(Estimate& e, uint16_t last_phase);

 private:
  bool run_parser();
  Link parse_, levels_, samples_;
  OutputFifo out_;
  Timing t_[kProcesses];
  Delta delta_;
  DequantIdct idct_;
  Recon recon_;
  std::vector<RecordedWord> pending_;  // from next_pending_ on: not yet written
  size_t next_pending_ = 0;
  uint64_t steps_done_ = 0, parser_steps_ = 0;
};

}  // namespace famc::cycles::detail
