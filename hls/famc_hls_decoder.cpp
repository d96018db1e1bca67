#include "famc_hls_decoder.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

const char* depths_name(Depths d) {
  switch (d) {
    case Depths::standard: return "standard";
    case Depths::minimal: return "minimal";
    case Depths::deep: return "deep";
  }
  return "?";
}

namespace {
StatusOut testbench_status(famc::ErrorId e) {  // the testbench's own verdicts: deadlock, cycle budget
  StatusOut s;
  s.code = to_word(famc::error_status(e));
  s.error = to_word(e);
  s.process = to_word(famc::ProcessId::testbench);
  return s;
}

template <class S>
FifoReport report(const S& s) {
  FifoReport r;
  r.depth = S::depth;
  r.peak = s.peak();
  r.words = s.writes();
  return r;
}

uint64_t busy_cycles(const ProcessStats& s) { return s.steps - s.stall_in - s.stall_out; }

// The phase a process between the parser and the output works on: the phase of the last word it took
// (rtl_sim/probes/famc_phase_probe.sv). A word belongs to the phase of its section.
class WordPhase {
 public:
  template <class S>
  void before(const S& in) {
    size_ = in.size();
    writes_ = in.writes();
    next_ = in.empty() ? famc::TokenKind::none : kind_of(in.front());
  }
  // After the cycle: the phase of this cycle's word, if the process took one.
  template <class S>
  unsigned after(const S& in) {
    const bool took = size_ + static_cast<int>(in.writes() - writes_) > in.size();
    if (!took) return phase_;
    switch (next_) {
      case famc::TokenKind::stream_hdr:
        phase_ = 0;
        segments_ = 0;
        break;
      case famc::TokenKind::order:
      case famc::TokenKind::perm:
      case famc::TokenKind::x0:
      case famc::TokenKind::tri: phase_ = 1; break;
      case famc::TokenKind::skin_k:
      case famc::TokenKind::centre:
      case famc::TokenKind::nb_count:
      case famc::TokenKind::nb:
      case famc::TokenKind::weight:
      case famc::TokenKind::vtx_skin: phase_ = 2; break;
      case famc::TokenKind::seg_hdr: phase_ = 3 + segments_++; break;
      case famc::TokenKind::end: phase_ = 3 + segments_; break;
      default: break;  // a segment's rows, levels and samples: its phase
    }
    return phase_;
  }

 private:
  int size_ = 0;
  uint64_t writes_ = 0;
  famc::TokenKind next_ = famc::TokenKind::none;
  unsigned phase_ = 0, segments_ = 0;
};

// Each cycle's figures attributed to the phases (DecodeReport::phases), as famc cycles and the RTL's
// probes attribute them.
class PhaseCounter {
 public:
  explicit PhaseCounter(std::vector<PhaseReport>& phases) : phases_(phases) { phases_.clear(); }
  template <class F>
  void before(const F& f, const Parser& parser, const Delta& delta, const DequantIdct& dequant_idct,
              const Recon& recon) {
    parser_phase_ = parser.current_phase();
    parser_held_ = parser.holds_word();
    parser_ = parser.stats;
    busy_[0] = busy_cycles(delta.stats);
    busy_[1] = busy_cycles(dequant_idct.stats);
    busy_[2] = busy_cycles(recon.stats);
    words_[0].before(f.parse);
    words_[1].before(f.levels);
    words_[2].before(f.samples);
  }
  template <class F>
  void after(uint64_t cycle, const F& f, const Parser& parser, const Delta& delta, const DequantIdct& dequant_idct,
             const Recon& recon) {
    // a completed step of the parser: an iteration that did its work (not one that only wrote its held word)
    const bool step = !parser_held_ && parser.stats.steps > parser_.steps && parser.stats.stall_in == parser_.stall_in;
    if (step) {
      const Parser::Phase p = parser_phase_;
      if (p == Parser::STREAM_HEADER) {
        parser_at_ = 0;
      } else if (p != parser_last_ && (p == Parser::SECTION_START ||
                                       ((p == Parser::TRAILING_BYTES || p == Parser::END_OF_STREAM) &&
                                        parser_last_ != Parser::TRAILING_BYTES))) {
        ++parser_at_;  // a section's byte count, or the stream's end, begins the next phase
      }
      parser_last_ = p;
    }
    const unsigned at[3] = {words_[0].after(f.parse), words_[1].after(f.levels), words_[2].after(f.samples)};
    const uint64_t busy[3] = {busy_cycles(delta.stats) - busy_[0], busy_cycles(dequant_idct.stats) - busy_[1],
                              busy_cycles(recon.stats) - busy_[2]};
    unsigned most = parser_at_;
    for (unsigned a : at) most = a > most ? a : most;
    if (most >= phases_.size()) phases_.resize(most + 1);
    PhaseReport& ph = phases_[parser_at_];
    ph.bins_regular += parser.stats.bins_regular - parser_.bins_regular;
    ph.bins_bypass += parser.stats.bins_bypass - parser_.bins_bypass;
    ph.bins_terminate += parser.stats.bins_terminate - parser_.bins_terminate;
    ph.parser_steps += step;
    for (int k = 0; k < 3; ++k) phases_[at[k]].busy[k] += busy[k];
    if (busy[2]) phases_[at[2]].end = cycle;
  }

