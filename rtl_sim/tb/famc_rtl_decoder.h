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
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <verilated.h>
#include <verilated_fst_c.h>

#include "dec/decoder_observer.h"
#include "famc_hls_output.h"

namespace famc_rtl {

struct RunOptions {
  uint64_t seed = 1;        // input gaps and output back-pressure
  double stall = 0.0;       // probability of a gap in the input and of a not-ready output, per cycle
  uint64_t max_cycles = 0;  // watchdog: 0 = none
  famc::DecoderObserver* observer = nullptr;
  std::string trace_path;   // FST waveform ("" = none)
};

// The result: the HLS model's report (status, cycles, per-process counters, FIFO peaks), filled from
// the RTL's probes so that famc_rtl_run prints the same table as famc_hls_run.
using Report = famc_hls::DecodeReport;

// Deterministic random numbers for the stall patterns (splitmix64).
class Random {
 public:
  explicit Random(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  bool chance(double p) { return p > 0 && static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }

 private:
  uint64_t s_;
};

// Rebuilds the golden decoder's stage events from the probes, cycle by cycle.
class StageEvents {
 public:
  StageEvents(famc::DecoderObserver& obs, uint32_t segment_frames) : obs_(obs), segment_frames_(segment_frames) {}
  void bin(const famc::BinEvent& e) { obs_.on_bin(e); }
  // A level of the current row of the delta prediction (rows arrive level by level, k = 0 .. N - 1).
  void level(int array, uint32_t row, uint32_t p, uint32_t f, uint32_t length, int32_t value) {
    if (level_row_.levels.empty()) {
      if (array == 0 && row == 0) ++segment_;
      level_row_ = {segment_, array, row, p, f, length, {}};
    }
    level_row_.levels.push_back(value);
    if (level_row_.levels.size() == length) {
      rows_.push_back(std::move(level_row_));
      level_row_ = {};
    }
  }
  void coeff(int32_t value) { coeffs_.push_back(value); }
  // An output of the inverse DCT; after the row's n-th the row is complete.
  void sample(int64_t value, uint32_t outputs) {
    samples_.push_back(value);
    if (samples_.size() < outputs || rows_.empty()) return;
    const LevelRow& r = rows_.front();
    obs_.on_row({static_cast<uint32_t>(r.segment), r.array, r.row, r.p, r.f, r.length, outputs, r.levels.data(),
                 coeffs_.data(), samples_.data()});
    rows_.pop_front();
    coeffs_.clear();
    samples_.clear();
  }
  void vertex(uint32_t vertex, uint32_t frame, const int64_t prediction[3], const uint16_t position[3]) {
    const uint32_t segment = segment_frames_ ? (frame - 1) / segment_frames_ : 0;
    obs_.on_vertex({segment, vertex, frame, {prediction[0], prediction[1], prediction[2]}, {0, 0, 0},
                    {position[0], position[1], position[2]}});
  }

 private:
  struct LevelRow {
    int segment = -1;
    int array = 0;
    uint32_t row = 0, p = 0, f = 0, length = 0;
    std::vector<int32_t> levels;
  };
  famc::DecoderObserver& obs_;
  uint32_t segment_frames_;
  int segment_ = -1;
  LevelRow level_row_;
  std::deque<LevelRow> rows_;
  std::vector<int32_t> coeffs_;
  std::vector<int64_t> samples_;
};

inline int64_t sign_extend(uint64_t v, int bits) {
  const uint64_t m = uint64_t{1} << (bits - 1);
  v &= (bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1);
  return static_cast<int64_t>((v ^ m) - m);
}

// The decoder of one configuration (Top: a Verilated famc_dec_top). Probe names are Verilator's
// flattened names of the signals marked public_flat_rd in rtl_sim/.
template <class Top>
class Decoder {
 public:
  Decoder() : ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->traceEverOn(true);
    top_ = std::make_unique<Top>(ctx_.get());
  }
  ~Decoder() {
    if (top_) top_->final();
  }

  // Decodes one stream from reset (the processes also restart by themselves after a stream's end:
  // decode_many runs streams back to back).
  Report decode(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) {
    reset();
    return run(data, size, sink, opt);
  }

 private:
  void tick() {
    top_->clk_i = 1;
    top_->eval();
    if (trace_) trace_->dump(static_cast<uint64_t>(2 * ++edges_));
    top_->clk_i = 0;
    top_->eval();
    if (trace_) trace_->dump(static_cast<uint64_t>(2 * edges_ + 1));
  }
  void reset() {
    top_->clk_i = 0;
    top_->rst_ni = 0;
    top_->in_valid_i = 0;
    top_->out_ready_i = 0;
    top_->eval();
    tick();
    top_->rst_ni = 1;
    top_->eval();
  }

