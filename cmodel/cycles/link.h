// The estimator's links and timing (cycles/cycle_model.h; docs/cycles.md, "The model"): the link
// words as far as timing needs them, the FIFOs between the decoder's processes with the RTL's slot
// rule (famc_fifo), and the per-process step counters. Header only: the processes' hot loops
// (cycles/processes.h) inline them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cycles/cycle_model.h"

namespace famc::cycles::detail {

// ---- the link words, as far as timing needs them (spec/tokens.def) ----
enum Kind : uint8_t {
  kStreamHdr, kOrder, kPerm, kX0, kTri, kSkinK, kCentre, kNbCount, kNb, kWeight, kVtxSkin, kSegHdr, kRow, kCoef,
  kEnd,
  kLrow, kLevel,  // delta -> dequant_idct
  kSample,        // dequant_idct -> recon
};

struct Word {
  uint8_t kind = 0;
  uint8_t flag = 0;     // row, lrow: the array (0 motion, 1 .. 3 x y z); seg_hdr: log2 N; sample: last of z
  uint16_t phase = 0;   // the index of the phase it belongs to
  uint32_t value = 0;   // row: coefficients; seg_hdr: n frames; skin_k: K
  uint32_t vertex = 0;  // residual rows and their samples
};

// A word the parser emits and its step.
struct RecordedWord {
  Word word;
  uint64_t step;
};

// A FIFO between two processes: the words written and not yet read with their write edges, and the
// read edges of the last `depth` words read (the slot rule: word j is written at the earliest edge
// >= its step at which word j - depth has been read, the same edge included). A word is written only
// once its slot is known, so at most `depth` words are in it: rings of a power of two >= depth.
class Link {
 public:
  explicit Link(int depth) : depth_(static_cast<uint64_t>(depth)) {
    size_t n = 1;
    while (n < depth_ + 1) n <<= 1;
    mask_ = n - 1;
    words_.resize(n);
    write_edges_.resize(n);
    read_edges_.resize(n);
  }
  bool empty() const { return read_ == written_; }
  const Word& front() const { return words_[read_ & mask_]; }
  uint64_t front_edge() const { return write_edges_[read_ & mask_]; }
  // Whether the edge of the next write's slot is known (the consumer has read word written - depth).
  bool slot_known() const { return written_ < depth_ || read_ > written_ - depth_; }
  uint64_t slot_edge() const { return written_ < depth_ ? 0 : read_edges_[(written_ - depth_) & mask_]; }
  void write(const Word& w, uint64_t edge) {
    words_[written_ & mask_] = w;
    write_edges_[written_ & mask_] = edge;
    ++written_;
  }
  void read(uint64_t edge) {
    // the occupancy after each write earlier than this read is now final
    while (settled_ < written_ && write_edges_[settled_ & mask_] < edge) settle();
    read_edges_[read_ & mask_] = edge;
    ++read_;
  }
  FifoStats stats() {
    while (settled_ < written_) settle();
    return {static_cast<int>(depth_), written_, peak_};
  }

 private:
  // The occupancy after the edge of the write of word settled_: the words written up to it less those
  // read at that edge or before. Reads are recorded in edge order, and so are writes, so the count of
  // reads at or before a write's edge only grows from one write to the next: reads_by_write_ advances
  // over the read edges once (a consumer may have recorded reads at later edges before the producer's
  // write was known: those are not counted yet). The reads not counted are of words written before
  // settled_ and still held after its edge, at most depth of them, so their edges are in the ring.
  void settle() {
    const uint64_t edge = write_edges_[settled_ & mask_];
    while (reads_by_write_ < read_ && read_edges_[reads_by_write_ & mask_] <= edge) ++reads_by_write_;
    peak_ = std::max(peak_, settled_ + 1 - reads_by_write_);
    ++settled_;
  }
  uint64_t depth_, mask_ = 0;
  std::vector<Word> words_;
  std::vector<uint64_t> write_edges_, read_edges_;
  // settled_: writes whose occupancy is final; reads_by_write_: reads at or before its edge
  uint64_t written_ = 0, read_ = 0, settled_ = 0, reads_by_write_ = 0, peak_ = 0;
};

// The output FIFO: the testbench takes each word the cycle after it is written and recon writes at
// most one word per cycle, so a word never waits for a slot and after every write's edge the FIFO
// holds exactly that word (the one before was taken at that edge): its peak is 1 once a word is out.
class OutputFifo {
 public:
  explicit OutputFifo(int depth) : depth_(depth) {}
  void write(uint64_t words) { words_ += words; }
  FifoStats stats() const { return {depth_, words_, words_ > 0 ? uint64_t{1} : 0}; }

