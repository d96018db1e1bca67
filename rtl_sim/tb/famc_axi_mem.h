// The testbench's memory: an AXI4 slave behind the decoder's m_axi_* port (docs/memory.md, the
// contract), independent of Verilator so that a C++ master can drive it too (tests/rtl/test_axi_mem.cpp).
//
// Timing. The slave's outputs are registered: outputs() depends only on the model's state, never on the
// master's outputs of the same cycle. One cycle of the loop is: drive outputs() into the master, let it
// settle, read its outputs, clock(master). In the cycles' numbering of clock() calls (cycle() counts
// them from 0):
//   - an AR handshake in cycle c makes the burst's first R beat valid in cycle c + read_latency (+ its
//     random extra latency); its beats follow one per cycle at most, bursts in AR order, so the first
//     beat of a burst is valid at max(c + read_latency, the cycle after the previous burst's last beat);
//   - the last W beat of a burst in cycle c makes its B valid in cycle c + write_latency (+ extra),
//     B responses in AW order, one per cycle at most;
//   - arready is low while max_reads bursts are outstanding (AR taken, last R beat not yet taken),
//     awready while max_writes are (AW taken, B not yet taken); wready is high (it takes a W beat as
//     soon as it is offered after its AW handshake);
//   - in the random mode (gap > 0 or jitter > 0, drawn from seed), each burst draws 0 .. jitter extra
//     cycles of latency, and in every cycle arready, awready and wready are low, and a due R beat or B
//     response is withheld, each with probability gap.
// A read beat carries the memory's bytes at the cycle it is first offered.
//
// Checks (each a failure: failures() counts them, messages() keeps the first few with their cycle):
// a valid dropped or its payload changed before its ready (AR, AW, W); arburst/awburst other than INCR;
// arsize/awsize other than the full width; more than kMaxBurstBeats beats; a burst across 4 KiB; an
// address not a multiple of data_w / 8; a burst outside the window [base, base + size) (answered with
// DECERR, the memory untouched); wlast other than on the burst's last beat; wvalid with no AW handshake
// awaiting beats (docs/memory.md: a burst's W beats never precede its AW); rready low under rvalid and
// bready low under bvalid (the decoder keeps them at 1); with expect_idle, any valid at all; and
// check_drained() at the end of a stream: no burst outstanding.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "famc_rtl_random.h"

namespace famc_rtl {

// The master's outputs in one cycle.
struct AxiMasterOut {
  bool arvalid = false;
  uint32_t araddr = 0;
  uint8_t arlen = 0, arsize = 0, arburst = 0;
  bool rready = false;
  bool awvalid = false;
  uint32_t awaddr = 0;
  uint8_t awlen = 0, awsize = 0, awburst = 0;
  bool wvalid = false;
  uint64_t wdata[2] = {0, 0};  // bits 63:0, 127:64
  uint32_t wstrb = 0;
  bool wlast = false;
  bool bready = false;
};

// The slave's outputs in one cycle (the model's registered state).
struct AxiSlaveOut {
  bool arready = false;
  bool rvalid = false;
  uint64_t rdata[2] = {0, 0};
  uint8_t rresp = 0;
  bool rlast = false;
  bool awready = false;
  bool wready = false;
  bool bvalid = false;
  uint8_t bresp = 0;
};

// A part of the window whose traffic is counted apart (docs/memory.md's SLOT, PCLUSTER, PWEIGHT):
// offsets in bytes from the base. A burst belongs to the region holding its first byte.
struct AxiRegion {
  std::string name;
  uint64_t offset = 0, size = 0;
};

struct AxiMemConfig {
  uint64_t base = 0;  // the window's first byte address (a multiple of data_w / 8)
  uint64_t size = 0;  // its bytes
  int data_w = 64;    // 64 or 128 bits
  uint32_t read_latency = 20;   // >= 1
  uint32_t write_latency = 20;  // >= 1
  uint32_t max_reads = 8, max_writes = 8;  // outstanding bursts, >= 1
  uint32_t jitter = 0;  // extra latency of a burst, 0 .. jitter (random mode)
  double gap = 0.0;     // probability of a ready low or a response withheld, 0 .. < 1 (random mode)
  uint64_t seed = 1;
  bool expect_idle = false;  // the port must stay idle (a level-1 decoder)
  std::vector<AxiRegion> regions;
};

// A channel's traffic: bursts, beats and bus bytes (beats x data_w / 8).
struct AxiTraffic {
  uint64_t bursts = 0, beats = 0, bytes = 0;
};
struct AxiCounts {
  AxiTraffic read, write;
  uint64_t written_bytes = 0;  // the strobed bytes of the W beats
};

// A burst taken (the access log, on_access).
struct AxiAccess {
  uint64_t cycle;
  bool write;
  uint64_t addr;
  uint32_t beats;
};

class AxiMem {
 public:
  static constexpr uint32_t kMaxBurstBeats = 16;  // docs/memory.md: 1 .. 16 beats
  static constexpr size_t kMaxMessages = 8;
  static constexpr uint64_t kPageBytes = 4096;

