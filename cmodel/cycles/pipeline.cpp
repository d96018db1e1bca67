#include "cycles/pipeline.h"

#include <utility>

namespace famc::cycles::detail {

Pipeline::Pipeline(const ArchConfig& a, const std::vector<uint8_t>& pairs, std::vector<uint64_t>* busy,
                   std::vector<uint64_t>* end, std::vector<uint64_t>* stall_in, std::vector<uint64_t>* stall_out)
    : parse_(a.depth_parse), levels_(a.depth_levels), samples_(a.depth_samples), out_(a.depth_out),
      delta_(parse_, levels_, t_[1]), idct_(levels_, samples_, t_[2], a.idct_lanes),
      recon_(samples_, out_, t_[3], pairs) {
  for (int p = 0; p < kProcesses; ++p) {
    t_[p].phase_busy = &busy[p];
    t_[p].phase_end = &end[p];
    t_[p].phase_stall_in = &stall_in[p];
    t_[p].phase_stall_out = &stall_out[p];
  }
  t_[0].next = 1;
}

void Pipeline::run_block(std::vector<RecordedWord>& block, uint64_t base, uint16_t phase) {
  for (RecordedWord& r : block) {
    r.word.phase = phase;
    r.step += base;
  }
  run();
  if (pending_.empty()) {
    std::swap(pending_, block);
  } else {
    pending_.insert(pending_.end(), block.begin(), block.end());
    block.clear();
  }
  run();
}

// The parser's words whose slots are known, at their steps (inlined into run: it runs per word).
[[gnu::always_inline]] inline bool Pipeline::run_parser() {
  bool progress = false;
  Timing& p = t_[0];
  while (next_pending_ < pending_.size() && parse_.slot_known()) {
    const auto [w, step] = pending_[next_pending_];
    // the steps since the previous word, one per cycle; the first at edge 2, after a stall in: the
    // first byte enters the input FIFO at edge 1
    if (steps_done_ == 0) p.step_from(2);
    p.steps(step - steps_done_, w.phase);
    const uint64_t edge = p.next;
    p.step(edge, w.phase);
    steps_done_ = step + 1;
    p.write(parse_, w, edge);
    ++next_pending_;
    progress = true;
  }
  if (next_pending_ == pending_.size()) {
    pending_.clear();
    next_pending_ = 0;
  }
  return progress;
}

void Pipeline::run() {
  bool progress = true;
  while (progress) {
    progress = recon_.run();
    progress = idct_.run() || progress;
    progress = delta_.run() || progress;
    progress = run_parser() || progress;
  }
}

void Pipeline::finish(Estimate& e, uint16_t last_phase) {
  // the parser's steps after its last word (the drain of the stream's end)
  Timing& p = t_[0];
  if (parser_steps_ > steps_done_) p.steps(parser_steps_ - steps_done_, last_phase);
  for (int i = 0; i < kProcesses; ++i) {
    t_[i].store();
    e.process[i] = t_[i].c;
  }
  e.parse = parse_.stats();
  e.levels = levels_.stats();
  e.samples = samples_.stats();
  e.out = out_.stats();
}

}  // namespace famc::cycles::detail