 private:
  int depth_;
  uint64_t words_ = 0;
};

// The timing of one process: the earliest edge of its next step, and its counters. A process works
// on the phases in stream order, so the current phase's busy cycles, stalls and last edge are kept
// here and stored when the next phase begins. A wait for an input word belongs to the phase of the
// word before it, a held word's to the phase of the step that wrote it.
struct Timing {
  uint64_t next = 1;
  ProcessCycles c;
  std::vector<uint64_t>* phase_busy = nullptr;  // per phase
  std::vector<uint64_t>* phase_end = nullptr;
  std::vector<uint64_t>* phase_stall_in = nullptr;
  std::vector<uint64_t>* phase_stall_out = nullptr;

  // A step at `edge` (>= next) on a word of `phase` (a word it wrote: write(), after it).
  void step(uint64_t edge, uint16_t phase) {
    c.stall_in += edge - next;
    stall_in_ += edge - next;
    ++c.steps;
    ++c.busy;
    account(phase, 1, edge);
    next = edge + 1;
  }
  // The next step waits for an input word until edge `edge` (>= next): the cycles between are stalls.
  void step_from(uint64_t edge) {
    c.stall_in += edge - next;
    stall_in_ += edge - next;
    next = edge;
  }
  // Steps without a link word in between: `n` steps from next on.
  void steps(uint64_t n, uint16_t phase) {
    if (n == 0) return;
    c.steps += n;
    c.busy += n;
    next += n;
    account(phase, n, next - 1);
  }
  // The step at edge `edge` wrote a word into `out` (its slot known): held until the slot frees.
  uint64_t write(Link& out, const Word& w, uint64_t edge) {
    const uint64_t at = std::max(edge, out.slot_edge());
    out.write(w, at);
    if (at > edge) {  // held: the cycles between are stalls, the write's cycle is busy
      c.stall_out += at - edge - 1;
      stall_out_ += at - edge - 1;
      ++c.busy;
      account(w.phase, 1, at);
    }
    next = at + 1;
    return at;
  }
  // A run of `n` steps on words of `phase` (the hot loops of the processes keep their edges in locals
  // and account here once): `stall_in` cycles waited for input words, `held` written words held for
  // `stall_out` cycles in all, and the next step's earliest edge `next_edge` (the run's last cycle + 1).
  void run(uint64_t n, uint64_t stall_in, uint64_t held, uint64_t stall_out, uint64_t next_edge, uint16_t phase) {
    c.steps += n;
    c.busy += n + held;
    c.stall_in += stall_in;
    c.stall_out += stall_out;
    next = next_edge;
    account(phase, n + held, next_edge - 1);
    stall_in_ += stall_in;
    stall_out_ += stall_out;
  }
  // Stores the current phase's figures (at the end, and when a later phase begins).
  void store() {
    (*phase_busy)[phase_] += busy_;
    (*phase_end)[phase_] = std::max((*phase_end)[phase_], end_);
    (*phase_stall_in)[phase_] += stall_in_;
    (*phase_stall_out)[phase_] += stall_out_;
    busy_ = end_ = stall_in_ = stall_out_ = 0;
  }

 private:
  void account(uint16_t phase, uint64_t busy, uint64_t end) {
    if (phase != phase_) {
      store();
      phase_ = phase;
    }
    busy_ += busy;
    end_ = std::max(end_, end);
  }
  uint16_t phase_ = 0;
  uint64_t busy_ = 0, end_ = 0, stall_in_ = 0, stall_out_ = 0;
};

}  // namespace famc::cycles::detail
