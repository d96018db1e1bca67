#include "cycles/cycle_model.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "common/byte_source.h"
#include "common/profile.h"
#include "common/stream_format.h"
#include "codec/parallel_decode.h"
#include "dec/decoder.h"

namespace famc::cycles {

const char* process_name(Process p) {
  switch (p) {
    case Process::parser: return "parser";
    case Process::delta: return "delta";
    case Process::dequant_idct: return "dequant_idct";
    case Process::recon: return "recon";
  }
  return "?";
}

namespace {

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

// The timing of one process: the earliest edge of its next step, and its counters. A process works
// on the phases in stream order, so the current phase's busy cycles and last edge are kept here and
// stored when the next phase begins.
struct Timing {
  uint64_t next = 1;
  ProcessCycles c;
  std::vector<uint64_t>* phase_busy = nullptr;  // per phase
  std::vector<uint64_t>* phase_end = nullptr;

  // A step at `edge` (>= next) on a word of `phase`; next is set by done() or write().
  void step(uint64_t edge, uint16_t phase) {
    c.stall_in += edge - next;
    ++c.steps;
    ++c.busy;
    account(phase, 1, edge);
    next = edge + 1;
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
  }
  // Stores the current phase's figures (at the end, and when a later phase begins).
  void store() {
    (*phase_busy)[phase_] += busy_;
    (*phase_end)[phase_] = std::max((*phase_end)[phase_], end_);
    busy_ = 0;
    end_ = 0;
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
  uint64_t busy_ = 0, end_ = 0;
};

// ---- the processes (rtl_sim/famc_delta.sv, famc_dequant_idct.sv, famc_recon.sv) ----
class Delta {
 public:
  Delta(Link& in, Link& out, Timing& t) : in_(in), out_(out), t_(t) {}
  bool run() {
    bool progress = false;
    for (;;) {
      if (state_ == kLevels) {  // one level per step, each written at its step or held for its slot
        Word w = row_;
        w.kind = kLevel;
        uint64_t next = t_.next, n = 0, held = 0, stall_out = 0;
        for (; left_ > 0 && out_.slot_known(); --left_, ++n) {
          const uint64_t at = std::max(next, out_.slot_edge());
          if (at > next) ++held, stall_out += at - next - 1;
          out_.write(w, at);
          next = at + 1;
        }
        if (n == 0) return progress;
        t_.run(n, 0, held, stall_out, next, row_.phase);
        if (left_ == 0) state_ = kWait;
      } else if (state_ == kRowOut) {
        if (!out_.slot_known()) return progress;
        const uint64_t edge = t_.next;
        t_.step(edge, row_.phase);
        Word w = row_;
        w.kind = kLrow;
        t_.write(out_, w, edge);
        state_ = kLevels;
        left_ = length_;
      } else {
        if (in_.empty()) return progress;
        const Word w = in_.front();
        const bool coef = state_ == kCoeffs && w.kind == kCoef;
        const bool pass = w.kind == kEnd || (!coef && w.kind != kRow);
        if (pass && !out_.slot_known()) return progress;
        const uint64_t edge = std::max(t_.next, in_.front_edge() + 1);
        in_.read(edge);
        t_.step(edge, w.phase);
        if (pass) {
          if (w.kind == kSegHdr) length_ = 1u << w.flag;
          t_.write(out_, w, edge);
          state_ = kWait;
        } else if (coef) {
          if (--coeffs_ == 0) state_ = kRowOut;
        } else {  // a row
          row_ = w;
          coeffs_ = w.value;
          state_ = coeffs_ == 0 ? kRowOut : kCoeffs;
        }
      }
      progress = true;
    }
  }

 private:
  enum State { kWait, kCoeffs, kRowOut, kLevels };
  Link& in_;
  Link& out_;
  Timing& t_;
  State state_ = kWait;
  Word row_;
  uint32_t length_ = 1, coeffs_ = 0, left_ = 0;
};

class DequantIdct {
 public:
  DequantIdct(Link& in, Link& out, Timing& t, int lanes) : in_(in), out_(out), t_(t), lanes_(lanes) {}
  bool run() {
    bool progress = false;
    for (;;) {
      if (state_ == kIdct) {
        // ceil(N / lanes) steps per output, the last one writes it (or holds it for its slot)
        const uint64_t per_output = (length_ + lanes_ - 1) / lanes_;
        Word s = row_;
        s.kind = kSample;
        uint64_t next = t_.next, n = 0, held = 0, stall_out = 0;
        for (; frame_ < frames_ && out_.slot_known(); ++frame_, n += per_output) {
          const uint64_t edge = next + per_output - 1;
          const uint64_t at = std::max(edge, out_.slot_edge());
          if (at > edge) ++held, stall_out += at - edge - 1;
          s.flag = row_.flag == 3 && frame_ + 1 == frames_;
          out_.write(s, at);
          next = at + 1;
        }
        if (n == 0) return progress;
        t_.run(n, 0, held, stall_out, next, row_.phase);
        if (frame_ == frames_) state_ = kWait;
      } else if (state_ == kLevels && !in_.empty() && in_.front().kind == kLevel) {
        // the row's levels, one per step as they arrive
        uint64_t next = t_.next, n = 0, stall_in = 0;
        for (; levels_ < length_ && !in_.empty() && in_.front().kind == kLevel; ++levels_, ++n) {
          const uint64_t edge = std::max(next, in_.front_edge() + 1);
          in_.read(edge);
          stall_in += edge - next;
          next = edge + 1;
        }
        t_.run(n, stall_in, 0, 0, next, row_.phase);
        if (levels_ == length_) {
          state_ = kIdct;
          frame_ = 0;
        }
      } else {
        if (in_.empty()) return progress;
        const Word w = in_.front();
        const bool pass = w.kind != kLrow;  // (levels: above)
        if (pass && !out_.slot_known()) return progress;
        const uint64_t edge = std::max(t_.next, in_.front_edge() + 1);
        in_.read(edge);
        t_.step(edge, w.phase);
        if (pass) {
          if (w.kind == kSegHdr) {
            length_ = 1u << w.flag;
            frames_ = w.value;
          }
          t_.write(out_, w, edge);
          state_ = kWait;
        } else {  // lrow
          row_ = w;
          levels_ = 0;
          state_ = kLevels;
        }
      }
      progress = true;
    }
  }

