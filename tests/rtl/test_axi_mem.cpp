// The testbench's AXI4 memory model (rtl_sim/tb/famc_axi_mem.h) against C++ masters: a random
// legal master with a shadow memory (every read returns what was written, the model's counters equal
// the master's own, the latency and outstanding limits hold), and one master per protocol rule that
// breaks it (the model must flag exactly that rule; the same master without its fault passes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "famc_axi_mem.h"
#include "test_seed.h"

namespace {

using famc_rtl::AxiCounts;
using famc_rtl::AxiMasterOut;
using famc_rtl::AxiMem;
using famc_rtl::AxiMemConfig;
using famc_rtl::AxiSlaveOut;
using famc_rtl::Random;

constexpr uint64_t kBase = 0x40000;
constexpr uint64_t kWindow = 64 * 1024;

AxiMemConfig config(int data_w, uint32_t latency, uint32_t jitter, double gap, uint32_t outstanding, uint64_t seed) {
  AxiMemConfig c;
  c.base = kBase;
  c.size = kWindow;
  c.data_w = data_w;
  c.read_latency = latency;
  c.write_latency = latency + 1;
  c.max_reads = c.max_writes = outstanding;
  c.jitter = jitter;
  c.gap = gap;
  c.seed = seed;
  c.regions = {{"A", 0, 16 * 1024}, {"B", 16 * 1024, 32 * 1024}, {"C", 48 * 1024, 16 * 1024}};
  return c;
}

std::string describe(const AxiMemConfig& c) {
  char s[160];
  std::snprintf(s, sizeof s, "width %d, latency %u/%u, jitter %u, gap %.2f, outstanding %u, seed %llu", c.data_w,
                c.read_latency, c.write_latency, c.jitter, c.gap, c.max_reads,
                static_cast<unsigned long long>(c.seed));
  return s;
}

std::string failures(const AxiMem& mem) {
  std::string s;
  for (const std::string& m : mem.messages()) s += "  " + m + "\n";
  return s;
}

// A legal master issuing random bursts on both channels at once, with its own gaps, keeping a shadow
// of the memory. A read never overlaps a write in flight (nor a write a read or write in flight), so
// the shadow is the memory's content whenever a read beat arrives.
class RandomMaster {
 public:
  RandomMaster(const AxiMemConfig& c, uint64_t seed)
      : c_(c), bytes_(static_cast<uint32_t>(c.data_w / 8)), rng_(seed), shadow_(c.size, 0), counts_(c.regions.size()) {}

  // The outputs of this cycle: from the master's state only.
  AxiMasterOut outputs() const {
    AxiMasterOut m;
    m.rready = m.bready = true;
    if (ar_) {
      m.arvalid = true;
      m.araddr = static_cast<uint32_t>(ar_->addr);
      m.arlen = static_cast<uint8_t>(ar_->beats - 1);
      m.arsize = size_code();
      m.arburst = 1;
    }
    if (aw_) {
      m.awvalid = true;
      m.awaddr = static_cast<uint32_t>(aw_->addr);
      m.awlen = static_cast<uint8_t>(aw_->beats - 1);
      m.awsize = size_code();
      m.awburst = 1;
    }
    if (w_offer_) {
      m.wvalid = true;
      m.wdata[0] = w_beat_.data[0];
      m.wdata[1] = w_beat_.data[1];
      m.wstrb = w_beat_.strb;
      m.wlast = w_beat_.last;
    }
    return m;
  }

  // The edge: handshakes of this cycle, then the next cycle's offers (none new once `issue` is false).
  void clock(const AxiSlaveOut& s, const AxiMasterOut& m, bool issue) {
    if (m.arvalid && s.arready) {
      reads_.push_back(*ar_);
      count(ar_->addr, [](AxiCounts& k) { ++k.read.bursts; });
      ar_.reset();
    }
    if (s.rvalid && m.rready) read_beat(s);
    if (m.awvalid && s.awready) {
      wbursts_.push_back(*aw_);
      count(aw_->addr, [](AxiCounts& k) { ++k.write.bursts; });
      aw_.reset();
    }
    if (m.wvalid && s.wready) write_beat();
    if (s.bvalid && m.bready) {
      ++b_count_;
      if (bresp_wait_.empty()) ADD_FAILURE() << "a B response with no write burst outstanding";
      else bresp_wait_.pop_front();
      if (s.bresp != 0) ADD_FAILURE() << "bresp " << unsigned{s.bresp};
    }
    if (!ar_ && issue && rng_.chance(0.5)) ar_ = pick(false);
    if (!aw_ && issue && rng_.chance(0.5)) aw_ = pick(true);
    // a W beat of the oldest burst whose AW was taken, after a random gap between offers
    if (!w_offer_ && !wbursts_.empty() && !rng_.chance(0.2)) {
      const Burst& b = wbursts_.front();
      w_beat_.data[0] = rng_.next();
      w_beat_.data[1] = rng_.next();
      const uint32_t all = bytes_ == 16 ? 0xffffu : 0xffu;
      w_beat_.strb = rng_.chance(0.5) ? all : static_cast<uint32_t>(rng_.next()) & all;
      w_beat_.last = b.done + 1 == b.beats;
      w_offer_ = true;
    }
  }