  Report run(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) {
    auto* r = top_->rootp;
    if (!opt.trace_path.empty()) {
      trace_ = std::make_unique<VerilatedFstC>();
      top_->trace(trace_.get(), 99);
      trace_->open(opt.trace_path.c_str());
    }
    const uint32_t segment_frames = size > 9 ? data[9] : 0;
    std::unique_ptr<StageEvents> events;
    if (opt.observer) events = std::make_unique<StageEvents>(*opt.observer, segment_frames);
    Random rng(opt.seed);
    Report rep;
    size_t src = 0;
    bool eos_sent = false, done = false;
    uint64_t cycle = 0, idle = 0, abs_bytes = 0;
    int peak_in = 0, peak_parse = 0, peak_levels = 0, peak_samples = 0, peak_out = 0;
    while (!done) {
      if (opt.max_cycles != 0 && cycle >= opt.max_cycles) {
        rep.watchdog = true;
        set_testbench_status(rep, famc::ErrorId::tb_watchdog);
        break;
      }
      // the environment of this cycle
      const bool offer = !eos_sent && !rng.chance(opt.stall);
      top_->in_valid_i = offer;
      top_->in_eos_i = src >= size;
      top_->in_data_i = src < size ? data[src] : 0;
      top_->out_ready_i = !rng.chance(opt.stall);
      top_->eval();
      ++cycle;
      const bool in_fire = top_->in_valid_i && top_->in_ready_o;
      const bool out_fire = top_->out_valid_o && top_->out_ready_i;
      bool progress = in_fire || out_fire;

      // the probes of this cycle (they describe what the coming edge does)
      if (r->famc_dec_top__DOT__u_parser__DOT__probe_data_byte) ++abs_bytes;
      if (r->famc_dec_top__DOT__u_parser__DOT__probe_bin_valid) {
        const unsigned kind = r->famc_dec_top__DOT__u_parser__DOT__probe_bin_kind;
        (kind == 0 ? rep.parser.bins_regular : kind == 1 ? rep.parser.bins_bypass : rep.parser.bins_terminate)++;
        if (events) {
          famc::BinEvent e{};
          e.kind = static_cast<famc::BinKind>(kind);
          e.ctx = -1;
          if (kind == 0) {
            const unsigned before = r->famc_dec_top__DOT__u_parser__DOT__probe_ctx_before;
            const unsigned after = r->famc_dec_top__DOT__u_parser__DOT__probe_ctx_after;
            e.ctx = static_cast<int16_t>(r->famc_dec_top__DOT__u_parser__DOT__probe_bin_ctx);
            e.state_before = static_cast<uint8_t>(before >> 1);
            e.mps_before = static_cast<uint8_t>(before & 1);
            e.state_after = static_cast<uint8_t>(after >> 1);
            e.mps_after = static_cast<uint8_t>(after & 1);
          }
          e.bin = r->famc_dec_top__DOT__u_parser__DOT__probe_bin;
          e.range = r->famc_dec_top__DOT__u_parser__DOT__probe_range;
          e.offset = r->famc_dec_top__DOT__u_parser__DOT__probe_offset;
          e.bit_position = abs_bytes * 8 - r->famc_dec_top__DOT__u_parser__DOT__probe_cache_bits;
          events->bin(e);
        }
      }
      if (r->famc_dec_top__DOT__u_delta__DOT__probe_level_valid) {
        ++rep.delta.levels;
        if (r->famc_dec_top__DOT__u_delta__DOT__probe_predicted) ++rep.delta.adds;
        if (events)
          events->level(r->famc_dec_top__DOT__u_delta__DOT__probe_array, r->famc_dec_top__DOT__u_delta__DOT__probe_row,
                        r->famc_dec_top__DOT__u_delta__DOT__probe_p, r->famc_dec_top__DOT__u_delta__DOT__probe_f,
                        r->famc_dec_top__DOT__u_delta__DOT__probe_length,
                        static_cast<int32_t>(sign_extend(r->famc_dec_top__DOT__u_delta__DOT__probe_level, 20)));
      }
      if (r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_coeff_valid) {
        ++rep.idct.dequant_mults;
        if (events) events->coeff(static_cast<int32_t>(r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_coeff));
      }
      rep.idct.idct_macs += r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_macs;
      rep.idct.idct_macs_nonzero += r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_macs_nonzero;
      rep.idct.rows += r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_row_in;
      rep.delta.rows += r->famc_dec_top__DOT__u_delta__DOT__probe_row_out;
      rep.recon.pair_steps += r->famc_dec_top__DOT__u_recon__DOT__probe_pair_step;
      rep.parser.bytes += r->famc_dec_top__DOT__u_parser__DOT__probe_section_byte;
      rep.parser.tokens += r->famc_dec_top__DOT__u_parser__DOT__probe_token_out;
      rep.delta.tokens += r->famc_dec_top__DOT__u_delta__DOT__probe_token_out;
      rep.idct.tokens += r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_token_out;
      rep.recon.tokens += r->famc_dec_top__DOT__u_recon__DOT__probe_token_out;
      if (r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_sample_valid) {
        ++rep.idct.samples;
        if (events)
          events->sample(static_cast<int32_t>(r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_sample),
                         r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_num_frames);
      }
      if (r->famc_dec_top__DOT__u_recon__DOT__probe_pair_macs) rep.recon.macs += 12;
      if (r->famc_dec_top__DOT__u_recon__DOT__probe_vertex_valid) {
        ++rep.recon.positions;
        if (events) {
          const int64_t pred[3] = {sign_extend(r->famc_dec_top__DOT__u_recon__DOT__probe_pred_x, 48),
                                   sign_extend(r->famc_dec_top__DOT__u_recon__DOT__probe_pred_y, 48),
                                   sign_extend(r->famc_dec_top__DOT__u_recon__DOT__probe_pred_z, 48)};
          const uint16_t pos[3] = {static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__probe_position_x),
                                   static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__probe_position_y),
                                   static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__probe_position_z)};
          events->vertex(r->famc_dec_top__DOT__u_recon__DOT__probe_vertex, r->famc_dec_top__DOT__u_recon__DOT__probe_frame,
                         pred, pos);
        }
      }
      count_busy(rep.parser.steps, r->famc_dec_top__DOT__u_parser__DOT__probe_busy, progress);
      count_busy(rep.delta.steps, r->famc_dec_top__DOT__u_delta__DOT__probe_busy, progress);
      count_busy(rep.idct.steps, r->famc_dec_top__DOT__u_dequant_idct__DOT__probe_busy, progress);
      count_busy(rep.recon.steps, r->famc_dec_top__DOT__u_recon__DOT__probe_busy, progress);
      if (in_fire) {
        ++rep.fifo_in.words;
        if (src < size) ++src;
        else eos_sent = true;
      }
      if (out_fire) {
        famc_hls::OutToken t;
        t.kind = top_->out_kind_o;
        t.frame = top_->out_frame_o;
        t.idx = top_->out_idx_o;
        t.v0 = top_->out_v0_o;
        t.v1 = top_->out_v1_o;
        t.v2 = top_->out_v2_o;
        sink.on_token(t);
        if (static_cast<unsigned>(t.kind) == famc_hls::OUT_END) {
          rep.status.code = t.v0;
          rep.status.msg = t.v1;
          rep.status.source = t.v2;
          done = true;
        }
      }
      tick();
      peak(peak_in, r->famc_dec_top__DOT__probe_count_in);
      peak(peak_parse, r->famc_dec_top__DOT__probe_count_parse);
      peak(peak_levels, r->famc_dec_top__DOT__probe_count_levels);
      peak(peak_samples, r->famc_dec_top__DOT__probe_count_samples);
      peak(peak_out, r->famc_dec_top__DOT__probe_count_out);
      idle = progress ? 0 : idle + 1;
      if (!done && idle > kDeadlockCycles) {
        rep.deadlock = true;
        set_testbench_status(rep, famc::ErrorId::tb_deadlock);
        break;
      }
    }
    rep.cycles = cycle;
    rep.fifo_in.depth = static_cast<int>(r->famc_dec_top__DOT__probe_depth_bytes);
    rep.fifo_parse.depth = static_cast<int>(r->famc_dec_top__DOT__probe_depth_parse);
    rep.fifo_levels.depth = static_cast<int>(r->famc_dec_top__DOT__probe_depth_levels);
    rep.fifo_samples.depth = static_cast<int>(r->famc_dec_top__DOT__probe_depth_samples);
    rep.fifo_out.depth = static_cast<int>(r->famc_dec_top__DOT__probe_depth_out);
    rep.fifo_parse.words = rep.parser.tokens;
    rep.fifo_levels.words = rep.delta.tokens;
    rep.fifo_samples.words = rep.idct.tokens;
    rep.fifo_out.words = rep.recon.tokens;
    rep.fifo_in.peak = peak_in;
    rep.fifo_parse.peak = peak_parse;
    rep.fifo_levels.peak = peak_levels;
    rep.fifo_samples.peak = peak_samples;
    rep.fifo_out.peak = peak_out;
    if (trace_) {
      trace_->close();
      trace_.reset();
    }
    return rep;
  }

  // The busy cycles of a process (docs/hls.md: iterations that did work), kept in `steps`.
  static void count_busy(uint64_t& busy, bool b, bool& progress) {
    if (b) ++busy, progress = true;
  }
  static void peak(int& p, unsigned count) {
    if (static_cast<int>(count) > p) p = static_cast<int>(count);
  }
  static void set_testbench_status(Report& rep, famc::ErrorId e) {
    rep.status.code = static_cast<unsigned>(famc::error_status(e));
    rep.status.msg = static_cast<unsigned>(e);
    rep.status.source = static_cast<unsigned>(famc::ProcessId::testbench);
  }

  // No word moved and no process worked for this long while the environment was ready: deadlock.
  static constexpr uint64_t kDeadlockCycles = 100000;

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  uint64_t edges_ = 0;
};

}  // namespace famc_rtl