 private:
  enum State { kWait, kLevels, kIdct };
  Link& in_;
  Link& out_;
  Timing& t_;
  uint64_t lanes_;
  State state_ = kWait;
  Word row_;
  uint32_t length_ = 1, frames_ = 0, frame_ = 0, levels_ = 0;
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

class Recon {
 public:
  Recon(Link& in, OutputFifo& out, Timing& t, const std::vector<uint8_t>& pairs)
      : in_(in), out_(out), t_(t), pairs_(pairs) {}
  bool run() {
    bool progress = false;
    for (;;) {
      if (frames_left_ > 0) {
        // one (frame, cluster pair) per step; a frame's last pair writes its position, never held
        t_.steps(frames_left_ * pairs_of_vertex_, vertex_phase_);
        out_.write(frames_left_);
        frames_left_ = 0;
      } else if (!in_.empty() && in_.front().kind == kSample && !in_.front().flag) {
        // the samples before a vertex's last, one per step as they arrive
        const uint16_t phase = in_.front().phase;
        uint64_t next = t_.next, n = 0, stall_in = 0;
        for (; !in_.empty() && in_.front().kind == kSample && !in_.front().flag && in_.front().phase == phase; ++n) {
          const uint64_t edge = std::max(next, in_.front_edge() + 1);
          in_.read(edge);
          stall_in += edge - next;
          next = edge + 1;
        }
        t_.run(n, stall_in, 0, 0, next, phase);
      } else {
        if (in_.empty()) return progress;
        const Word w = in_.front();
        const uint64_t edge = std::max(t_.next, in_.front_edge() + 1);
        in_.read(edge);
        t_.step(edge, w.phase);
        switch (w.kind) {
          case kStreamHdr: case kOrder: case kPerm: case kTri: case kX0: case kEnd:
            out_.write(1);
            if (w.kind == kEnd) end_edge_ = edge;
            break;
          case kSegHdr: frames_ = w.value; break;
          case kSample:  // a vertex's last (z, its last frame): its frames follow
            frames_left_ = frames_;
            pairs_of_vertex_ = w.vertex < pairs_.size() ? pairs_[w.vertex] : 1;
            vertex_phase_ = w.phase;
            break;
          default: break;
        }
      }
      progress = true;
    }
  }
  // The edge of the end word's write (0 before it).
  uint64_t end_edge() const { return end_edge_; }

