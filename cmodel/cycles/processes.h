// The estimator's model of the three processes after the parser (rtl_sim/famc_delta.sv,
// famc_dequant_idct.sv, famc_recon.sv; docs/cycles.md, "The model"): each reads its input link
// word by word and takes the RTL process's steps per word. Header only: Pipeline::run
// (cycles/pipeline.cpp) is the one caller, and inlines their hot loops (always_inline: the compiler
// would not inline a function this large whose other callers it cannot see).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cycles/link.h"

namespace famc::cycles::detail {

// famc_delta: one step per word in; after a row's coefficients, a step for its level-row word, then
// one step per level out (N per row).
class Delta {
 public:
  Delta(Link& in, Link& out, Timing& t) : in_(in), out_(out), t_(t) {}
  [[gnu::always_inline]] bool run() {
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

// famc_dequant_idct: one step per word in and per level of a row, then ceil(N / lanes) steps per
// output sample (one per frame of the segment).
class DequantIdct {
 public:
  DequantIdct(Link& in, Link& out, Timing& t, int lanes) : in_(in), out_(out), t_(t), lanes_(lanes) {}
  [[gnu::always_inline]] bool run() {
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

// famc_recon: one step per word in, then one per (frame, cluster pair) of a vertex's prediction.
class Recon {
 public:
  Recon(Link& in, OutputFifo& out, Timing& t, const std::vector<uint8_t>& pairs)
      : in_(in), out_(out), t_(t), pairs_(pairs) {}
  [[gnu::always_inline]] bool run() {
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

}  // namespace famc::cycles::detail
