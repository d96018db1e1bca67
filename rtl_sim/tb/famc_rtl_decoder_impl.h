// The testbench loop of famc_dec_top for one Verilated configuration (the interface:
// famc_rtl_decoder.h). Included only by the configuration's source (famc_rtl_config.cpp.in), which
// includes the configuration's Verilated headers first.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include <verilated.h>
#include <verilated_fst_c.h>

#include "famc_rtl_decoder.h"
#include "famc_rtl_syntax.h"
#include "spec/famc_spec.h"

namespace famc_rtl {

// Rebuilds the golden decoder's stage events from the probes, cycle by cycle.
class StageEvents {
 public:
  StageEvents(famc::DecoderObserver& obs, uint32_t segment_frames)
      : obs_(obs), segment_frames_(segment_frames), syntax_(obs) {}
  void bin(const famc::BinEvent& e) {
    obs_.on_bin(e);
    syntax_.bin(e.bit_position);
  }
  SyntaxEvents& syntax() { return syntax_; }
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
  SyntaxEvents syntax_;
  int segment_ = -1;
  LevelRow level_row_;
  std::deque<LevelRow> rows_;
  std::vector<int32_t> coeffs_;
  std::vector<int64_t> samples_;
};

// Whether a Verilated top has the m_axi_* port (famc_dec_top has; a user's decoder may not) and the
// cfg_mem_base_i input (famc_dec_top has; famc_dec_fixed's base is its own).
template <class T, class = void>
struct HasAxiPort : std::false_type {};
template <class T>
struct HasAxiPort<T, std::void_t<decltype(std::declval<T&>().m_axi_arvalid_o)>> : std::true_type {};
template <class T, class = void>
struct HasMemBase : std::false_type {};
template <class T>
struct HasMemBase<T, std::void_t<decltype(std::declval<T&>().cfg_mem_base_i)>> : std::true_type {};

// A data bus to or from Verilator: 64 bits are a QData, 128 bits a VlWide<4> (32-bit words, low first).
template <class S>
void put_data(S& s, const uint64_t d[2]) {
  if constexpr (std::is_integral_v<S>) {
    s = d[0];
  } else {
    for (size_t k = 0; k < 4; ++k) s.at(k) = static_cast<uint32_t>(d[k / 2] >> (32 * (k % 2)));
  }
}
template <class S>
void get_data(const S& s, uint64_t d[2]) {
  if constexpr (std::is_integral_v<S>) {
    d[0] = s;
    d[1] = 0;
  } else {
    d[0] = s.at(0) | uint64_t{s.at(1)} << 32;
    d[1] = s.at(2) | uint64_t{s.at(3)} << 32;
  }
}

inline int64_t sign_extend(uint64_t v, int bits) {
  const uint64_t m = uint64_t{1} << (bits - 1);
  v &= (bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1);
  return static_cast<int64_t>((v ^ m) - m);
}

// The decoder of one configuration (Top: a Verilated famc_dec_top). Probe names are Verilator's
// flattened names of the signals marked public_flat_rd in the probes bound into the design (rtl_sim/probes).
// Top: the Verilated famc_dec_top of one build; kTrace: built with FST tracing; kProbes: the design
// is the famc RTL, with its probes and configuration inputs (a user's decoder behind the same ports
// has neither: then only the output, the status and the cycles are reported, in the standard
// configuration); kSlices: 1 + the build's bypass bins per cycle (famc_binarizer's slices).
template <class Top, bool kTrace, bool kProbes, int kSlices>
class VerilatedDecoder final : public Decoder {
 public:
  VerilatedDecoder(const char* name, const char* description, const famc::cycles::ArchConfig& hardware, int level,
                   bool vertices_on_chip)
      : name_(name), description_(description), hardware_(hardware), level_(level), vertices_on_chip_(vertices_on_chip),
        ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->traceEverOn(kTrace);
    // A failing assertion is counted (Report::assertion_failures), not fatal: the test names the stream.
    ctx_->fatalOnError(false);
    ctx_->errorLimit(1 << 30);
    top_ = std::make_unique<Top>(ctx_.get());
  }
  ~VerilatedDecoder() override {
    Verilated::threadContextp(ctx_.get());  // the model's scopes belong to this context
    top_->final();
#if VM_COVERAGE
    // a configuration built with verilator --coverage (scripts/rtl_coverage) writes its counts
    const char* path = std::getenv("FAMC_RTL_COVERAGE_FILE");
    ctx_->coveragep()->write(path ? path : "coverage.dat");
#endif
    top_.reset();
  }