 private:
  Link& in_;
  OutputFifo& out_;
  Timing& t_;
  const std::vector<uint8_t>& pairs_;
  uint32_t frames_ = 0, frames_left_ = 0;
  uint64_t pairs_of_vertex_ = 1;
  uint16_t vertex_phase_ = 0;
  uint64_t end_edge_ = 0;
};

// A word the parser emits and its step.
struct RecordedWord {
  Word word;
  uint64_t step;
};

// ---- the parser's steps, from the golden decoder's bins and syntax elements ----
// The parser emits the words of `words_` at its steps `steps_`; the pipeline turns them into edges.
class Pipeline {
 public:
  Pipeline(const ArchConfig& a, const std::vector<uint8_t>& pairs, std::vector<uint64_t>* busy,
           std::vector<uint64_t>* end)
      : parse_(a.depth_parse), levels_(a.depth_levels), samples_(a.depth_samples), out_(a.depth_out),
        delta_(parse_, levels_, t_[1]), idct_(levels_, samples_, t_[2], a.idct_lanes),
        recon_(samples_, out_, t_[3], pairs) {
    for (int p = 0; p < kProcesses; ++p) {
      t_[p].phase_busy = &busy[p];
      t_[p].phase_end = &end[p];
    }
    t_[0].next = 1;
  }
  // The parser emits w at its step `step` (0 = its first step, at edge 2: the first byte is readable
  // the cycle after it entered the input FIFO).
  void emit(const Word& w, uint64_t step) { pending_.push_back({w, step}); }
  // A recorder's block of words (their steps counted from `base`, of phase `phase`) after the words
  // emitted, then runs. The block's buffer becomes the pending one (no copy); `block` receives the
  // emptied pending buffer.
  void run_block(std::vector<RecordedWord>& block, uint64_t base, uint16_t phase) {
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
  // The parser's last step (its total, for the counters).
  void set_parser_steps(uint64_t steps) { parser_steps_ = steps; }
  void run() {
    bool progress = true;
    while (progress) {
      progress = recon_.run();
      progress = idct_.run() || progress;
      progress = delta_.run() || progress;
      progress = run_parser() || progress;
    }
  }
  uint64_t cycles() const { return recon_.end_edge() + 1; }
  void finish(Estimate& e, uint16_t last_phase) {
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

 private:
  bool run_parser() {
    bool progress = false;
    Timing& p = t_[0];
    while (next_pending_ < pending_.size() && parse_.slot_known()) {
      const auto [w, step] = pending_[next_pending_];
      // the steps since the previous word, one per cycle (the first at edge 2)
      if (steps_done_ == 0) p.next = 2;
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

// The index of the lowest set bit of x != 0.
int lowest_set_bit(uint64_t x) {
#if defined(__GNUC__)
  return __builtin_ctzll(x);
#else
  int i = 0;
  while (!(x & 1)) x >>= 1, ++i;
  return i;
#endif
}

BinKind bin_kind(uint8_t logged) { return static_cast<BinKind>(logged & BinLog::kKindMask); }

// Which syntax elements the RTL decodes as one binarizer element (famc_parser's elem_state states):
// their bins run in consecutive steps, the bypass bins among them can share a step.
constexpr bool binarizer_element(SyntaxId id) {
  switch (id) {
    case SyntaxId::coded_to_original: case SyntaxId::position_delta: case SyntaxId::corner0_delta:
    case SyntaxId::corner1_delta: case SyntaxId::corner2_delta: case SyntaxId::num_clusters_minus1:
    case SyntaxId::partition_symbol: case SyntaxId::partition_run_minus1: case SyntaxId::cluster_centre:
    case SyntaxId::num_neighbours: case SyntaxId::neighbour: case SyntaxId::n_frames_minus1:
    case SyntaxId::log2_dct_length: case SyntaxId::step_d: case SyntaxId::step_b: case SyntaxId::step_residual:
    case SyntaxId::level_k_minus1: case SyntaxId::p: case SyntaxId::abs_dim_res: case SyntaxId::abs_level_minus1:
      return true;
    default:
      return false;
  }
}
// The same as a table (a load where the switch would be an indirect jump per element).
struct BinarizerTable {
  bool element[kNumSyntaxIds];
  constexpr BinarizerTable() : element() {
    for (int i = 0; i < kNumSyntaxIds; ++i) element[i] = binarizer_element(static_cast<SyntaxId>(i));
  }
};
constexpr BinarizerTable kBinarizer;

// The blocks the recorded words travel in, for every estimate of the process. A block the pipeline
// thread is done with is filled again, by any section of this or a later estimate: a section's words
// are recorded while the pipeline is still busy with the sections before it, so without the pool an
// estimate would take fresh memory for all of them, and fresh memory costs its page faults (on the
// workplace VM more than recording the words: 300 faults per estimate of chicken9 on 2 threads). At
// most kKept blocks (6 MiB) stay allocated between estimates.
class BlockPool {
 public:
  static constexpr size_t kBlock = 4096;  // words
  static BlockPool& instance() {
    static BlockPool pool;
    return pool;
  }
  std::vector<RecordedWord> get() {
    std::vector<RecordedWord> block;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        block = std::move(free_.back());
        free_.pop_back();
      }
    }
    block.reserve(kBlock);
    return block;
  }
  void put(std::vector<RecordedWord>&& block) {
    block.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    if (block.capacity() > 0 && free_.size() < kKept) free_.push_back(std::move(block));
  }

 private:
  static constexpr size_t kKept = 64;
  std::mutex mutex_;
  std::vector<std::vector<RecordedWord>> free_;
};

// The words of one section, from the thread decoding it to the pipeline thread, in blocks of the
// pool; complete() once the section is decoded (or abandon() when the decode stopped before it).
class WordQueue {
 public:
  WordQueue() : filling_(BlockPool::instance().get()) {}
  ~WordQueue() {
    BlockPool::instance().put(std::move(filling_));
    for (std::vector<RecordedWord>& block : blocks_) BlockPool::instance().put(std::move(block));
  }
  // On the worker.
  void add(const RecordedWord& w) {
    filling_.push_back(w);
    if (filling_.size() == BlockPool::kBlock) publish(false);
  }
  // On the thread that saw the segment's decode end (after the worker's last add).
  void complete() { publish(true); }
  void abandon() {
    std::lock_guard<std::mutex> lock(mutex_);
    abandoned_ = true;
    ready_.notify_all();
  }
  // On the pipeline thread: the next block into `block` (whose words are done with: back to the
  // pool); false if abandoned.
  bool take(std::vector<RecordedWord>& block, bool& last) {
    BlockPool::instance().put(std::move(block));
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !blocks_.empty() || abandoned_; });
    if (blocks_.empty()) return false;
    block = std::move(blocks_.front());
    blocks_.pop_front();
    last = complete_ && blocks_.empty();
    return true;
  }

 private:
  void publish(bool complete) {
    std::vector<RecordedWord> next;  // none after the last block
    if (!complete) next = BlockPool::instance().get();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      blocks_.push_back(std::move(filling_));
      complete_ = complete;
      ready_.notify_all();
    }
    filling_ = std::move(next);
  }
  std::vector<RecordedWord> filling_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::vector<RecordedWord>> blocks_;
  bool complete_ = false, abandoned_ = false;
};

class Scheduler final : public DecoderObserver, public DecoderSink {
 public:
  Scheduler(const ArchConfig& arch, Estimate& est) : arch_(arch), est_(est) {}