  bool idle() const { return !ar_ && !aw_ && reads_.empty() && wbursts_.empty() && bresp_wait_.empty(); }
  const AxiCounts& total() const { return total_; }
  const std::vector<AxiCounts>& per_region() const { return counts_; }
  uint64_t beats_checked() const { return beats_checked_; }
  uint64_t mismatches() const { return mismatches_; }

 private:
  struct Burst {
    uint64_t addr = 0;
    uint32_t beats = 0, done = 0;
  };
  struct Beat {
    uint64_t data[2] = {0, 0};
    uint32_t strb = 0;
    bool last = false;
  };

  uint8_t size_code() const { return bytes_ == 16 ? 4 : 3; }
  template <class F>
  void count(uint64_t addr, F f) {
    f(total_);
    for (size_t i = 0; i < c_.regions.size(); ++i) {
      const uint64_t lo = c_.base + c_.regions[i].offset;
      if (addr >= lo && addr < lo + c_.regions[i].size) f(counts_[i]);
    }
  }
  static bool overlap(const Burst& a, uint64_t lo, uint64_t hi, uint32_t bytes) {
    return a.addr < hi && lo < a.addr + uint64_t{a.beats} * bytes;
  }
  // A legal burst: 1 .. 16 beats, aligned, inside one 4 KiB page of the window, clear of the bursts
  // it must not overlap.
  std::optional<Burst> pick(bool write) {
    Burst b;
    b.beats = static_cast<uint32_t>(1 + rng_.upto(15));
    const uint64_t per_page = 4096 / bytes_;
    const uint64_t page = rng_.upto(c_.size / 4096 - 1);
    const uint64_t first = rng_.upto(per_page - b.beats);
    b.addr = c_.base + page * 4096 + first * bytes_;
    const uint64_t hi = b.addr + uint64_t{b.beats} * bytes_;
    for (const std::deque<Burst>* q : {&wbursts_, &bresp_wait_})
      for (const Burst& o : *q)
        if (overlap(o, b.addr, hi, bytes_)) return std::nullopt;
    if (aw_ && overlap(*aw_, b.addr, hi, bytes_)) return std::nullopt;
    if (write) {
      for (const Burst& o : reads_)
        if (overlap(o, b.addr, hi, bytes_)) return std::nullopt;
      if (ar_ && overlap(*ar_, b.addr, hi, bytes_)) return std::nullopt;
    }
    return b;
  }

  void read_beat(const AxiSlaveOut& s) {
    if (reads_.empty()) {
      ADD_FAILURE() << "an R beat with no read burst outstanding";
      return;
    }
    Burst& b = reads_.front();
    const uint64_t addr = b.addr + uint64_t{b.done} * bytes_;
    for (uint32_t i = 0; i < bytes_; ++i) {
      const uint8_t got = static_cast<uint8_t>(s.rdata[i / 8] >> (8 * (i % 8)));
      const uint8_t want = shadow_[addr - c_.base + i];
      if (got != want && ++mismatches_ <= 5)
        ADD_FAILURE() << "read byte at 0x" << std::hex << addr + i << ": 0x" << unsigned{got} << ", written 0x"
                      << unsigned{want} << std::dec;
    }
    ++beats_checked_;
    if (s.rresp != 0) ADD_FAILURE() << "rresp " << unsigned{s.rresp} << " inside the window";
    if (s.rlast != (b.done + 1 == b.beats)) ADD_FAILURE() << "rlast " << s.rlast << " on beat " << b.done + 1 << " of " << b.beats;
    count(b.addr, [this](AxiCounts& k) {
      ++k.read.beats;
      k.read.bytes += bytes_;
    });
    if (++b.done == b.beats) reads_.pop_front();
  }
  void write_beat() {
    Burst& b = wbursts_.front();
    const uint64_t addr = b.addr + uint64_t{b.done} * bytes_;
    uint64_t strobed = 0;
    for (uint32_t i = 0; i < bytes_; ++i)
      if ((w_beat_.strb >> i) & 1) {
        shadow_[addr - c_.base + i] = static_cast<uint8_t>(w_beat_.data[i / 8] >> (8 * (i % 8)));
        ++strobed;
      }
    count(b.addr, [&](AxiCounts& k) {
      ++k.write.beats;
      k.write.bytes += bytes_;
      k.written_bytes += strobed;
    });
    w_offer_ = false;
    if (++b.done < b.beats) return;
    bresp_wait_.push_back(b);
    wbursts_.pop_front();
  }