  Report decode(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) override {
    errors_at_start_ = ctx_->errorCount();  // an assertion failing during the reset counts too
    configure(opt.arch, opt.memory.base);
    reset();
    return run(data, size, sink, opt);
  }
  Report decode_next(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) override {
    errors_at_start_ = ctx_->errorCount();
    if (edges_ == 0 || opt.arch != arch_ || opt.memory.base != mem_base_) {
      configure(opt.arch, opt.memory.base);
      reset();
    }
    return run(data, size, sink, opt);
  }
  void randomise_initial_state(uint32_t seed) override {
    Verilated::threadContextp(ctx_.get());
    top_->final();
    top_.reset();
    ctx_->randReset(2);
    ctx_->randSeed(static_cast<int>(seed & 0x7fffffff));
    top_ = std::make_unique<Top>(ctx_.get());
    edges_ = 0;  // decode_next starts from reset
  }
  const char* name() const override { return name_; }
  const char* description() const override { return description_; }
  bool can_trace() const override { return kTrace; }
  bool has_probes() const override { return kProbes; }
  const famc::cycles::ArchConfig& hardware() const override { return hardware_; }
  int level() const override { return level_; }
  bool vertices_on_chip() const override { return vertices_on_chip_; }

 private:
  // The configuration inputs, held from the reset on (famc_dec_top's a_cfg_stable).
  void configure(const famc::cycles::ArchConfig& arch, uint32_t mem_base) {
    const std::string e = famc::cycles::check_within(arch, hardware_);
    if (!e.empty()) throw std::invalid_argument(std::string("RTL build ") + name_ + ": " + e);
    if constexpr (HasMemBase<Top>::value) top_->cfg_mem_base_i = mem_base;
    mem_base_ = mem_base;
    if constexpr (kProbes) {
      int lanes_log2 = 0;
      while ((1 << lanes_log2) < arch.idct_lanes) ++lanes_log2;
      top_->cfg_bypass_bins_i = static_cast<uint8_t>(arch.bypass_per_cycle);
      top_->cfg_idct_lanes_log2_i = static_cast<uint8_t>(lanes_log2);
      top_->cfg_depth_bytes_i = arch.depth_bytes;
      top_->cfg_depth_parse_i = arch.depth_parse;
      top_->cfg_depth_levels_i = arch.depth_levels;
      top_->cfg_depth_samples_i = arch.depth_samples;
      top_->cfg_depth_out_i = arch.depth_out;
    }
    arch_ = arch;
  }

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
    top_->in_valid_i = 0;
    top_->out_ready_i = 0;
    if constexpr (kAxi) drive_memory(AxiSlaveOut{});
    // A falling edge of rst_ni, so that the asynchronous reset acts before the first clock edge as it
    // does in hardware (reset held low at power-on): Verilator runs an always_ff block on an edge, and
    // in the xrand build rst_ni itself starts random, so a model that starts with rst_ni 0 would keep
    // its random registers until that first edge, whose RAM writes would use them.
    top_->rst_ni = 1;
    top_->eval();
    top_->rst_ni = 0;
    top_->eval();
    tick();
    top_->rst_ni = 1;
    top_->eval();
  }

  Report run(const uint8_t* data, size_t size, famc_hls::OutputSink& sink, const RunOptions& opt) {
    Verilated::threadContextp(ctx_.get());  // the assertions count their failures in this context
    if constexpr (kTrace) {
      if (!opt.trace_path.empty()) {
        trace_ = std::make_unique<VerilatedFstC>();
        top_->trace(trace_.get(), 99);
        trace_->open(opt.trace_path.c_str());
      }
    }
    const uint32_t segment_frames = size > 9 ? data[9] : 0;
    std::unique_ptr<StageEvents> events;
    if (opt.observer) events = std::make_unique<StageEvents>(*opt.observer, segment_frames);
    Random rng(opt.seed);
    Report rep;
    std::optional<AxiMem> mem;
    if constexpr (kAxi) mem.emplace(memory_config(opt));
    size_t src = 0;
    bool eos_sent = false, done = false, refused = false;
    uint64_t cycle = 0, idle = 0, abs_bytes = 0;
    std::fill(std::begin(waits_), std::end(waits_), 0);
    while (!done) {
      if (opt.max_cycles != 0 && cycle >= opt.max_cycles) {
        rep.watchdog = true;
        set_testbench_status(rep, famc::ErrorId::tb_watchdog);
        break;
      }
      // the environment of this cycle
      // a gap only between words: a word offered and refused is offered again (valid/ready)
      const bool offer = !eos_sent && (refused || !rng.chance(opt.stall));
      top_->in_valid_i = offer;
      top_->in_eos_i = src >= size;
      top_->in_data_i = src < size ? data[src] : 0;
      if (opt.break_input_protocol && refused) top_->in_data_i = static_cast<uint8_t>(top_->in_data_i ^ 0x5a);
      top_->out_ready_i = !rng.chance(opt.stall);
      if constexpr (kAxi) drive_memory(mem->outputs());
      top_->eval();
      ++cycle;
      const bool in_fire = top_->in_valid_i && top_->in_ready_o;
      const bool out_fire = top_->out_valid_o && top_->out_ready_i;
      bool progress = in_fire || out_fire;

      if constexpr (kProbes) read_probes(opt, events.get(), rep, abs_bytes, progress, cycle);
      refused = top_->in_valid_i && !top_->in_ready_o;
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
        if (famc_hls::kind_of(t) == famc::OutKind::end) {
          rep.status.code = t.v0;
          rep.status.error = t.v1;
          rep.status.process = t.v2;
          done = true;
        }
      }
      if constexpr (kAxi) progress |= clock_memory(*mem);
      tick();
      if constexpr (kProbes) {
        auto* r = top_->rootp;
        peak(rep.fifo_in.peak, r->famc_dec_top__DOT__u_fifo_in__DOT__u_probe__DOT__count);
        peak(rep.fifo_parse.peak, r->famc_dec_top__DOT__u_fifo_parse__DOT__u_probe__DOT__count);
        peak(rep.fifo_levels.peak, r->famc_dec_top__DOT__u_fifo_levels__DOT__u_probe__DOT__count);
        peak(rep.fifo_samples.peak, r->famc_dec_top__DOT__u_fifo_samples__DOT__u_probe__DOT__count);
        peak(rep.fifo_out.peak, r->famc_dec_top__DOT__u_fifo_out__DOT__u_probe__DOT__count);
      }
      idle = progress ? 0 : idle + 1;
      if (!done && idle > kDeadlockCycles) {
        rep.deadlock = true;
        set_testbench_status(rep, famc::ErrorId::tb_deadlock);
        break;
      }
    }
    rep.cycles = cycle;
    rep.assertion_failures = ctx_->errorCount() - errors_at_start_;
    if constexpr (kAxi) {
      if (done) mem->check_drained();
      report_memory(*mem, rep.memory);
    }
    if constexpr (kProbes) {
      auto* r = top_->rootp;
      rep.fifo_in.depth = static_cast<int>(r->famc_dec_top__DOT__u_fifo_in__DOT__u_probe__DOT__depth);
      rep.fifo_parse.depth = static_cast<int>(r->famc_dec_top__DOT__u_fifo_parse__DOT__u_probe__DOT__depth);
      rep.fifo_levels.depth = static_cast<int>(r->famc_dec_top__DOT__u_fifo_levels__DOT__u_probe__DOT__depth);
      rep.fifo_samples.depth = static_cast<int>(r->famc_dec_top__DOT__u_fifo_samples__DOT__u_probe__DOT__depth);
      rep.fifo_out.depth = static_cast<int>(r->famc_dec_top__DOT__u_fifo_out__DOT__u_probe__DOT__depth);
      rep.fifo_parse.words = rep.parser.tokens;
      rep.fifo_levels.words = rep.delta.tokens;
      rep.fifo_samples.words = rep.dequant_idct.tokens;
      rep.fifo_out.words = rep.recon.tokens;
    }
    if (trace_) {
      trace_->close();
      trace_.reset();
    }
    return rep;
  }

  // The probes of this cycle (they describe what the coming edge does): counters, stage events and
  // coverage. Only the famc RTL has them (Verilator's flattened names of its public_flat_rd signals).
  void read_probes(const RunOptions& opt, StageEvents* events, Report& rep, uint64_t& abs_bytes, bool& progress,
                   uint64_t cycle) {
    auto* r = top_->rootp;
    // the phase each process works on in this cycle
    const unsigned ph[4] = {r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__phase,
                            r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__phase,
                            r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__phase,
                            r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__phase};
    const unsigned most = std::max(std::max(ph[0], ph[1]), std::max(ph[2], ph[3]));
    if (most >= rep.phases.size()) rep.phases.resize(most + 1);
    Report::Phase& parser_phase = rep.phases[ph[0]];
    // A data byte read in this cycle: by the engine's bin, or by one of the bypass slices after it.
    const bool byte_now = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__data_byte;
    const uint64_t slice_read = r->famc_dec_top__DOT__u_parser__DOT__u_binarizer__DOT__u_probe__DOT__slice_fetched;
    const bool late_read = (slice_read >> (kSlices - 1)) & 1;
    const uint64_t bytes_before = abs_bytes;
    const uint64_t position_before = events ? events->syntax().position() : 0;
    if (byte_now) ++abs_bytes;
    if (opt.coverage && r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__busy)
      ++opt.coverage->state_steps[r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__state];
    if (r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin_valid) {
      const unsigned kind = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin_kind;
      if (opt.coverage && kind == 0)
        ++(r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin ? opt.coverage->ctx_ones
                                                           : opt.coverage->ctx_zeros)[r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin_ctx];
      (kind == 0 ? rep.parser.bins_regular : kind == 1 ? rep.parser.bins_bypass : rep.parser.bins_terminate)++;
      (kind == 0 ? parser_phase.bins_regular : kind == 1 ? parser_phase.bins_bypass : parser_phase.bins_terminate)++;
      if (events) {
        famc::BinEvent e{};
        e.kind = static_cast<famc::BinKind>(kind);
        e.ctx = -1;
        if (kind == 0) {
          const unsigned before = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__ctx_before;
          const unsigned after = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__ctx_after;
          e.ctx = static_cast<int16_t>(r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin_ctx);
          e.state_before = static_cast<uint8_t>(before >> 1);
          e.mps_before = static_cast<uint8_t>(before & 1);
          e.state_after = static_cast<uint8_t>(after >> 1);
          e.mps_after = static_cast<uint8_t>(after & 1);
        }
        e.bin = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__bin;
        e.range = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__range;
        e.offset = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__offset;
        e.bit_position = (bytes_before + (byte_now && !late_read)) * 8 - r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__cache_bits;
        events->bin(e);
      }
      // the bypass bins the slices decoded after it in the same cycle
      const uint64_t slices = r->famc_dec_top__DOT__u_parser__DOT__u_binarizer__DOT__u_probe__DOT__slice_valid;
      for (int s = 1; s < kSlices && ((slices >> s) & 1); ++s) {
        ++rep.parser.bins_bypass;
        ++parser_phase.bins_bypass;
        if (!events) continue;
        famc::BinEvent e{};
        e.kind = famc::BinKind::bypass;
        e.ctx = -1;
        e.bin = (r->famc_dec_top__DOT__u_parser__DOT__u_binarizer__DOT__u_probe__DOT__slice_bin >> s) & 1;
        e.range = r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__range;
        e.offset = (r->famc_dec_top__DOT__u_parser__DOT__u_binarizer__DOT__u_probe__DOT__slice_offset >> (9 * s)) & 0x1ff;
        const bool read_by_now = byte_now && (!late_read || ((slice_read >> s) & 1));
        e.bit_position = (bytes_before + read_by_now) * 8 -
                         ((r->famc_dec_top__DOT__u_parser__DOT__u_binarizer__DOT__u_probe__DOT__slice_cache_bits >> (5 * s)) & 0x1f);
        events->bin(e);
      }
    }
    if (events) read_syntax_probe(r, events->syntax(), position_before, bytes_before, byte_now);
    if (r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__level_step) {  // counted as the HLS model counts them
      ++rep.delta.levels;
      if (r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__predicted) ++rep.delta.adds;
    }
    if (r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__level_valid) {
      if (events)
        events->level(r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__array, r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__row,
                      r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__p, r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__f,
                      r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__length,
                      static_cast<int32_t>(r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__level));
    }
    if (r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__coeff_valid) {
      ++rep.dequant_idct.dequant_mults;
      if (events) events->coeff(static_cast<int32_t>(r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__coeff));
    }
    rep.dequant_idct.idct_macs += r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__macs;
    rep.dequant_idct.idct_macs_nonzero += r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__macs_nonzero;
    rep.dequant_idct.rows += r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__row_in;
    rep.delta.rows += r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__row_out;
    rep.recon.pair_steps += r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__pair_step;
    rep.parser.bytes += r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__section_byte;
    rep.parser.tokens += r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__token_out;
    rep.delta.tokens += r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__token_out;
    rep.dequant_idct.tokens += r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__token_out;
    rep.recon.tokens += r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__token_out;
    if (r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__sample_valid) {
      ++rep.dequant_idct.samples;
      if (events)
        events->sample(static_cast<int32_t>(r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__sample),
                       r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__num_frames);
    }
    if (r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__pair_macs) rep.recon.macs += 12;
    if (r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__vertex_valid) {
      ++rep.recon.positions;
      if (events) {
        const int64_t pred[3] = {sign_extend(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__pred_x, 48),
                                 sign_extend(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__pred_y, 48),
                                 sign_extend(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__pred_z, 48)};
        const uint16_t pos[3] = {static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__position_x),
                                 static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__position_y),
                                 static_cast<uint16_t>(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__position_z)};
        events->vertex(r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__vertex, r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__frame,
                       pred, pos);
      }
    }
    count_busy(rep.parser.steps, r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__busy, progress);
    parser_phase.parser_steps += r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__step;
    count_busy(rep.delta.steps, r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__busy, progress);
    count_busy(rep.dequant_idct.steps, r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__busy, progress);
    count_busy(rep.recon.steps, r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__busy, progress);
    rep.phase_stalls.resize(rep.phases.size());
    count_stalls(rep, 0, r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__busy,
                 r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__stall_out, ph[0]);
    count_stalls(rep, 1, r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__busy,
                 r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__stall_out, ph[1]);
    count_stalls(rep, 2, r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__busy,
                 r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__stall_out, ph[2]);
    count_stalls(rep, 3, r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__busy,
                 r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__stall_out, ph[3]);
    rep.phases[ph[1]].busy[0] += r->famc_dec_top__DOT__u_delta__DOT__u_probe__DOT__busy;
    rep.phases[ph[2]].busy[1] += r->famc_dec_top__DOT__u_dequant_idct__DOT__u_probe__DOT__busy;
    rep.phases[ph[3]].busy[2] += r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__busy;
    if (r->famc_dec_top__DOT__u_recon__DOT__u_probe__DOT__busy) rep.phases[ph[3]].end = cycle;
  }

  // The memory model: docs/memory.md's window at the build's level, seeded apart from the stalls.
  AxiMemConfig memory_config(const RunOptions& opt) const {
    const std::string e = check_memory(opt.memory, level_);
    if (!e.empty()) throw std::invalid_argument(std::string("RTL build ") + name_ + ": " + e);
    AxiMemConfig c;
    c.base = opt.memory.base;
    c.size = memory_window_bytes(level_);
    c.regions = memory_map(level_);
    c.data_w = kMemDataW;
    c.read_latency = c.write_latency = opt.memory.latency;
    c.max_reads = c.max_writes = opt.memory.outstanding;
    c.jitter = opt.memory.jitter;
    c.gap = opt.memory.ready_gap;
    c.seed = opt.seed ^ 0x6d656d6f7279ull;  // "memory"
    c.expect_idle = vertices_on_chip_;
    return c;
  }
  void drive_memory(const AxiSlaveOut& s) {
    top_->m_axi_arready_i = s.arready;
    top_->m_axi_rvalid_i = s.rvalid;
    put_data(top_->m_axi_rdata_i, s.rdata);
    top_->m_axi_rresp_i = s.rresp;
    top_->m_axi_rlast_i = s.rlast;
    top_->m_axi_awready_i = s.awready;
    top_->m_axi_wready_i = s.wready;
    top_->m_axi_bvalid_i = s.bvalid;
    top_->m_axi_bresp_i = s.bresp;
  }
  // The edge's handshakes into the model; true if a channel moved.
  bool clock_memory(AxiMem& mem) {
    AxiMasterOut m;
    m.arvalid = top_->m_axi_arvalid_o;
    m.araddr = top_->m_axi_araddr_o;
    m.arlen = top_->m_axi_arlen_o;
    m.arsize = top_->m_axi_arsize_o;
    m.arburst = top_->m_axi_arburst_o;
    m.rready = top_->m_axi_rready_o;
    m.awvalid = top_->m_axi_awvalid_o;
    m.awaddr = top_->m_axi_awaddr_o;
    m.awlen = top_->m_axi_awlen_o;
    m.awsize = top_->m_axi_awsize_o;
    m.awburst = top_->m_axi_awburst_o;
    m.wvalid = top_->m_axi_wvalid_o;
    get_data(top_->m_axi_wdata_o, m.wdata);
    m.wstrb = top_->m_axi_wstrb_o;
    m.wlast = top_->m_axi_wlast_o;
    m.bready = top_->m_axi_bready_o;
    const AxiSlaveOut& s = mem.outputs();
    const bool moved = (m.arvalid && s.arready) || (s.rvalid && m.rready) || (m.awvalid && s.awready) ||
                       (m.wvalid && s.wready) || (s.bvalid && m.bready);
    mem.clock(m);
    return moved;
  }
  static void report_memory(const AxiMem& mem, MemoryReport& r) {
    r.port = true;
    r.data_w = mem.config().data_w;
    r.base = mem.config().base;
    r.size = mem.config().size;
    r.regions = mem.config().regions;
    r.total = mem.total();
    r.per_region = mem.per_region();
    r.peak_reads = mem.peak_reads();
    r.peak_writes = mem.peak_writes();
    r.failures = mem.failures();
    r.messages = mem.messages();
  }

  // The busy cycles of a process (docs/hls.md: iterations that did work), kept in `steps`.
  static void count_busy(uint64_t& busy, bool b, bool& progress) {
    if (b) ++busy, progress = true;
  }
  // Process p's stalls in this cycle, of phase `phase` (famc cycles' rule): a held word waiting for its
  // slot is a stall out; a cycle neither busy nor holding waits for an input word, a stall in once a
  // busy cycle follows (the waits after its last busy cycle are none). The phase changes only in a
  // busy cycle (a word taken), so the waits before one are of one phase.
  void count_stalls(Report& rep, int p, bool busy, bool stall_out, unsigned phase) {
    if (stall_out) ++rep.stalls[p].out, ++rep.phase_stalls[phase][p].out;
    if (busy) {
      rep.stalls[p].in += waits_[p];
      rep.phase_stalls[wait_phase_[p]][p].in += waits_[p];
      waits_[p] = 0;
    } else if (!stall_out) {
      ++waits_[p];
      wait_phase_[p] = phase;
    }
  }
  static void peak(int& p, unsigned count) {
    if (static_cast<int>(count) > p) p = static_cast<int>(count);
  }
  static void set_testbench_status(Report& rep, famc::ErrorId e) {
    rep.status.code = static_cast<unsigned>(famc::error_status(e));
    rep.status.error = static_cast<unsigned>(e);
    rep.status.process = static_cast<unsigned>(famc::ProcessId::testbench);
  }

  static constexpr bool kAxi = HasAxiPort<Top>::value;
  // The build's MEM_DATA_W: the width of the Verilated m_axi_rdata_i (a QData or a VlWide<4>).
  static constexpr int kMemDataW = [] {
    if constexpr (kAxi) return static_cast<int>(8 * sizeof(std::remove_reference_t<decltype(std::declval<Top&>().m_axi_rdata_i)>));
    return 0;
  }();
  // No word moved and no process worked for this long while the environment was ready: deadlock.
  static constexpr uint64_t kDeadlockCycles = 100000;

  const char* name_;
  uint64_t waits_[4] = {};       // per process: the cycles it has waited for input since its last busy one
  unsigned wait_phase_[4] = {};  // their phase
  const char* description_;
  famc::cycles::ArchConfig hardware_, arch_;
  int level_;
  bool vertices_on_chip_;
  std::unique_ptr<VerilatedContext> ctx_;
  int errors_at_start_ = 0;  // the context's error count when the decode began
  uint32_t mem_base_ = 0;    // cfg_mem_base_i since the reset
  std::unique_ptr<Top> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  uint64_t edges_ = 0;
};

}  // namespace famc_rtl