  // A section decoded beside the pipeline (the skinning section, a segment: see
  // ParallelEstimate) is watched by a scheduler of its own, a recorder (no pipeline): it counts the
  // section's parser steps from 0 and hands the words it emits, in blocks, to `out`, from which the
  // pipeline thread feeds them to this scheduler's pipeline (begin_part, part_words, end_part) while
  // the section decodes on. What a section's steps depend on beyond the section itself is the stream
  // header and K (segments: the skinning section's).
  void start_recording(const StreamHeader& header, uint32_t num_clusters, WordQueue& out) {
    header_ = header;
    num_clusters_ = num_clusters;
    queue_ = &out;
  }
  // The section's phase (as on_section makes it) and the first of its parser steps.
  void begin_part(SectionKind section, uint32_t segment) {
    section_phase(section, segment);
    part_base_ = steps_;
  }
  // Words of the section, with their steps counted from its first (run; `words` comes back empty).
  void part_words(std::vector<RecordedWord>& words) {
    pipeline_->run_block(words, part_base_, static_cast<uint16_t>(est_.phases.size() - 1));
    unrun_ = 0;
  }
  // The section's recorder is done: its steps, bins, DCT lengths and weights.
  void end_part(const Scheduler& recorder, const Estimate& recorded) {
    const Phase& part = recorded.phases.back();
    Phase& ph = est_.phases.back();
    ph.bins_regular = part.bins_regular;
    ph.bins_bypass = part.bins_bypass;
    ph.bins_terminate = part.bins_terminate;
    steps_ = part_base_ + recorder.steps_;
    max_log2_length_ = std::max(max_log2_length_, recorder.max_log2_length_);
    if (recorder.section_ == SectionKind::skinning) est_.needs.weights = recorded.needs.weights;
    flush_words();
  }

  void on_header(const StreamHeader& h) override {
    header_ = h;
    // the 40 header bytes, one per step; the header word leaves with the last
    new_phase("header", 0, 0, 0);
    pipeline_ = std::make_unique<Pipeline>(arch_, pairs_, phase_busy_, phase_end_);
    steps_ += kStreamHeaderBytes;
    emit(kStreamHdr);
  }
  void on_skinning(const SkinningOutput& s) override {
    // the cluster pairs of each vertex's prediction: its own cluster, and its neighbours' when eta
    pairs_.assign(header_.num_vertices, 1);
    for (uint32_t v = 0; v < header_.num_vertices; ++v)
      if (s.num_clusters > 1 && s.eta[v]) pairs_[v] = static_cast<uint8_t>(1 + s.neighbours[s.cluster_of_vertex[v]].size());
    clusters_ = s.num_clusters;
    for (const auto& n : s.neighbours)
      max_neighbours_ = std::max<uint32_t>(max_neighbours_, static_cast<uint32_t>(n.size()));
  }

  void on_section(const SectionEvent& e) override {
    if (e.section == SectionKind::header) return;  // its 40 bytes: on_header
    section_ = e.section;
    section_phase(e.section, e.segment);
    rows_ = 0;
    level_codings_ = 0;
    // byte count (4 raw bytes), engine start (2 bytes), one context per step
    int contexts = e.section == SectionKind::imesh      ? context_count(ContextSetId::imesh)
                   : e.section == SectionKind::skinning ? context_count(ContextSetId::skinning)
                                                        : context_count(ContextSetId::motion) +
                                                              context_count(ContextSetId::residual);
    steps_ += 4 + 2 + static_cast<uint64_t>(contexts);
    eta_bins_ = 0;
    weights_ = 0;
  }

  // The golden decoder's parse trace: the bins in a log, each element's emptied by on_syntax. The
  // engine reads a byte exactly when a bin needs a bit of a byte no bin before it used (BinLog).
  BinLog* bin_log() override { return &log_; }

