// What the four processes of the famc HLS decoder (Parser, Delta, DequantIdct, Recon) share: the
// output register (the one word a process has produced and not yet written to its output FIFO) and
// the iteration around it, one per clock cycle (the body of the process's pipelined loop):
//
//   - a held word blocks everything else: the iteration only writes it, or stalls on a full FIFO;
//   - otherwise the process does its own work (Derived::work(in); false: it stalled on its input, and
//     nothing changed), which may load a word; the word is written in the same iteration if the FIFO
//     has room.
//
// A process derives from Process<Derived, Word, Stats> and provides work(in) and finished(); the two
// processes between the parser and the reconstruction derive from ChainProcess, which adds the
// in-band status handling they share.
#pragma once

#include <cstdint>

#include "famc_hls_probe.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
// The counters every process keeps (instrumentation, not hardware); each process's stats add its own.
struct ProcessStats {
  uint64_t steps = 0;      // iterations while the stream ran
  uint64_t stall_in = 0;   // of those: waiting for an input word
  uint64_t stall_out = 0;  // of those: waiting for room in the output FIFO
  uint64_t tokens = 0;     // words written
};
#endif

template <class Derived, class Word, class Stats>
class Process {
 public:
  // One iteration. Returns true when it did something (false: a stall, or the stream has ended).
  template <class In, class Out>
  bool step(In& in, Out& out) {
    Derived& process = static_cast<Derived&>(*this);
    if (process.finished()) return false;  // idle until reset() for the next stream
#ifndef __SYNTHESIS__
    ++stats.steps;
#endif
    if (held_) {  // nothing else happens until the held word is written
      if (out.full()) {
#ifndef __SYNTHESIS__
        ++stats.stall_out;
#endif
        return false;
      }
      write_held(out);
      return true;
    }
    if (!process.work(in)) {
#ifndef __SYNTHESIS__
      ++stats.stall_in;
#endif
      return false;
    }
    if (held_ && !out.full()) write_held(out);
    return true;
  }

#ifndef __SYNTHESIS__
  Stats stats;
  Probe* probe = nullptr;
  bool holds_word() const { return held_; }  // the next iteration only writes the held word
  unsigned probe_segments = 0;  // segment headers seen in this stream (the probe's segment numbers)
#endif

 protected:
  void reset_output() {
#ifndef __SYNTHESIS__
    probe_segments = 0;
#endif
    held_ = false;
    holds_last_ = false;
    last_written_ = false;
  }
  // Loads the output register. last: the stream's last word on this link (the process has finished
  // once it is written).
  void emit(const Word& w, bool last = false) {
    word_ = w;
    held_ = true;
    holds_last_ = last;
  }
  bool last_written() const { return last_written_; }

 private:
  template <class Out>
  void write_held(Out& out) {
    out.write(word_);
    held_ = false;
#ifndef __SYNTHESIS__
    ++stats.tokens;
#endif
    if (holds_last_) last_written_ = true;
  }

  Word word_;
  bool held_ = false, holds_last_ = false, last_written_ = false;
};

// The in-band status of a process between the parser and the reconstruction (Delta, DequantIdct):
// every link carries exactly one end token per stream. An upstream end token is forwarded and ends
// the stream here too; an own error sends an end token with it and then discards the input up to the
// upstream end token (tokens keep stream order, so the first error in stream order reaches the output).
template <class Derived, class Stats>
class ChainProcess : public Process<Derived, Token, Stats> {
 public:
  // True once the stream's end token has been written (or, after an own error, read from upstream).
  bool finished() const { return this->last_written() || drained_; }

 protected:
  enum class Input : uint8_t {
    empty,    // no token: the iteration stalls
    handled,  // an end token forwarded, or a token discarded after an own error
    token,    // a token for the process
  };
  void reset_chain() {
    this->reset_output();
    draining_ = false;
    drained_ = false;
  }
  // Reads the next input token.
  template <class In>
  Input next_token(In& in, Token& tk) {
    if (in.empty()) return Input::empty;
    tk = in.read();
    const bool end = kind_of(tk) == famc::TokenKind::end;
    if (draining_) {
      if (end) drained_ = true;
      return Input::handled;
    }
    if (!end) return Input::token;
    this->emit(tk, true);
    return Input::handled;
  }
  void fail(famc::ErrorId error, famc::ProcessId process) {
    this->emit(end_token(error, process));
    draining_ = true;
  }

 private:
  bool draining_ = false, drained_ = false;
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