 private:
  std::vector<PhaseReport>& phases_;
  Parser::Phase parser_phase_ = Parser::STREAM_HEADER, parser_last_ = Parser::STREAM_HEADER;
  bool parser_held_ = false;
  unsigned parser_at_ = 0;
  ParserStats parser_;
  uint64_t busy_[3] = {0, 0, 0};
  WordPhase words_[3];  // delta, dequant_idct, recon
};
}  // namespace

template <class F>
DecodeReport Decoder::run(F& f, const uint8_t* data, size_t size, OutputSink& sink, uint64_t max_cycles) {
  f.reset();
  parser_.reset();
  delta_.reset();
  dequant_idct_.reset();
  recon_.reset();
  parser_.stats = {};
  delta_.stats = {};
  dequant_idct_.stats = {};
  recon_.stats = {};
  DecodeReport rep;
  PhaseCounter phases(rep.phases);
  size_t src = 0;
  bool eos_sent = false;
  bool done = false;
  uint64_t cycle = 0;
  while (!done) {
    if (max_cycles != 0 && cycle >= max_cycles) {
      rep.watchdog = true;
      rep.status = testbench_status(famc::ErrorId::tb_watchdog);
      break;
    }
    ++cycle;
    bool progress = false;
    if (count_phases_) phases.before(f, parser_, delta_, dequant_idct_, recon_);
    // sink (the consumer of the output stream)
    if (!f.out.empty()) {
      const OutToken t = f.out.read();
      sink.on_token(t);
      progress = true;
      if (kind_of(t) == famc::OutKind::end) {
        rep.status.code = get(t, out::end::status);
        rep.status.error = get(t, out::end::error);
        rep.status.process = get(t, out::end::process);
        done = true;
      }
    }
    // the processes, consumers first: a word written in a cycle is read in the next one
    progress |= recon_.step(f.samples, f.out);
    progress |= dequant_idct_.step(f.levels, f.samples);
    progress |= delta_.step(f.parse, f.levels);
    progress |= parser_.step(f.in, f.parse);
    // source (the producer of the byte stream)
    if (!eos_sent && !f.in.full()) {
      InByte b;
      if (src < size) {
        b.data = data[src++];
        b.eos = false;
      } else {
        b.data = 0;
        b.eos = true;
        eos_sent = true;
      }
      f.in.write(b);
      progress = true;
    }
    if (count_phases_) phases.after(cycle, f, parser_, delta_, dequant_idct_, recon_);
    if (!progress && !done) {
      rep.deadlock = true;
      rep.status = testbench_status(famc::ErrorId::tb_deadlock);
      break;
    }
  }
  rep.cycles = cycle;
  rep.fifo_in = report(f.in);
  rep.fifo_parse = report(f.parse);
  rep.fifo_levels = report(f.levels);
  rep.fifo_samples = report(f.samples);
  rep.fifo_out = report(f.out);
  rep.parser = parser_.stats;
  rep.delta = delta_.stats;
  rep.dequant_idct = dequant_idct_.stats;
  rep.recon = recon_.stats;
  return rep;
}

DecodeReport Decoder::decode(const uint8_t* data, size_t size, OutputSink& sink, Depths depths,
                             uint64_t max_cycles) {
  switch (depths) {
    case Depths::minimal: return run(minimal_, data, size, sink, max_cycles);
    case Depths::deep: return run(deep_, data, size, sink, max_cycles);
    default: return run(standard_, data, size, sink, max_cycles);
  }
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