  void on_syntax(const SyntaxEvent& e) override {
    if (e.section == SectionKind::header) return;
    const SyntaxId id = e.id;
    if (id == SyntaxId::end_of_section && section_ == SectionKind::skinning) {
      // before the terminating bin: the eta flags take a step per vertex (K > 1; one step for K = 1),
      // coded or not; then per vertex its weight words and its skin word, one per step
      const uint64_t V = header_.num_vertices;
      steps_ += num_clusters_ > 1 ? V - eta_bins_ : 1;
      for (uint64_t i = 0; i < weights_ + V; ++i) {
        ++steps_;
        emit(i < weights_ ? kWeight : kVtxSkin);
      }
      est_.needs.weights = weights_;
    }
    // with bypass bins after a regular one, abs_level_minus1 and its coeff_sign_flag are one element
    if (id == SyntaxId::abs_level_minus1 && arch_.bypass_per_cycle > 0) return;
    section_bins_ += log_.bins.size();
    if (kBinarizer.element[static_cast<int>(id)] || (id == SyntaxId::coeff_sign_flag && arch_.bypass_per_cycle > 0))
      element_steps();
    else
      steps_ += log_.bins.size();  // one bin per step
    log_.bins.clear();
    bypass_taken_ = log_.bypass;
    switch (id) {
      case SyntaxId::vertex_order_present:
        emit(kOrder);
        if (e.value) steps_ += header_.num_vertices;  // the seen map is cleared, one entry per step
        break;
      case SyntaxId::coded_to_original: emit(kPerm); break;
      case SyntaxId::position_delta:
        if (e.idx[1] == 2) emit(kX0);
        break;
      case SyntaxId::corner2_delta: emit(kTri); break;
      case SyntaxId::num_clusters_minus1: {
        Word w;
        w.value = static_cast<uint32_t>(e.value + 1);
        emit(kSkinK, w);
        num_clusters_ = static_cast<uint32_t>(e.value + 1);
        break;
      }
      case SyntaxId::partition_run_minus1: steps_ += static_cast<uint64_t>(e.value) + 1; break;  // the fill
      case SyntaxId::cluster_centre:
        if (e.idx[1] == 2) {
          emit(kCentre);
          if (num_clusters_ == 1) {  // one cluster: its (empty) neighbour list in a step of its own
            ++steps_;
            emit(kNbCount);
          }
        }
        break;
      case SyntaxId::num_neighbours: emit(kNbCount); break;
      case SyntaxId::neighbour: emit(kNb); break;
      case SyntaxId::eta: ++eta_bins_; break;
      case SyntaxId::neighbour_weight: ++weights_; break;
      case SyntaxId::level_two_prefix_ctx:
        if (++level_codings_ == 4) {  // the segment header word, in a step of its own
          ++steps_;
          Word w;
          w.flag = static_cast<uint8_t>(log2_length_);
          w.value = frames_;
          emit(kSegHdr, w);
        }
        break;
      case SyntaxId::n_frames_minus1: frames_ = static_cast<uint32_t>(e.value + 1); break;
      case SyntaxId::log2_dct_length: log2_length_ = static_cast<uint32_t>(e.value); break;
      case SyntaxId::coded_block_flag:
        sig_ones_ = 0;
        if (e.value == 0) row_word(0);
        else if (log2_length_ == 0) row_word(1);  // N = 1: coefficient 0, no map
        break;
      case SyntaxId::significant_coeff_flag:
        if (e.value) ++sig_ones_;
        else if (e.idx[2] + 2 == (1 << log2_length_)) row_word(sig_ones_ + 1);  // the last one inferred
        break;
      case SyntaxId::last_significant_coeff_flag:
        if (e.value) row_word(sig_ones_);
        else if (e.idx[2] + 2 == (1 << log2_length_)) row_word(sig_ones_ + 1);
        break;
      case SyntaxId::coeff_sign_flag: emit(kCoef, row_); break;
      case SyntaxId::end_of_section:
        steps_ += 2;  // alignment bits, byte count check
        count_bins();
        flush_words();
        break;
      default: break;
    }
  }

  // After the last section: the trailing-bytes check, the end word, the drain of the stream's end.
  void finish() {
    new_phase("end", 0, 0, 0);
    steps_ += 2;  // the trailing-bytes check (it reads the end marker), then the end word's step
    emit(kEnd);
    steps_ += 1;  // the drain: the end marker was read already
    est_.phases.back().parser_steps = steps_ - phase_first_step_;
    pipeline_->set_parser_steps(steps_);
    flush_words();
    pipeline_->finish(est_, static_cast<uint16_t>(est_.phases.size() - 1));
    est_.cycles = pipeline_->cycles();
    for (size_t i = 0; i < est_.phases.size(); ++i) {
      Phase& ph = est_.phases[i];
      for (int p = 0; p < kProcesses; ++p) ph.busy[p] = phase_busy_[p][i];
      ph.busy[0] = ph.parser_steps;  // the parser's steps by the section they parse
      ph.end = phase_end_[kProcesses - 1][i];
      ph.cycles = ph.end - (i == 0 ? 0 : est_.phases[i - 1].end);
      int best = 0;
      for (int p = 1; p < kProcesses; ++p)
        if (ph.busy[p] > ph.busy[best]) best = p;
      ph.bottleneck = static_cast<Process>(best);
      est_.bins_regular += ph.bins_regular;
      est_.bins_bypass += ph.bins_bypass;
      est_.bins_terminate += ph.bins_terminate;
    }
    est_.needs.clusters = clusters_;
    est_.needs.max_neighbours = max_neighbours_;
  }

  uint32_t max_frames() const { return max_frames_; }
  uint32_t max_log2_length() const { return max_log2_length_; }

 private:
  // The section's bins by kind, into its phase (at its end).
  void count_bins() {
    Phase& ph = est_.phases.back();
    ph.bins_regular += section_bins_ - log_.bypass - log_.terminate;
    ph.bins_bypass += log_.bypass;
    ph.bins_terminate += log_.terminate;
    section_bins_ = log_.bypass = log_.terminate = bypass_taken_ = 0;
  }