  // Throws std::invalid_argument for a configuration out of range.
  explicit AxiMem(AxiMemConfig cfg) : cfg_(std::move(cfg)), rng_(cfg_.seed), regions_(cfg_.regions.size()) {
    if (cfg_.data_w != 64 && cfg_.data_w != 128) throw std::invalid_argument("AXI memory: data width 64 or 128");
    if (cfg_.read_latency < 1 || cfg_.write_latency < 1) throw std::invalid_argument("AXI memory: latency >= 1");
    if (cfg_.max_reads < 1 || cfg_.max_writes < 1) throw std::invalid_argument("AXI memory: outstanding bursts >= 1");
    if (!(cfg_.gap >= 0 && cfg_.gap < 1)) throw std::invalid_argument("AXI memory: gap probability 0 .. < 1");
    if (cfg_.base % bytes() != 0) throw std::invalid_argument("AXI memory: base not a multiple of the width");
    for (const AxiRegion& r : cfg_.regions)
      if (r.offset + r.size > cfg_.size) throw std::invalid_argument("AXI memory: region " + r.name + " outside the window");
    update_outputs();
  }

  const AxiMemConfig& config() const { return cfg_; }
  const AxiSlaveOut& outputs() const { return out_; }
  uint64_t cycle() const { return cycle_; }

  // One clock edge with the master's outputs of this cycle.
  void clock(const AxiMasterOut& m) {
    const AxiSlaveOut s = out_;
    if (cfg_.expect_idle && (m.arvalid || m.awvalid || m.wvalid))
      fail("a valid on a port that must stay idle (a decoder with on-chip memory)");
    check_held("AR", ar_held_, m.arvalid, s.arready, {m.araddr, m.arlen, m.arsize, m.arburst, 0, 0, false}, ar_prev_);
    check_held("AW", aw_held_, m.awvalid, s.awready, {m.awaddr, m.awlen, m.awsize, m.awburst, 0, 0, false}, aw_prev_);
    check_held("W", w_held_, m.wvalid, s.wready, {m.wdata[0], m.wdata[1], m.wstrb, 0, 0, 0, m.wlast}, w_prev_);

    if (m.arvalid && s.arready) take_read(m);
    if (s.rvalid) {
      if (!m.rready) fail("rready low under rvalid (docs/memory.md: rready is always 1)");
      else read_beat_taken();
    }
    if (m.awvalid && s.awready) take_write(m);
    if (m.wvalid) {
      if (wq_.empty()) fail("wvalid with no AW handshake awaiting beats (W before its AW)");
      else if (s.wready) write_beat(m);
    }
    if (s.bvalid) {
      if (!m.bready) fail("bready low under bvalid (docs/memory.md: bready is always 1)");
      else bq_.pop_front();
    }
    r_hold_ = s.rvalid && !m.rready;
    b_hold_ = s.bvalid && !m.bready;
    ++cycle_;
    update_outputs();
  }

  // No burst outstanding: every R beat and B response taken.
  bool idle() const { return rq_.empty() && wq_.empty() && bq_.empty(); }
  // At the end of a stream: a burst still outstanding is a failure.
  void check_drained() {
    if (!idle())
      fail(std::to_string(rq_.size()) + " read and " + std::to_string(wq_.size() + bq_.size()) +
           " write bursts outstanding at the end of the stream");
  }

  uint64_t failures() const { return failures_; }
  const std::vector<std::string>& messages() const { return messages_; }
  const AxiCounts& total() const { return total_; }
  const std::vector<AxiCounts>& per_region() const { return regions_; }  // as config().regions
  uint32_t peak_reads() const { return peak_reads_; }
  uint32_t peak_writes() const { return peak_writes_; }