  AxiMemConfig c_;
  uint32_t bytes_;
  Random rng_;
  std::vector<uint8_t> shadow_;
  std::optional<Burst> ar_, aw_;  // offered, not yet taken
  std::deque<Burst> reads_;       // AR taken, beats to come
  std::deque<Burst> wbursts_;     // AW taken, W beats to send
  std::deque<Burst> bresp_wait_;  // every beat sent, B to come
  bool w_offer_ = false;
  Beat w_beat_;
  AxiCounts total_;
  std::vector<AxiCounts> counts_;
  uint64_t b_count_ = 0, beats_checked_ = 0, mismatches_ = 0;
};

void expect_counts_equal(const AxiCounts& model, const AxiCounts& master, const std::string& where) {
  EXPECT_EQ(model.read.bursts, master.read.bursts) << where << ": read bursts";
  EXPECT_EQ(model.read.beats, master.read.beats) << where << ": read beats";
  EXPECT_EQ(model.read.bytes, master.read.bytes) << where << ": read bytes";
  EXPECT_EQ(model.write.bursts, master.write.bursts) << where << ": write bursts";
  EXPECT_EQ(model.write.beats, master.write.beats) << where << ": write beats";
  EXPECT_EQ(model.write.bytes, master.write.bytes) << where << ": write bytes";
  EXPECT_EQ(model.written_bytes, master.written_bytes) << where << ": strobed bytes written";
}

TEST(AxiMem, RandomBurstsReadBackWhatWasWrittenInEverySetting) {
  const uint64_t seed = famc::test::test_seed();
  Random pick(seed);
  int settings = 0;
  for (int width : {64, 128})
    for (uint32_t latency : {1u, 3u, 40u})
      for (uint32_t jitter : {0u, 9u})
        for (double gap : {0.0, 0.35})
          for (uint32_t outstanding : {1u, 4u}) {
            const AxiMemConfig c = config(width, latency, jitter, gap, outstanding, pick.next());
            SCOPED_TRACE(describe(c) + " " + famc::test::seed_note(seed));
            AxiMem mem(c);
            RandomMaster master(c, pick.next());
            uint64_t cycle = 0;
            for (; cycle < 4000 || !master.idle(); ++cycle) {
              ASSERT_LT(cycle, 100000u) << "the master's bursts never completed";
              const AxiSlaveOut s = mem.outputs();
              const AxiMasterOut m = master.outputs();
              mem.clock(m);
              master.clock(s, m, cycle < 4000);
            }
            mem.check_drained();
            EXPECT_EQ(mem.failures(), 0u) << failures(mem);
            EXPECT_TRUE(mem.idle());
            EXPECT_EQ(master.mismatches(), 0u);
            EXPECT_GT(master.beats_checked(), 500u) << "too few reads to test anything";
            expect_counts_equal(mem.total(), master.total(), "total");
            for (size_t r = 0; r < c.regions.size(); ++r)
              expect_counts_equal(mem.per_region()[r], master.per_region()[r], "region " + c.regions[r].name);
            EXPECT_LE(mem.peak_reads(), outstanding);
            EXPECT_LE(mem.peak_writes(), outstanding);
            EXPECT_GE(mem.peak_reads(), 1u);
            ++settings;
          }
  std::printf("[ result   ] %d settings, every read equal to the shadow memory\n", settings);
}

// The deterministic timing the cycle estimator models: the first R beat read_latency cycles after the
// AR handshake, then one beat per cycle; bursts back to back in AR order; B write_latency cycles after
// the last W beat; arready low while max_reads bursts are outstanding.
TEST(AxiMem, DeterministicTimingIsTheDocumentedOne) {
  for (int width : {64, 128})
    for (uint32_t latency : {1u, 2u, 20u}) {
      AxiMemConfig c = config(width, latency, 0, 0.0, 2, 1);
      SCOPED_TRACE(describe(c));
      AxiMem mem(c);
      const uint8_t size = width == 128 ? 4 : 3;
      // three 4-beat reads offered from cycle 0; the third waits for the first to complete
      std::vector<uint64_t> ar_at, r_at, b_at;
      uint64_t w_last_at = 0;
      int reads_taken = 0, beats_sent = 0;
      bool aw_taken = false;
      for (uint64_t cycle = 0; cycle < 200; ++cycle) {
        const AxiSlaveOut s = mem.outputs();
        AxiMasterOut m;
        m.rready = m.bready = true;
        if (reads_taken < 3) {
          m.arvalid = true;
          m.araddr = static_cast<uint32_t>(kBase + 4096 * reads_taken);
          m.arlen = 3;
          m.arsize = size;
          m.arburst = 1;
        }
        if (!aw_taken) {
          m.awvalid = true;
          m.awaddr = static_cast<uint32_t>(kBase + 8192);
          m.awlen = 1;
          m.awsize = size;
          m.awburst = 1;
        } else if (beats_sent < 2) {
          m.wvalid = true;
          m.wstrb = width == 128 ? 0xffff : 0xff;
          m.wlast = beats_sent == 1;
        }
        EXPECT_TRUE(s.wready);
        if (m.arvalid && s.arready) ar_at.push_back(cycle), ++reads_taken;
        if (s.rvalid) r_at.push_back(cycle);
        if (s.bvalid) b_at.push_back(cycle);
        if (m.wvalid && s.wready && ++beats_sent == 2) w_last_at = cycle;
        if (m.awvalid && s.awready) aw_taken = true;
        mem.clock(m);
      }
      EXPECT_EQ(mem.failures(), 0u) << failures(mem);
      ASSERT_EQ(ar_at.size(), 3u);
      ASSERT_EQ(r_at.size(), 12u);
      ASSERT_EQ(b_at.size(), 1u);
      EXPECT_EQ(ar_at[0], 0u);
      EXPECT_EQ(ar_at[1], 1u);
      for (int i = 0; i < 8; ++i) EXPECT_EQ(r_at[i], latency + i) << "beat " << i;  // both bursts back to back
      // the third AR is taken in the cycle after the first burst's last beat freed a place
      EXPECT_EQ(ar_at[2], r_at[3] + 1);
      for (int i = 8; i < 12; ++i) EXPECT_EQ(r_at[i], std::max(ar_at[2] + latency, r_at[7] + 1) + (i - 8)) << "beat " << i;
      EXPECT_EQ(b_at[0], w_last_at + c.write_latency);
      EXPECT_EQ(mem.peak_reads(), 2u);
    }
}

TEST(AxiMem, TheRandomModeIsDeterministicForASeed) {
  auto trace = [](uint64_t seed) {
    const AxiMemConfig c = config(64, 5, 6, 0.3, 4, seed);
    AxiMem mem(c);
    RandomMaster master(c, 77);
    std::string t;
    for (uint64_t cycle = 0; cycle < 2000; ++cycle) {
      const AxiSlaveOut s = mem.outputs();
      const AxiMasterOut m = master.outputs();
      t += static_cast<char>('0' + (s.arready | s.rvalid << 1 | s.awready << 2 | s.wready << 3 | s.bvalid << 4));
      mem.clock(m);
      master.clock(s, m, true);
    }
    return t;
  };
  EXPECT_EQ(trace(3), trace(3));
  EXPECT_NE(trace(3), trace(4));
}

// One master per rule: a few bursts, on channels with random ready gaps (so that valids wait), that
// breaks the rule once.
enum class Fault {
  none, ar_dropped, ar_changed, aw_dropped, aw_changed, w_dropped, w_changed, ar_wrap, aw_fixed, ar_narrow,
  aw_narrow, ar_17_beats, aw_17_beats, ar_across_4k, aw_across_4k, ar_unaligned, aw_unaligned, ar_outside,
  aw_outside, wlast_early, wlast_missing, w_before_aw, rready_low, bready_low, left_outstanding, not_idle
};

struct FaultRun {
  AxiMem mem;
  bool injected = false;
};

FaultRun run_with(Fault f) {
  AxiMemConfig c = config(64, 4, 2, 0.5, 2, 11);
  c.expect_idle = f == Fault::not_idle;
  FaultRun run{AxiMem(c)};
  AxiMem& mem = run.mem;
  struct Burst {
    uint64_t addr;
    uint8_t len, size, burst;
  };
  auto legal = [](uint64_t addr) { return Burst{addr, 3, 3, 1}; };
  std::vector<Burst> reads = {legal(kBase), legal(kBase + 0x1000), legal(kBase + 0x2000)};
  std::vector<Burst> writes = {legal(kBase + 0x3000), legal(kBase + 0x4000), legal(kBase + 0x5000)};
  Burst& r = reads[1];
  Burst& w = writes[1];
  switch (f) {
    case Fault::ar_wrap: r.burst = 2; break;
    case Fault::aw_fixed: w.burst = 0; break;
    case Fault::ar_narrow: r.size = 2; break;
    case Fault::aw_narrow: w.size = 2; break;
    case Fault::ar_17_beats: r.len = 16; break;
    case Fault::aw_17_beats: w.len = 16; break;
    case Fault::ar_across_4k: r.addr = kBase + 0x1ff0; break;
    case Fault::aw_across_4k: w.addr = kBase + 0x4ff0; break;
    case Fault::ar_unaligned: r.addr += 4; break;
    case Fault::aw_unaligned: w.addr += 4; break;
    case Fault::ar_outside: r.addr = kBase + kWindow; break;
    case Fault::aw_outside: w.addr = kBase - 0x1000; break;
    default: break;
  }
  size_t ar = 0, aw = 0;
  std::deque<Burst> wq;  // AW taken, beats to send
  uint32_t beat = 0;
  bool ar_held = false, aw_held = false, w_held = false;
  const uint64_t cycles = f == Fault::left_outstanding ? 3 : 300;
  for (uint64_t cycle = 0; cycle < cycles; ++cycle) {
    const AxiSlaveOut s = mem.outputs();
    AxiMasterOut m;
    m.rready = f != Fault::rready_low;
    m.bready = f != Fault::bready_low;
    if (ar < reads.size()) {
      m.arvalid = true;
      m.araddr = static_cast<uint32_t>(reads[ar].addr);
      m.arlen = reads[ar].len;
      m.arsize = reads[ar].size;
      m.arburst = reads[ar].burst;
    }
    // w_before_aw: the first burst's beats are offered three cycles before its AW
    const bool aw_now = f != Fault::w_before_aw || cycle >= 3;
    if (aw < writes.size() && aw_now) {
      m.awvalid = true;
      m.awaddr = static_cast<uint32_t>(writes[aw].addr);
      m.awlen = writes[aw].len;
      m.awsize = writes[aw].size;
      m.awburst = writes[aw].burst;
    }
    const bool early = f == Fault::w_before_aw && cycle < 3;
    if (!wq.empty() || early) {
      const uint32_t beats = early ? 4u : wq.front().len + 1u;
      m.wvalid = true;
      m.wdata[0] = 0x1111111111111111ull * (beat + 1);
      m.wstrb = 0xff;
      m.wlast = beat + 1 == beats;
      if (f == Fault::wlast_early && aw == 2 && beat == 1) m.wlast = true, run.injected = true;
      if (f == Fault::wlast_missing && aw == 2 && m.wlast) m.wlast = false, run.injected = true;
    }
    // a valid that waited in the previous cycle: dropped or changed once
    auto once = [&](Fault which, bool held, bool& valid, auto change) {
      if (f != which || !held || run.injected) return;
      if (which == Fault::ar_dropped || which == Fault::aw_dropped || which == Fault::w_dropped) valid = false;
      else change();
      run.injected = true;
    };
    once(Fault::ar_dropped, ar_held, m.arvalid, [] {});
    once(Fault::ar_changed, ar_held, m.arvalid, [&] { m.araddr += 8; });
    once(Fault::aw_dropped, aw_held, m.awvalid, [] {});
    once(Fault::aw_changed, aw_held, m.awvalid, [&] { m.awlen ^= 1; });
    once(Fault::w_dropped, w_held, m.wvalid, [] {});
    once(Fault::w_changed, w_held, m.wvalid, [&] { m.wdata[0] ^= 1; });
    if (m.arvalid && s.arready) ++ar;
    if (m.awvalid && s.awready) wq.push_back(writes[aw++]);
    if (m.wvalid && s.wready && !early && ++beat == wq.front().len + 1u) wq.pop_front(), beat = 0;
    ar_held = m.arvalid && !s.arready;
    aw_held = m.awvalid && !s.awready;
    w_held = m.wvalid && !s.wready;
    mem.clock(m);
  }
  mem.check_drained();
  return run;
}

TEST(AxiMem, EveryProtocolRuleBrokenIsFlagged) {
  const FaultRun control = run_with(Fault::none);
  EXPECT_EQ(control.mem.failures(), 0u) << failures(control.mem);
  EXPECT_EQ(control.mem.total().read.bursts, 3u);
  EXPECT_EQ(control.mem.total().write.beats, 12u);
  const struct {
    Fault fault;
    const char* message;
    bool injected_at_run_time;
  } cases[] = {
      {Fault::ar_dropped, "AR: valid dropped", true},
      {Fault::ar_changed, "AR: valid dropped or payload changed", true},
      {Fault::aw_dropped, "AW: valid dropped", true},
      {Fault::aw_changed, "AW: valid dropped or payload changed", true},
      {Fault::w_dropped, "W: valid dropped", true},
      {Fault::w_changed, "W: valid dropped or payload changed", true},
      {Fault::ar_wrap, "AR: burst type 2, not INCR", false},
      {Fault::aw_fixed, "AW: burst type 0, not INCR", false},
      {Fault::ar_narrow, "AR: size 2, not the full width", false},
      {Fault::aw_narrow, "AW: size 2, not the full width", false},
      {Fault::ar_17_beats, "AR: 17 beats", false},
      {Fault::aw_17_beats, "AW: 17 beats", false},
      {Fault::ar_across_4k, "crosses 4 KiB", false},
      {Fault::aw_across_4k, "crosses 4 KiB", false},
      {Fault::ar_unaligned, "not aligned", false},
      {Fault::aw_unaligned, "not aligned", false},
      {Fault::ar_outside, "AR: burst at 0x50000 outside the window", false},
      {Fault::aw_outside, "AW: burst at 0x3f000 outside the window", false},
      {Fault::wlast_early, "W: wlast on beat 2 of 4", true},
      {Fault::wlast_missing, "W: wlast missing on beat 4 of 4", true},
      {Fault::w_before_aw, "W before its AW", false},
      {Fault::rready_low, "rready low under rvalid", false},
      {Fault::bready_low, "bready low under bvalid", false},
      {Fault::left_outstanding, "outstanding at the end of the stream", false},
      {Fault::not_idle, "must stay idle", false},
  };
  for (const auto& k : cases) {
    const FaultRun run = run_with(k.fault);
    SCOPED_TRACE(k.message);
    if (k.injected_at_run_time) {
      ASSERT_TRUE(run.injected) << "the fault's moment never came";
    }
    ASSERT_GE(run.mem.failures(), 1u) << "not flagged";
    EXPECT_NE(run.mem.messages().front().find(k.message), std::string::npos) << failures(run.mem);
  }
}

TEST(AxiMem, OutsideTheWindowAnswersDecerrAndLeavesTheMemory) {
  AxiMem mem(config(64, 1, 0, 0.0, 1, 1));
  AxiMasterOut m;
  m.rready = m.bready = true;
  m.arvalid = true;
  m.araddr = static_cast<uint32_t>(kBase + kWindow);
  m.arsize = 3;
  m.arburst = 1;
  mem.clock(m);
  m.arvalid = false;
  EXPECT_TRUE(mem.outputs().rvalid);
  EXPECT_EQ(mem.outputs().rresp, 3);
  mem.clock(m);
  m.awvalid = m.wvalid = m.wlast = true;
  m.awaddr = static_cast<uint32_t>(kBase - 8);
  m.awsize = 3;
  m.awburst = 1;
  m.wdata[0] = ~uint64_t{0};
  m.wstrb = 0xff;
  mem.clock(m);
  m = AxiMasterOut{};
  m.rready = m.bready = true;
  mem.clock(m);
  EXPECT_TRUE(mem.outputs().bvalid);
  EXPECT_EQ(mem.outputs().bresp, 3);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(mem.peek(kBase - 8 + i), 0);
  EXPECT_EQ(mem.failures(), 2u) << failures(mem);
}

}  // namespace