  // The steps of one binarizer element's bins: a bin, then (bypass_per_cycle B > 0) the bypass bins
  // after it, up to B bypass bins in the step, while at most one byte is read in the step
  // (famc_binarizer's slices). An element takes a step even without a bin (FL(0)).
  void element_steps() {
    const int B = arch_.bypass_per_cycle;
    const size_t size = log_.bins.size();
    const uint64_t bypass_bins = log_.bypass - bypass_taken_;  // the element's (the log counts them)
    uint64_t n = size;
    if (B > 0 && bypass_bins == 1 && size >= 2 && bin_kind(log_.bins[size - 1]) == BinKind::bypass) {
      // the common case (a sign after regular bins): the sign joins the last regular bin's step
      // unless both read a byte
      const uint8_t both = log_.bins[size - 2] & log_.bins[size - 1] & BinLog::kReadsByte;
      n = size - (both ? 0 : 1);
    } else if (B > 0 && bypass_bins > 0) {  // a step per bin that does not join the step before
      n = 0;
      bool read = false;
      int bypass = B;  // no step open
      const uint8_t* p = log_.bins.data();
      const uint8_t* const end = p + log_.bins.size();
      while (p != end) {
        if (end - p >= 8) {
          // A regular or terminating bin opens a step of its own: the bins before the next bypass bin
          // (among the next eight, tested at once: the I mesh's prefixes are long runs of them) are
          // a step each, and the last one's byte read is the open step's.
          uint64_t x = 0;  // bin i in byte i (one load on a little-endian machine)
          for (int i = 0; i < 8; ++i) x |= uint64_t{p[i]} << (8 * i);
          const uint64_t kind = x & 0x0303030303030303u;
          const uint64_t is_bypass = kind & ~(kind >> 1) & 0x0101010101010101u;  // kind 1
          const int before = is_bypass == 0 ? 8 : lowest_set_bit(is_bypass) / 8;
          if (before > 0) {
            n += static_cast<uint64_t>(before);
            read = p[before - 1] & BinLog::kReadsByte;
            bypass = 0;
            p += before;
            continue;
          }
        }
        const uint8_t b = *p++;
        const bool reads = b & BinLog::kReadsByte;
        const bool is_bypass = (b & BinLog::kKindMask) == static_cast<uint8_t>(BinKind::bypass);
        const bool join = is_bypass & (bypass < B) & !(read & reads);
        n += !join;
        read = (join & read) | reads;
        bypass = join ? bypass + 1 : is_bypass;
      }
    }
    steps_ += std::max<uint64_t>(n, 1);
  }

  void section_phase(SectionKind section, uint32_t segment) {
    if (section == SectionKind::imesh) new_phase("imesh", 0, 0, 0);
    if (section == SectionKind::skinning) new_phase("skinning", 0, 0, 0);
    if (section == SectionKind::segment) segment_phase(segment);
  }
  // Segment s's phase: its frames from the stream header.
  void segment_phase(uint32_t s) {
    const uint32_t first = 1 + s * header_.segment_frames;
    new_phase("segment " + std::to_string(s), s, first,
              std::min<uint32_t>(header_.segment_frames, header_.num_p_frames - first + 1));
  }
  void new_phase(const std::string& name, uint32_t segment, uint32_t first_frame, uint32_t frames) {
    if (!est_.phases.empty()) est_.phases.back().parser_steps = steps_ - phase_first_step_;
    Phase ph;
    ph.name = name;
    ph.segment = segment;
    ph.first_frame = first_frame;
    ph.frames = frames;
    est_.phases.push_back(ph);
    phase_first_step_ = steps_;
    for (auto& b : phase_busy_) b.push_back(0);
    for (auto& e : phase_end_) e.push_back(0);
    if (frames > max_frames_) max_frames_ = frames;
  }

  // A DCT row's side information is complete: its row word, with the number of its coefficients.
  void row_word(uint32_t coefficients) {
    const uint32_t K = num_clusters_;
    row_ = Word{};
    row_.value = coefficients;
    if (rows_ < 12 * K) {
      row_.flag = 0;
    } else {
      row_.flag = static_cast<uint8_t>(1 + (rows_ - 12 * K) % 3);
      row_.vertex = (rows_ - 12 * K) / 3;
    }
    ++rows_;
    if (log2_length_ > max_log2_length_) max_log2_length_ = log2_length_;
    emit(kRow, row_);
  }

  // The word leaves the parser at its current step (the last one counted). The pipeline runs every
  // few thousand words, so that the words in flight stay few.
  // A recorder (no pipeline) keeps the word instead.
  void emit(uint8_t kind, Word w = {}) {
    w.kind = kind;
    w.phase = static_cast<uint16_t>(est_.phases.size() - 1);
    if (!pipeline_) {
      queue_->add({w, steps_ - 1});
      return;
    }
    pipeline_->emit(w, steps_ - 1);
    if (++unrun_ == 4096) flush_words();
  }
  void flush_words() {
    unrun_ = 0;
    if (pipeline_) pipeline_->run();
  }

  const ArchConfig& arch_;
  Estimate& est_;
  StreamHeader header_;
  std::unique_ptr<Pipeline> pipeline_;  // none in a recorder
  WordQueue* queue_ = nullptr;           // a recorder's words go there
  uint64_t part_base_ = 0;               // the first parser step of the section being appended
  std::vector<uint8_t> pairs_;
  std::vector<uint64_t> phase_busy_[kProcesses], phase_end_[kProcesses];
  BinLog log_;
  uint32_t unrun_ = 0;
  SectionKind section_ = SectionKind::header;
  uint64_t steps_ = 0, phase_first_step_ = 0, eta_bins_ = 0, weights_ = 0;
  uint64_t section_bins_ = 0;  // the bins of the section so far (by kind: count_bins)
  uint64_t bypass_taken_ = 0;  // the log's bypass bins of the elements before
  uint32_t num_clusters_ = 1, clusters_ = 1, max_neighbours_ = 0, rows_ = 0, level_codings_ = 0;
  uint32_t frames_ = 0, log2_length_ = 0, sig_ones_ = 0, max_frames_ = 0, max_log2_length_ = 0;
  Word row_;
};

// A section decoded into a recorder of its own: what it records into and where its words go.
struct PartRecorder {
  SectionKind section;
  uint32_t segment;
  Estimate recorded;  // its one phase: the section
  WordQueue words;
  Scheduler scheduler;
  const SkinningOutput* skinning = nullptr;  // the skinning section's output, once decoded
  bool complete = false;
  PartRecorder(SectionKind kind, uint32_t s, const ArchConfig& arch, const StreamHeader& h, uint32_t num_clusters)
      : section(kind), segment(s), scheduler(arch, recorded) {
    scheduler.start_recording(h, num_clusters, words);
  }
};

// The estimate on several threads. The golden decoder's parse of a section needs only the stream
// header (and, for a segment, the skinning section: dec/decoder.h), so the calling thread decodes the
// I mesh, watched by the scheduler itself, while a decoder thread decodes the skinning section and the
// segments (on `threads` - 1 workers; 1: on the decoder thread), each into a recorder of its own.
// Once the I mesh is decoded, the calling thread feeds the recorders' words to the scheduler's
// pipeline in stream order as they come. On 2 cores that is one thread per core, and the longer
// path (the I mesh, then the pipeline) does not wait for a thread to start. The status is the first
// error in stream order, as the sequential decode reports it.
class ParallelEstimate final : public DecoderSink {
 public:
  ParallelEstimate(const ArchConfig& arch, Scheduler& main) : arch_(arch), main_(main) {}