  // The memory behind the port (zero where never written).
  uint8_t peek(uint64_t addr) const {
    const auto p = pages_.find(addr / kPageBytes);
    return p == pages_.end() ? 0 : p->second[addr % kPageBytes];
  }
  void poke(uint64_t addr, uint8_t v) { page(addr)[addr % kPageBytes] = v; }

  std::function<void(const AxiAccess&)> on_access;  // optional: every burst taken

 private:
  struct Burst {
    uint64_t addr = 0;
    uint32_t beats = 0, done = 0;
    uint64_t due = 0;  // the first cycle its R beat (read) or B response (write) may be offered
    bool inside = true;
    int region = -1;
  };
  // A channel's payload, compared while valid waits for ready.
  struct Payload {
    uint64_t a, b;
    uint32_t c;
    uint8_t d, e, f;
    bool last;
    bool operator!=(const Payload& o) const {
      return a != o.a || b != o.b || c != o.c || d != o.d || e != o.e || f != o.f || last != o.last;
    }
  };

  uint32_t bytes() const { return static_cast<uint32_t>(cfg_.data_w / 8); }
  uint32_t writes_outstanding() const { return static_cast<uint32_t>(wq_.size() + bq_.size()); }

  void fail(const std::string& what) {
    ++failures_;
    if (messages_.size() < kMaxMessages) messages_.push_back("cycle " + std::to_string(cycle_) + ": " + what);
  }
  // valid must stay high with the same payload until ready (the previous cycle's valid was not taken)
  void check_held(const char* ch, bool& held, bool valid, bool ready, const Payload& now, Payload& prev) {
    if (held && (!valid || now != prev)) fail(std::string(ch) + ": valid dropped or payload changed before ready");
    prev = now;
    held = valid && !ready;
  }

  // The checks of a burst taken; false if it is not wholly inside the window.
  bool check_burst(const char* ch, uint64_t addr, uint32_t len, uint32_t size, uint32_t burst) {
    const std::string c = ch;
    if (burst != 1) fail(c + ": burst type " + std::to_string(burst) + ", not INCR");
    if ((1u << size) != bytes()) fail(c + ": size " + std::to_string(size) + ", not the full width");
    if (len + 1 > kMaxBurstBeats) fail(c + ": " + std::to_string(len + 1) + " beats, more than 16");
    if (addr % bytes() != 0) fail(c + ": address " + hex(addr) + " not aligned to the width");
    const uint64_t end = addr + uint64_t{len + 1} * bytes();
    if (addr / kPageBytes != (end - 1) / kPageBytes) fail(c + ": burst at " + hex(addr) + " crosses 4 KiB");
    const bool inside = addr >= cfg_.base && end <= cfg_.base + cfg_.size;
    if (!inside) fail(c + ": burst at " + hex(addr) + " outside the window");
    return inside;
  }
  int region_of(uint64_t addr) const {
    for (size_t i = 0; i < cfg_.regions.size(); ++i) {
      const uint64_t lo = cfg_.base + cfg_.regions[i].offset;
      if (addr >= lo && addr < lo + cfg_.regions[i].size) return static_cast<int>(i);
    }
    return -1;
  }
  static std::string hex(uint64_t v) {
    char s[24];
    std::snprintf(s, sizeof s, "0x%llx", static_cast<unsigned long long>(v));
    return s;
  }
  template <class F>
  void count(int region, F f) {
    f(total_);
    if (region >= 0) f(regions_[static_cast<size_t>(region)]);
  }