  Status run(ByteSource& src, unsigned threads) {
    StreamStart start;
    SectionBytes imesh_bytes, skinning_bytes;
    const Status header = decode_stream_header(src, start.header, &main_);
    if (!header.ok()) return header;
    main_.on_header(start.header);
    if (!read_section(src, imesh_bytes)) return Status::of(ErrorId::imesh_truncated);
    Status rest;  // the skinning section's and the segments' status
    std::thread decoder([&] {
      rest = decode_rest(src, start, skinning_bytes, threads);
      if (rest.ok()) {
        end_of_parts();
      } else {
        stop();
      }
    });
    ImeshOutput imesh_out;  // the segments' parse does not read it
    const Status imesh_status = decode_imesh_section(imesh_bytes, start.header, imesh_out, &main_);
    if (imesh_status.ok()) feed_pipeline();
    decoder.join();
    return imesh_status.ok() ? rest : imesh_status;
  }

  // Segments end in stream order: the oldest segment not yet complete is this one.
  void on_segment(const SegmentOutput&) override {
    PartRecorder* part;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      part = segments_[segments_done_++];
    }
    complete(*part);
  }

 private:
  // On the decoder thread: the skinning section and the segments, each into a recorder.
  Status decode_rest(ByteSource& src, StreamStart& start, SectionBytes& skinning_bytes, unsigned threads) {
    if (!read_section(src, skinning_bytes)) return Status::of(ErrorId::skinning_truncated);
    PartRecorder* skinning = add(SectionKind::skinning, 0, start.header, 1);
    const Status st = decode_skinning_section(skinning_bytes, start.header, start.skinning, &skinning->scheduler);
    if (!st.ok()) return st;
    skinning->skinning = &start.skinning;
    complete(*skinning);
    SegmentObservers observers;
    observers.segment = [&](uint32_t s) -> DecoderObserver* {
      PartRecorder* part = add(SectionKind::segment, s, start.header, start.skinning.num_clusters);
      std::lock_guard<std::mutex> lock(mutex_);
      segments_.push_back(part);
      return &part->scheduler;
    };
    return decode_segments_parallel(src, start, *this, threads - 1, &observers);
  }

  PartRecorder* add(SectionKind kind, uint32_t segment, const StreamHeader& h, uint32_t num_clusters) {
    std::lock_guard<std::mutex> lock(mutex_);
    parts_.push_back(std::make_unique<PartRecorder>(kind, segment, arch_, h, num_clusters));
    added_.notify_all();
    return parts_.back().get();
  }
  // Called after the part's last word, on the thread that decoded it or saw its decode end.
  void complete(PartRecorder& part) {
    std::lock_guard<std::mutex> lock(mutex_);  // the pipeline thread drops a part under this lock
    part.complete = true;
    part.words.complete();
  }
  // Every part is complete: the pipeline takes them all, then ends.
  void end_of_parts() {
    std::lock_guard<std::mutex> lock(mutex_);
    decoding_ = false;
    added_.notify_all();
  }
  // Abandons the parts not complete (the decode failed): the pipeline ends.
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    decoding_ = false;
    for (auto& part : parts_)
      if (!part->complete) part->words.abandon();
    added_.notify_all();
  }

  void feed_pipeline() {
    std::vector<RecordedWord> block;
    feed_parts(block);
    BlockPool::instance().put(std::move(block));
  }
  void feed_parts(std::vector<RecordedWord>& block) {
    for (;;) {
      PartRecorder* part;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        added_.wait(lock, [&] { return !parts_.empty() || !decoding_; });
        if (parts_.empty()) return;
        part = parts_.front().get();
      }
      main_.begin_part(part->section, part->segment);
      bool last = false;
      while (!last) {
        if (!part->words.take(block, last)) return;  // abandoned: the decode failed
        main_.part_words(block);
      }
      main_.end_part(part->scheduler, part->recorded);
      if (part->skinning) main_.on_skinning(*part->skinning);  // before the segments' words
      std::lock_guard<std::mutex> lock(mutex_);
      parts_.pop_front();
    }
  }

  const ArchConfig& arch_;
  Scheduler& main_;
  std::mutex mutex_;
  std::condition_variable added_;
  std::deque<std::unique_ptr<PartRecorder>> parts_;  // in stream order, until the pipeline took them
  std::vector<PartRecorder*> segments_;             // the segment parts, for on_segment
  size_t segments_done_ = 0;
  bool decoding_ = true;
};

// Bins of UEGk(k, uCoff) for `value` (docs/bitstream.md, "Binarizations"): the truncated-unary prefix,
// then the Exp-Golomb prefix and suffix; `regular` receives the prefix bins (on contexts).
uint64_t uegk_bins(uint64_t value, unsigned k, unsigned ucoff, uint64_t& regular) {
  if (value < ucoff) {
    regular = value + 1;
    return value + 1;
  }
  regular = ucoff;
  uint64_t v = value - ucoff, ones = 0;
  while (v >= (uint64_t{1} << k)) {
    v -= uint64_t{1} << k;
    ++ones;
    ++k;
  }
  return ucoff + ones + 1 + k;
}

void fill_needs(const Estimate& e, uint32_t triangles, uint32_t max_frames, uint32_t max_log2_length, Needs& n) {
  n.vertices = e.vertices;
  n.triangles = triangles;
  n.max_segment_frames = max_frames;
  n.max_dct_length = 1u << max_log2_length;
  const uint64_t V = n.vertices, W = n.weights, K = n.clusters, N = n.max_dct_length, F = max_frames;
  // the memories of rtl_sim/, sized for the stream (widths as there)
  n.memories = {
      {"vertex order seen map (imesh)", V},
      {"cluster and eta per vertex (skinning)", V * (6 + 1)},
      {"neighbour weight list (skinning)", W * 13},
      {"context states", 512 * 7},
      {"significant positions (DCT row)", 64 * 6},
      {"residuals and level history (delta)", 64 * 19 + 4 * 33 * N * 18},
      {"coefficients of a row (dequant_idct)", 64 * 32},
      {"x0, cluster, eta, own weight per vertex (recon)", V * (48 + 6 + 1 + 13)},
      {"neighbour weights (recon)", W * 13},
      {"centres and neighbour lists (recon)", K * 48 + K * 8 * 6},
      {"segment motion D, b (recon)", F * K * (9 * 28 + 3 * 32)},
      {"residual rows of a vertex (recon)", 3 * N * 27},
  };
  n.memory_bits = 0;
  for (const auto& m : n.memories) n.memory_bits += m.bits;
  // the RTL's hardware profile (rtl_sim/famc_pkg.sv)
  if (V > 16384) n.above_profile.push_back("num_vertices " + std::to_string(V) + " > 16384");
  if (triangles > 32768) n.above_profile.push_back("num_triangles " + std::to_string(triangles) + " > 32768");
  if (W > 8 * 16384) n.above_profile.push_back("neighbour weights " + std::to_string(W) + " > 131072");
}

}  // namespace

uint64_t worst_case_frame_cycles(const ArchConfig& arch) {
  // The profile's largest segment: V 16384, K 64, N = n = 64, every row at the largest code of each
  // element. At every clock edge but the first some process does a step (a process waits only for
  // its input, and the parser never does), so a stream's cycles are at most 1 + the sum of the
  // processes' busy cycles; per frame, that sum per segment over its frames. The parser is bounded by
  // one step per bin (bins that share a cycle only make it shorter).
  const uint64_t V = 16384, K = 64, N = 64, n = 64, rows = 12 * K + 3 * V;
  uint64_t reg = 0;
  const uint64_t p_bins = 1 + uegk_bins(32, 0, 16, reg);                           // skip_flag, p <= 32
  const uint64_t dimres_bins = uegk_bins(N, 0, 16, reg) + 1;                       // |dim res| <= f_max, sign
  uint64_t level_bins = 0;
  for (unsigned k = 1; k <= 8; ++k)
    level_bins = std::max(level_bins, uegk_bins(2 * uint64_t{profile::kMaxAbsLevel} - 1, k, 16, reg) + 1);
  const uint64_t row_bins = p_bins + dimres_bins + 1 + 2 * (N - 1) + N * level_bins;  // cbf, map, levels
  const uint64_t parser = rows * row_bins;
  const uint64_t delta = rows * (1 + N + 1 + N);
  const uint64_t idct = rows * (1 + N + n * ((N + static_cast<uint64_t>(arch.idct_lanes) - 1) / arch.idct_lanes));
  const uint64_t recon = rows * n + V * n * (1 + 8);
  return (parser + delta + idct + recon + n - 1) / n;
}

Estimate estimate(const uint8_t* data, size_t size, const ArchConfig& arch, unsigned threads) {
  Estimate e;
  e.arch = arch;
  StreamHeader h;
  {
    MemoryByteSource peek(data, size);
    const Status st = read_stream_header(peek, h);
    if (!st.ok()) {
      e.status = st;
      return e;
    }
  }
  if (h.entropy_coder != EntropyCoder::coder2 && h.entropy_coder != EntropyCoder::coder3) {
    e.status = Status::of(ErrorId::hw_entropy_coder);
    return e;
  }
  e.vertices = h.num_vertices;
  e.frames = h.num_p_frames;
  e.segments = h.num_segments();
  Scheduler scheduler(arch, e);
  MemoryByteSource src(data, size);
  if (threads == 1) {
    e.status = decode_stream(src, scheduler, &scheduler);
  } else {
    ParallelEstimate parallel(arch, scheduler);
    e.status = parallel.run(src, threads);
  }
  if (!e.status.ok()) {  // no estimate: nothing of what the decode reached before it stopped
    Estimate failed;
    failed.status = e.status;
    failed.arch = arch;
    return failed;
  }
  scheduler.finish();
  fill_needs(e, h.num_triangles, scheduler.max_frames(), scheduler.max_log2_length(), e.needs);
  e.worst_case_frame_cycles = worst_case_frame_cycles(arch);
  return e;
}

}  // namespace famc::cycles