  void take_read(const AxiMasterOut& m) {
    Burst b;
    b.addr = m.araddr;
    b.beats = m.arlen + 1u;
    b.inside = check_burst("AR", b.addr, m.arlen, m.arsize, m.arburst);
    b.region = region_of(b.addr);
    b.due = cycle_ + cfg_.read_latency + rng_.upto(cfg_.jitter);
    rq_.push_back(b);
    peak_reads_ = std::max(peak_reads_, static_cast<uint32_t>(rq_.size()));
    count(b.region, [](AxiCounts& k) { ++k.read.bursts; });
    if (on_access) on_access({cycle_, false, b.addr, b.beats});
  }
  void read_beat_taken() {
    Burst& b = rq_.front();
    count(b.region, [this](AxiCounts& k) {
      ++k.read.beats;
      k.read.bytes += bytes();
    });
    if (++b.done == b.beats) rq_.pop_front();
  }
  void take_write(const AxiMasterOut& m) {
    Burst b;
    b.addr = m.awaddr;
    b.beats = m.awlen + 1u;
    b.inside = check_burst("AW", b.addr, m.awlen, m.awsize, m.awburst);
    b.region = region_of(b.addr);
    wq_.push_back(b);
    peak_writes_ = std::max(peak_writes_, writes_outstanding());
    count(b.region, [](AxiCounts& k) { ++k.write.bursts; });
    if (on_access) on_access({cycle_, true, b.addr, b.beats});
  }
  void write_beat(const AxiMasterOut& m) {
    Burst& b = wq_.front();
    const bool last = b.done + 1 == b.beats;
    if (m.wlast != last) fail(std::string("W: wlast ") + (m.wlast ? "on beat " : "missing on beat ") +
                              std::to_string(b.done + 1) + " of " + std::to_string(b.beats));
    const uint64_t addr = b.addr + uint64_t{b.done} * bytes();
    uint64_t strobed = 0;
    for (uint32_t i = 0; i < bytes(); ++i) {
      if (!((m.wstrb >> i) & 1)) continue;
      ++strobed;
      if (b.inside) poke(addr + i, static_cast<uint8_t>(m.wdata[i / 8] >> (8 * (i % 8))));
    }
    count(b.region, [&](AxiCounts& k) {
      ++k.write.beats;
      k.write.bytes += bytes();
      k.written_bytes += strobed;
    });
    if (++b.done < b.beats) return;
    b.due = cycle_ + cfg_.write_latency + rng_.upto(cfg_.jitter);
    bq_.push_back(b);
    wq_.pop_front();
  }

  // The outputs of the coming cycle, from the state after the edge. Every random draw is made in
  // every cycle, so the pattern depends on the seed and the cycle only.
  void update_outputs() {
    const bool ar_gap = rng_.chance(cfg_.gap), aw_gap = rng_.chance(cfg_.gap), w_gap = rng_.chance(cfg_.gap);
    const bool r_gap = rng_.chance(cfg_.gap), b_gap = rng_.chance(cfg_.gap);
    out_.arready = rq_.size() < cfg_.max_reads && !ar_gap;
    out_.awready = writes_outstanding() < cfg_.max_writes && !aw_gap;
    out_.wready = !w_gap;
    // a response offered and not taken stays offered, unchanged
    if (!r_hold_) {
      out_.rvalid = !rq_.empty() && rq_.front().due <= cycle_ && !r_gap;
      out_.rdata[0] = out_.rdata[1] = 0;
      out_.rresp = 0;
      out_.rlast = false;
      if (out_.rvalid) {
        const Burst& b = rq_.front();
        const uint64_t addr = b.addr + uint64_t{b.done} * bytes();
        if (b.inside) {
          for (uint32_t i = 0; i < bytes(); ++i) out_.rdata[i / 8] |= uint64_t{peek(addr + i)} << (8 * (i % 8));
        }
        out_.rresp = b.inside ? 0 : 3;  // DECERR outside the window
        out_.rlast = b.done + 1 == b.beats;
      }
    }
    if (!b_hold_) {
      out_.bvalid = !bq_.empty() && bq_.front().due <= cycle_ && !b_gap;
      out_.bresp = out_.bvalid && !bq_.front().inside ? 3 : 0;
    }
  }

  uint8_t* page(uint64_t addr) {
    std::unique_ptr<uint8_t[]>& p = pages_[addr / kPageBytes];
    if (!p) p = std::make_unique<uint8_t[]>(kPageBytes);  // zero-filled
    return p.get();
  }

  AxiMemConfig cfg_;
  Random rng_;
  std::unordered_map<uint64_t, std::unique_ptr<uint8_t[]>> pages_;
  std::deque<Burst> rq_;  // reads taken, in order, until their last beat is taken
  std::deque<Burst> wq_;  // writes taken, awaiting W beats
  std::deque<Burst> bq_;  // writes whose beats are in, until their B is taken
  AxiSlaveOut out_;
  uint64_t cycle_ = 0;
  bool r_hold_ = false, b_hold_ = false;
  bool ar_held_ = false, aw_held_ = false, w_held_ = false;
  Payload ar_prev_{}, aw_prev_{}, w_prev_{};
  uint64_t failures_ = 0;
  std::vector<std::string> messages_;
  AxiCounts total_;
  std::vector<AxiCounts> regions_;
  uint32_t peak_reads_ = 0, peak_writes_ = 0;
};

}  // namespace famc_rtl
