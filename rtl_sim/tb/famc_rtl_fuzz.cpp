// famc_rtl_fuzz: a long differential run of the RTL decoder (famc_dec_top, Verilated) against the
// golden C model and the HLS model on mutated streams (docs/robustness.md, "RTL differential run").
// --build NAME picks the Verilated build (famc_rtl_run --build: famc, the default; level2, level2_axi
// with FAMC_RTL_LEVEL2).
//
// Seeds: every *.famc below 200 KiB under tests/codec/frozen and vectors/ (the conformance vectors
// and their error streams), or the folders given with --corpus. Per iteration, from its own
// splitmix64 state (the run's seed and the iteration number, so one iteration replays alone), it
// picks a seed stream and one to four mutations (bit flips, byte replacements, insertions, deletions,
// truncation, a splice of two streams, a random section byte count, a header byte), cycles through
// the configurations, and decodes the mutant with
//   - the C model (famc::decode_stream): the status code the hardware must give (tests/hls,
//     expected_code: the C model's, or this hardware's documented refusal: V or T above the hardware
//     profile -> hw_limit, entropy coder nary or coder1 -> unsupported_version);
//   - the HLS model (famc_hls fast build; every FIFO of depth 1 for "minimal", else the standard
//     depths), under a 50 M-cycle cap;
//   - the RTL in that configuration, under a watchdog budget derived from the stream (test_rtl's
//     budget_for: ten times the cycles of the intact seed stream, or of the mutant in the HLS model if
//     more, plus 100 per vertex of the build's level; four times that with stalls; with the external
//     memory the first term times the memory's slowdown bound, memory_factor).
// A build above level 1 takes streams the HLS model (level 1) refuses with hw_limit: those are
// checked against the C model alone (its status, and its output when it decodes). A build with its
// per-vertex state in the external memory runs every case with the memory's timing drawn from the
// iteration's state (latency, jitter, ready gaps, outstanding bursts, the window's base address):
// the output must not depend on it, the memory model's protocol checks must hold, and the cycles are
// not compared (the HLS model has no memory).
// Checks: no watchdog, no deadlock, no assertion failure (RTL and HLS model); the RTL's status code,
// message and source and its counters equal the HLS model's (famc_rtl::counter_difference: with the
// cycles, busy counts and FIFO peaks in the configurations the HLS model models); the RTL's output
// words equal the HLS model's word by word, the words before an error included; the status code is the
// expected one; when both decode, the output equals the C model's (first_divergence). With
// --stall-share F (default 0.25) a share F of the iterations runs the RTL with random input gaps and output
// back-pressure (10 .. 50 % of the cycles): the same checks, without the cycle comparison.
//
// A failure writes the mutant to OUT/rtl-fuzz-<seed>-<iteration>.famc, prints what differed and how to
// replay it, and exits 1; with --keep-going the run goes on, counting the failures by kind (the first
// line of what differed, its numbers left out), printing the first of each kind in full, writing the
// first 10 mutants of each, and exits 1 at its end. At the end: the counts per configuration, the
// status codes, the mutations, the largest cycle count and the throughput, and with the external
// memory its timings and traffic.
//
// Every option is checked (numbers in their range, --stall at most 0.99, the --corpus folders, the
// --out folder created and writable) before the first iteration. Exit codes, the famc CLI's: 0 no
// failure; 1 a failure; 2 bad usage; 4 a file or folder that cannot be read or written.
//
//   famc_rtl_fuzz [--build B] [--seed S] [--seconds N] [--iterations N] [--start K] [--configs a,b,c]
//                 [--corpus DIR]... [--out DIR] [--stall-share F] [--progress SECONDS] [--keep-going]
//   famc_rtl_fuzz --replay FILE [--build B] [--configs a,b,c] [--stall P] [--stall-seed S] [MEMORY]
// MEMORY (a replay on a build with the external memory): famc_rtl_run's --mem-latency N, --mem-jitter
// MAX, --mem-ready P, --mem-outstanding N, --mem-base ADDR; --stall-seed seeds the stalls and the
// memory's random timing (famc_rtl_run's --seed).
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "famc_rtl_compare.h"
#include "famc_rtl_decoder.h"
#include "famc_tb_cli.h"
#include "hls_test_util.h"

namespace {

namespace fs = std::filesystem;
using famc_hls_test::Decoded;
using Clock = std::chrono::steady_clock;

constexpr uint64_t kHlsCap = 50000000;       // the HLS model's cycle cap (fuzz_hls_differential's)
constexpr size_t kMaxSeedBytes = 200 * 1024;  // seed streams below 200 KiB (scripts/fuzz's corpus)
constexpr size_t kMaxMutantBytes = 1 << 20;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---- seeds ------------------------------------------------------------------------------------------

struct Seed {
  std::string name;
  std::vector<uint8_t> bytes;
  uint64_t cycles = 0;  // the HLS model's, standard FIFO depths (the watchdog budget's base)
};

std::vector<Seed> load_seeds(const std::vector<std::string>& dirs) {
  std::vector<Seed> v;
  for (const std::string& d : dirs) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(d, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_regular_file() && it->path().extension() == ".famc" && it->file_size() < kMaxSeedBytes)
        files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      Seed s;
      s.name = fs::relative(p, fs::path(d).parent_path()).string();
      s.bytes = famc_hls_test::read_file(p.string());
      famc_hls::Decoded out;
      famc_hls::Collector sink(out);
      s.cycles = famc_hls_test::shared_decoder().decode(s.bytes.data(), s.bytes.size(), sink,
                                                         famc_hls::Depths::standard, kHlsCap).cycles;
      v.push_back(std::move(s));
    }
  }
  return v;
}

// The offsets of the section byte counts (a 32-bit little-endian count, then that many bytes, after
// the 40-byte header), as far as the counts lead inside the stream.
std::vector<size_t> section_counts(const std::vector<uint8_t>& s) {
  std::vector<size_t> at;
  size_t o = famc::kStreamHeaderBytes;
  while (o + 4 <= s.size()) {
    at.push_back(o);
    const uint64_t n = uint64_t{s[o]} | uint64_t{s[o + 1]} << 8 | uint64_t{s[o + 2]} << 16 | uint64_t{s[o + 3]} << 24;
    o += 4 + static_cast<size_t>(std::min<uint64_t>(n, s.size()));
  }
  return at;
}

// ---- mutations --------------------------------------------------------------------------------------

enum Mutation { kBitFlip, kByteReplace, kInsert, kDelete, kTruncate, kSplice, kSectionCount, kHeaderByte, kNumMutations };
const char* const kMutationNames[kNumMutations] = {"bit flips",  "byte replacements", "insertions",
                                                   "deletions",  "truncation",        "splice",
                                                   "section byte count", "header byte"};

class Rng {
 public:
  explicit Rng(uint64_t seed) : r_(seed) {}
  uint64_t next() { return r_.next(); }
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(r_.next() % n); }
  bool chance(double p) { return r_.chance(p); }
  uint8_t byte() { return static_cast<uint8_t>(r_.next()); }
  // 1 .. max, small counts more likely (each further one with probability 1/2)
  size_t small(size_t max) {
    size_t n = 1;
    while (n < max && chance(0.5)) ++n;
    return n;
  }

 private:
  famc_rtl::Random r_;
};

struct Mutant {
  std::vector<uint8_t> bytes;
  std::string what;          // the seed and the mutations, for the report
  uint64_t intact_cycles = 0;
  std::vector<int> kinds;
  bool unchanged = false;  // the mutations gave the seed's bytes back
};

void put_u32(std::vector<uint8_t>& s, size_t at, uint32_t v) {
  for (size_t i = 0; i < 4 && at + i < s.size(); ++i) s[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

// Applies one mutation of kind k to m (seeds: for a splice).
void mutate(Rng& rng, int k, Mutant& m, const std::vector<Seed>& seeds) {
  std::vector<uint8_t>& s = m.bytes;
  std::ostringstream w;
  if (s.empty() && k != kSplice) k = kInsert;
  switch (k) {
    case kBitFlip: {
      const size_t n = rng.small(8);
      w << "flip bits";
      for (size_t i = 0; i < n; ++i) {
        const size_t bit = rng.below(s.size() * 8);
        s[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
        w << " " << bit / 8 << "." << bit % 8;
      }
      break;
    }
    case kByteReplace: {
      const size_t n = rng.small(4);
      w << "replace bytes";
      for (size_t i = 0; i < n; ++i) {
        const size_t at = rng.below(s.size());
        const uint8_t choices[5] = {0x00, 0xff, rng.byte(), static_cast<uint8_t>(s[at] + 1 + rng.below(8)),
                                    static_cast<uint8_t>(s[at] ^ 0x80)};
        s[at] = choices[rng.below(5)];
        w << " [" << at << "]=" << unsigned{s[at]};
      }
      break;
    }
    case kInsert: {
      const size_t at = rng.below(s.size() + 1), n = rng.small(16);
      std::vector<uint8_t> ins(n);
      const bool copy = !s.empty() && rng.chance(0.5);  // a copy of bytes of the stream, or random bytes
      const size_t from = rng.below(s.size());
      for (size_t i = 0; i < n; ++i) ins[i] = copy ? s[(from + i) % s.size()] : rng.byte();
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), ins.begin(), ins.end());
      w << "insert " << n << (copy ? " copied" : " random") << " bytes at " << at;
      break;
    }
    case kDelete: {
      const size_t at = rng.below(s.size()), n = std::min(rng.small(16), s.size() - at);
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(at), s.begin() + static_cast<std::ptrdiff_t>(at + n));
      w << "delete " << n << " bytes at " << at;
      break;
    }
    case kTruncate: {
      const size_t len = rng.below(s.size());
      s.resize(len);
      w << "truncate to " << len << " bytes";
      break;
    }
    case kSplice: {
      const Seed& b = seeds[rng.below(seeds.size())];
      size_t cut_a, cut_b;
      if (rng.chance(0.5)) {  // at section boundaries: sections of one stream in the place of another's
        std::vector<size_t> sa = section_counts(s), sb = section_counts(b.bytes);
        sa.push_back(s.size());
        sb.push_back(b.bytes.size());
        cut_a = std::min(sa[rng.below(sa.size())], s.size());
        cut_b = std::min(sb[rng.below(sb.size())], b.bytes.size());
      } else {
        cut_a = rng.below(s.size() + 1);
        cut_b = rng.below(b.bytes.size() + 1);
      }
      s.resize(cut_a);
      s.insert(s.end(), b.bytes.begin() + static_cast<std::ptrdiff_t>(cut_b), b.bytes.end());
      m.intact_cycles = std::max(m.intact_cycles, b.cycles);
      w << "splice: first " << cut_a << " bytes, then " << b.name << " from byte " << cut_b;
      break;
    }
    case kSectionCount: {
      const std::vector<size_t> at = section_counts(s);
      if (at.empty()) return mutate(rng, kByteReplace, m, seeds);
      const size_t o = at[rng.below(at.size())];
      const uint32_t old = static_cast<uint32_t>(s[o]) | static_cast<uint32_t>(s[o + 1]) << 8 |
                           static_cast<uint32_t>(s[o + 2]) << 16 | static_cast<uint32_t>(s[o + 3]) << 24;
      uint32_t v = 0;
      switch (rng.below(6)) {
        case 0: v = static_cast<uint32_t>(rng.next()); break;
        case 1: v = static_cast<uint32_t>(rng.below(2 * s.size() + 1)); break;
        case 2: v = old + static_cast<uint32_t>(rng.small(8)); break;
        case 3: v = old - static_cast<uint32_t>(rng.small(8)); break;
        case 4: v = rng.chance(0.5) ? 0u : 0xffffffffu; break;
        default: {  // another section's count
          const size_t p = at[rng.below(at.size())];
          v = static_cast<uint32_t>(s[p]) | static_cast<uint32_t>(s[p + 1]) << 8 | static_cast<uint32_t>(s[p + 2]) << 16 |
              static_cast<uint32_t>(s[p + 3]) << 24;
        }
      }
      put_u32(s, o, v);
      w << "section byte count at " << o << ": " << old << " -> " << v;
      break;
    }
    case kHeaderByte: {
      const size_t at = 4 + rng.below(std::min<size_t>(famc::kStreamHeaderBytes, s.size()) - std::min<size_t>(4, s.size()));
      if (at >= s.size()) return mutate(rng, kBitFlip, m, seeds);
      const uint8_t choices[4] = {0x00, 0xff, rng.byte(), static_cast<uint8_t>(s[at] + (rng.chance(0.5) ? 1 : 255))};
      s[at] = choices[rng.below(4)];
      w << "header byte [" << at << "]=" << unsigned{s[at]};
      break;
    }
  }
  if (s.size() > kMaxMutantBytes) s.resize(kMaxMutantBytes);
  m.what += "; " + w.str();
  m.kinds.push_back(k);
}

Mutant make_mutant(Rng& rng, const std::vector<Seed>& seeds) {
  const Seed& a = seeds[rng.below(seeds.size())];
  Mutant m{a.bytes, a.name, a.cycles, {}};
  const size_t n = rng.chance(0.6) ? 1 : 1 + rng.small(3);
  for (size_t i = 0; i < n; ++i) mutate(rng, static_cast<int>(rng.below(kNumMutations)), m, seeds);
  m.unchanged = m.bytes == a.bytes;
  return m;
}

// ---- the build's level and its memory --------------------------------------------------------------

// The status a build of hardware level `level` must give: expected_code's (the HLS model's profile,
// level 1), except for a stream the HLS model refuses with hw_limit that the level holds (beyond_hls):
// the C model's.
uint32_t expected_at_level(const std::vector<uint8_t>& s, const famc_hls_test::Reference& ref, int level,
                           bool& beyond_hls) {
  const uint32_t want = famc_hls_test::expected_code(s, ref);
  beyond_hls = false;
  if (want != famc_hls::to_word(famc::StatusCode::hw_limit)) return want;
  famc::MemoryByteSource src(s.data(), s.size());
  famc::StreamHeader h;
  const famc::profile::Level l = famc::profile::level(level);
  if (famc::read_stream_header(src, h).ok() && h.num_vertices <= l.max_vertices && h.num_triangles <= l.max_triangles) {
    beyond_hls = true;
    return static_cast<uint32_t>(ref.status.code);
  }
  return want;
}

// The memory's timing of one case (a build with its per-vertex state in the external memory): a
// latency of 1 cycle, a short one (2 .. 32) or a DRAM-like one (60 .. 200), a third of the cases
// each; half of them with jitter (0 .. 64 cycles more a burst), half with ready gaps (0.05 .. 0.5 of the
// cycles), independently; 1 .. 16 bursts outstanding; the window at a random 4 KiB page of the
// 32-bit address space.
constexpr uint32_t kMaxLatency = 200, kMaxJitter = 64;
famc_rtl::MemoryOptions draw_memory(Rng& rng, int level) {
  famc_rtl::MemoryOptions m;
  switch (rng.below(3)) {
    case 0: m.latency = 1; break;
    case 1: m.latency = static_cast<uint32_t>(2 + rng.below(31)); break;
    default: m.latency = static_cast<uint32_t>(60 + rng.below(kMaxLatency - 60 + 1));
  }
  m.jitter = rng.chance(0.5) ? static_cast<uint32_t>(rng.below(kMaxJitter + 1)) : 0;
  // k / 20: the double that --mem-ready reads back from its printed value
  m.ready_gap = rng.chance(0.5) ? static_cast<double>(1 + rng.below(10)) / 20 : 0.0;
  m.outstanding = static_cast<uint32_t>(1 + rng.below(16));
  const uint64_t pages = ((uint64_t{1} << 32) - famc_rtl::memory_window_bytes(level)) / 4096;
  m.base = static_cast<uint32_t>(rng.below(pages + 1) * 4096);
  return m;
}

// How many times the HLS model's cycles (no memory) a case's watchdog allows for the memory's timing
// m: the time of a 16-beat burst (latency + jitter + 16 cycles) over the 16 cycles of its beats, with
// at most min(outstanding, 4) bursts overlapping (a read stream's buffer holds four), each beat
// delayed by ready gaps 1 / (1 - gap) times on average. Generous on the seed streams, which are not
// memory-bound (the slowest timing, latency 200, jitter 64, gaps 0.5, one burst outstanding, takes
// 1.75 .. 3.11 times the cycles of a 1-cycle latency on the frozen streams); the run prints the
// largest share of its budget a case took.
uint64_t memory_factor(const famc_rtl::MemoryOptions& m) {
  const double overlap = std::min<uint32_t>(m.outstanding, 4);
  const double burst = (m.latency + m.jitter + 16.0) / (16.0 * overlap);
  return static_cast<uint64_t>(std::ceil(std::max(burst, 1.0) / (1 - m.ready_gap)));
}

// ---- one case -------------------------------------------------------------------------------------

bool hls_models(const std::string& config) { return config == "standard" || config == "minimal"; }

struct Outcome {
  std::string failure;  // empty: every check held
  uint32_t code = 0;    // the RTL's status code
  uint32_t error = 0;
  bool refusal = false;         // the hardware's documented refusal (the C model decodes or ends otherwise)
  bool cmodel_message = false;  // the RTL's message (error id) is the C model's, or a refusal
  bool beyond_hls = false;      // a stream the build's level holds and the HLS model refuses (hw_limit)
  uint64_t cycles = 0, budget = 0;
  famc_rtl::AxiCounts memory;   // the external memory's traffic
  uint64_t words = 0, pos_words = 0;  // the RTL's output words (compared with the HLS model's), of them positions
  double t_c = 0, t_hls = 0, t_rtl = 0;
};

struct CaseOptions {
  std::string config;
  famc::cycles::ArchConfig arch;
  int level = 1;          // the build's hardware level
  bool external = false;  // the build's per-vertex state in the external memory
  uint64_t intact_cycles = 0;
  double stall = 0;
  uint64_t stall_seed = 1;  // RunOptions::seed: the stalls' and the memory's random timing
  famc_rtl::MemoryOptions memory;
};

// test_rtl's budget_for at the build's level (100 cycles more for each vertex it holds beyond the HLS
// model's profile), the intact cycles scaled by memory_factor with the external memory; four times
// that with stalls.
uint64_t watchdog_budget(uint64_t intact_cycles, const CaseOptions& c) {
  const uint64_t extra_vertices = famc::profile::level(c.level).max_vertices - uint64_t{famc_hls::kMaxVertices};
  const uint64_t scaled = intact_cycles * (c.external ? memory_factor(c.memory) : 1);
  return (famc_rtl::budget_for(scaled) + 100 * extra_vertices) * (c.stall > 0 ? 4 : 1);
}

// The replay options of a case's stalls and memory timing.
std::string replay_options(const CaseOptions& c) {
  std::ostringstream o;
  if (c.stall > 0) o << " --stall " << c.stall;
  if (c.external)
    o << " --mem-latency " << c.memory.latency << " --mem-jitter " << c.memory.jitter << " --mem-ready "
      << c.memory.ready_gap << " --mem-outstanding " << c.memory.outstanding << " --mem-base 0x" << std::hex
      << c.memory.base << std::dec;
  if (c.stall > 0 || c.external) o << " --stall-seed " << c.stall_seed;
  return o.str();
}

Outcome check(famc_rtl::Decoder& rtl, const std::vector<uint8_t>& s, const CaseOptions& c) {
  Outcome o;
  auto t0 = Clock::now();
  const famc_hls_test::Reference ref = famc_hls_test::decode_reference(s, false);
  const uint32_t want = expected_at_level(s, ref, c.level, o.beyond_hls);
  o.t_c = seconds_since(t0);

  t0 = Clock::now();
  Decoded hls_out;
  famc_hls::Collector hls_collect(hls_out);
  famc_rtl::WordLog hls_words(hls_collect);
  famc_hls::Decoder& hls = famc_hls_test::shared_decoder();
  const famc_hls::DecodeReport h = hls.decode(s.data(), s.size(), hls_words,
                                              c.config == "minimal" ? famc_hls::Depths::minimal : famc_hls::Depths::standard,
                                              kHlsCap);
  hls_out.code = static_cast<uint32_t>(h.status.code);
  o.t_hls = seconds_since(t0);

  t0 = Clock::now();
  Decoded rtl_out;
  famc_hls::Collector rtl_collect(rtl_out);
  famc_rtl::WordLog rtl_words(rtl_collect);
  famc_rtl::RunOptions opt;
  opt.arch = c.arch;
  opt.stall = c.stall;
  opt.seed = c.stall_seed;
  opt.memory = c.memory;
  o.budget = watchdog_budget(std::max(c.intact_cycles, h.cycles), c);
  opt.max_cycles = o.budget;
  const famc_rtl::Report r = rtl.decode(s.data(), s.size(), rtl_words, opt);
  rtl_out.code = static_cast<uint32_t>(r.status.code);
  rtl_out.error = static_cast<uint32_t>(r.status.error);
  o.t_rtl = seconds_since(t0);
  o.code = rtl_out.code;
  o.error = rtl_out.error;
  o.cycles = r.cycles;
  o.words = rtl_words.words.size();
  o.pos_words = rtl_out.pos_words;
  o.memory = r.memory.total;
  o.refusal = want != static_cast<uint32_t>(ref.status.code);
  o.cmodel_message = o.refusal || rtl_out.error == static_cast<uint32_t>(ref.status.error);

  std::ostringstream f;
  // the HLS model's cycles are the RTL's with the memory on chip, in the configurations it models
  const bool timing = hls_models(c.config) && c.stall == 0 && !c.external;
  std::string d;
  if (r.watchdog) {
    f << "RTL watchdog: no end word within " << o.budget << " cycles";
  } else if (r.deadlock) {
    f << "RTL deadlock after " << r.cycles << " cycles";
  } else if (r.assertion_failures) {
    f << r.assertion_failures << " SystemVerilog assertion failures";
  } else if (h.watchdog || h.deadlock) {
    f << "the HLS model " << (h.watchdog ? "ran past its cap of " : "deadlocked within ") << kHlsCap << " cycles";
  } else if (!o.beyond_hls && !(d = famc_rtl::counter_difference(h, r, timing)).empty()) {
    f << "counters differ from the HLS model's:" << d;
  } else if (!o.beyond_hls && !(d = famc_rtl::word_divergence(hls_words.words, rtl_words.words)).empty()) {
    f << "output differs from the HLS model's: " << d;
  } else if (!rtl_out.protocol_error.empty()) {
    f << "output protocol: " << rtl_out.protocol_error;
  } else if (rtl_out.code != want) {
    f << "status " << famc_hls::status_code_name(rtl_out.code) << " (" << famc_hls::error_message(rtl_out.error)
      << (o.beyond_hls ? "" : "; the HLS model's too") << "), the C model "
      << famc_hls::status_code_name(static_cast<uint32_t>(ref.status.code))
      << " (" << ref.status.message << "), expected " << famc_hls::status_code_name(want);
  } else if (rtl_out.code == 0 && !(d = famc_hls_test::first_divergence(ref.out, rtl_out)).empty()) {
    f << "output differs from the C model's: " << d;
  } else if (r.memory.failures) {  // last: the output checks hold whatever the memory saw
    f << r.memory.failures << " memory failures (famc_axi_mem.h's checks), the first: " << r.memory.messages.front();
    for (size_t i = 1; i < r.memory.messages.size(); ++i) f << "\n    " << r.memory.messages[i];
  }
  o.failure = f.str();
  return o;
}

// ---- the run --------------------------------------------------------------------------------------

struct ConfigStats {
  uint64_t iterations = 0, decoded = 0, rejected = 0, refusals = 0, stalled = 0, other_messages = 0;
  uint64_t words = 0, rejected_after_positions = 0, decoded_unchanged = 0, beyond_hls = 0;
  uint64_t max_cycles = 0, cycles = 0;
  std::string max_cycles_what;
  std::map<std::string, uint64_t> codes;
  double t_rtl = 0;
  // the external memory: cases by latency (1, 2 .. 32, 60 ..), with jitter, with ready gaps, with one
  // burst outstanding; the traffic; the largest share of its watchdog budget a case took
  uint64_t latency[3] = {}, jittered = 0, gapped = 0, one_outstanding = 0;
  uint64_t read_bytes = 0, write_bytes = 0, bursts = 0;
  double max_budget_share = 0;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> v;
  std::stringstream in(s);
  std::string x;
  while (std::getline(in, x, sep))
    if (!x.empty()) v.push_back(x);
  return v;
}

// Failures of one kind (--keep-going): what differed, its numbers left out.
struct FailureKind {
  uint64_t count = 0, first_iteration = 0;
  std::string config;
};
constexpr uint64_t kMaxMutantsPerKind = 10;
std::string failure_kind(const std::string& failure) {
  std::string k;
  for (char ch : failure.substr(0, failure.find('\n'))) {
    const bool digit = ch >= '0' && ch <= '9';
    if (!digit) k += ch;
    else if (k.empty() || k.back() != '#') k += '#';
  }
  return k;
}
std::string failures_text(const std::map<std::string, FailureKind>& failures) {
  if (failures.empty()) return "no failure";
  uint64_t n = 0;
  for (const auto& kv : failures) n += kv.second.count;
  return std::to_string(n) + " failures of " + std::to_string(failures.size()) + " kinds";
}

uint64_t iteration_seed(uint64_t seed, uint64_t iteration) {
  famc_rtl::Random r(seed ^ (iteration * 0xd1342543de82ef95ull));
  r.next();
  return r.next();
}

constexpr const char* kUsage =
    "usage: famc_rtl_fuzz [--build B] [--seed S] [--seconds N] [--iterations N] [--start K] [--configs a,b,c]\n"
    "                     [--corpus DIR]... [--out DIR] [--stall-share F] [--progress SECONDS] [--keep-going]\n"
    "       famc_rtl_fuzz --replay FILE [--build B] [--configs a,b,c] [--stall P] [--stall-seed S] [MEMORY]\n"
    "MEMORY: --mem-latency N, --mem-jitter MAX, --mem-ready P, --mem-outstanding N, --mem-base ADDR\n"
    "        (famc_rtl_run's; a build with the external memory); --stall-seed also seeds its timing\n"
    "Exit codes: 0 no failure; 1 a failure (the mutant is written to --out; with --keep-going the run\n"
    "goes on and counts them); 2 bad usage; 4 a file or folder could not be read or written.\n";

int run(int argc, char** argv) {
  using famc_tb::parse_count;
  using famc_tb::parse_number;
  uint64_t seed = static_cast<uint64_t>(std::chrono::system_clock::now().time_since_epoch().count()) % 1000000007ull;
  double seconds = 0, stall_share = 0.25, replay_stall = 0, progress = 60;
  uint64_t iterations = 0, start = 0, replay_stall_seed = 1;
  std::vector<std::string> configs = {"standard", "minimal", "fast"}, corpus;
  std::string out_dir = ".", replay, build = "famc";
  famc_rtl::MemoryOptions replay_memory;
  bool replay_memory_given = false, keep_going = false;
  famc_tb::Args args(argc, argv);
  while (args.more()) {
    const std::string a = args.next();
    if (a == "--build") build = args.value(a);
    else if (a == "--seed") seed = parse_count(a, args.value(a), "the run's seed");
    else if (a == "--seconds") seconds = parse_number(a, args.value(a), 0, 1e9, "the run's length in seconds (0: none)");
    else if (a == "--iterations") iterations = parse_count(a, args.value(a), "the number of iterations (0: no limit)");
    else if (a == "--start") start = parse_count(a, args.value(a), "the first iteration");
    else if (a == "--configs") configs = split(args.value(a), ',');
    else if (a == "--corpus") corpus.push_back(args.value(a));
    else if (a == "--out") out_dir = args.value(a);
    else if (a == "--stall-share") stall_share = parse_number(a, args.value(a), 0, 1, "the share of the iterations run with stalls");
    else if (a == "--progress") progress = parse_number(a, args.value(a), 0, 1e9, "the seconds between progress lines (0: none)");
    else if (a == "--replay") replay = args.value(a);
    else if (a == "--keep-going") keep_going = true;
    else if (a == "--stall") replay_stall = famc_tb::parse_stall(a, args.value(a));
    else if (a == "--stall-seed") replay_stall_seed = parse_count(a, args.value(a), "the seed of the stalls and memory timing");
    else if (a == "--mem-latency") {
      replay_memory.latency = static_cast<uint32_t>(parse_count(a, args.value(a), 1, 1000000, "the memory's latency in cycles"));
      replay_memory_given = true;
    } else if (a == "--mem-jitter") {
      replay_memory.jitter = static_cast<uint32_t>(parse_count(a, args.value(a), 0, 1000000, "the memory's most extra latency"));
      replay_memory_given = true;
    } else if (a == "--mem-ready") {
      replay_memory.ready_gap = parse_number(a, args.value(a), 0, famc_tb::kMaxStall,
                                             "the probability per cycle of a memory ready low or a response withheld");
      replay_memory_given = true;
    } else if (a == "--mem-outstanding") {
      replay_memory.outstanding = static_cast<uint32_t>(parse_count(a, args.value(a), 1, 256, "the bursts outstanding"));
      replay_memory_given = true;
    } else if (a == "--mem-base") {
      replay_memory.base = static_cast<uint32_t>(parse_count(a, args.value(a), 0, 0xffffffffu, "the memory window's byte address"));
      replay_memory_given = true;
    }
    else if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return famc_tb::kExitOk;
    }
    else throw famc_tb::UsageError("unknown option or argument " + a);
  }
  if (configs.empty()) throw famc_tb::UsageError("--configs: no configuration given");
  if (replay.empty() && (replay_stall > 0 || replay_stall_seed != 1 || replay_memory_given))
    throw famc_tb::UsageError("--stall, --stall-seed and --mem-* go with --replay (a run draws its own)");
  const std::unique_ptr<famc_rtl::Decoder> rtl = famc_rtl::make_decoder(build);
  if (!rtl) {
    std::string names;
    for (const std::string& n : famc_rtl::build_names()) names += " " + n;
    throw famc_tb::UsageError("--build: no RTL build " + build + " (this program has:" + names + ")");
  }
  const int level = rtl->level();
  const bool external = !rtl->vertices_on_chip();
  if (replay_memory_given && !external)
    throw famc_tb::UsageError("--mem-*: the build " + build + " keeps its per-vertex state on chip");
  const std::string memory_fits = famc_rtl::check_memory(replay_memory, level);
  if (!memory_fits.empty()) throw famc_tb::UsageError("--mem-*: " + memory_fits);
  std::vector<famc::cycles::ArchConfig> archs;
  for (const std::string& c : configs) {
    famc::cycles::ArchConfig arch;
    if (!famc::cycles::preset(c, arch))
      throw famc_tb::UsageError("--configs: " + c + " is not a named configuration (famc_rtl_run --configs)");
    const std::string fits = famc::cycles::check_within(arch, rtl->hardware());
    if (!fits.empty()) throw famc_tb::UsageError("--configs: " + c + " does not fit the build's hardware: " + fits);
    archs.push_back(arch);
  }

  if (!replay.empty()) {  // one stream through every check, in each configuration
    const std::vector<uint8_t> s = famc_tb::read_input(replay);
    famc_hls::Decoded out;
    famc_hls::Collector sink(out);
    CaseOptions c;
    c.intact_cycles = famc_hls_test::shared_decoder().decode(s.data(), s.size(), sink, famc_hls::Depths::standard, kHlsCap).cycles;
    c.stall = replay_stall;
    c.stall_seed = replay_stall_seed;
    c.level = level;
    c.external = external;
    c.memory = replay_memory;
    int status = 0;
    for (size_t k = 0; k < configs.size(); ++k) {
      c.config = configs[k];
      c.arch = archs[k];
      const Outcome o = check(*rtl, s, c);
      std::printf("%s (%zu bytes), %s %s%s: %s (%s), %" PRIu64 " cycles (budget %" PRIu64 "): %s\n", replay.c_str(),
                  s.size(), build.c_str(), c.config.c_str(), replay_options(c).c_str(), famc_hls::status_code_name(o.code),
                  famc_hls::error_message(o.error), o.cycles, o.budget,
                  o.failure.empty() ? "as the HLS model and the C model" : o.failure.c_str());
      if (!o.failure.empty()) status = 1;
    }
    return status;
  }

  if (corpus.empty()) corpus = {FAMC_SOURCE_DIR "/tests/codec/frozen", FAMC_SOURCE_DIR "/vectors"};
  for (const std::string& d : corpus) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw famc_tb::IoError("--corpus " + d + ": no such folder");
  }
  famc_tb::prepare_output_folder(out_dir, "--out folder");
  if (seconds == 0 && iterations == 0) seconds = 60;
  const auto t_load = Clock::now();
  const std::vector<Seed> seeds = load_seeds(corpus);
  if (seeds.empty()) throw famc_tb::UsageError("no *.famc below 200 KiB under the corpus folders");
  size_t seed_bytes = 0;
  for (const Seed& s : seeds) seed_bytes += s.bytes.size();
  std::printf("famc_rtl_fuzz: seed %" PRIu64 ", %zu seed streams (%zu bytes, loaded in %.1f s), configurations", seed,
              seeds.size(), seed_bytes, seconds_since(t_load));
  for (const std::string& c : configs) std::printf(" %s", c.c_str());
  std::printf("; budget:");
  if (seconds > 0) std::printf(" %.0f s", seconds);
  if (iterations > 0) std::printf(" %" PRIu64 " iterations", iterations);
  std::printf(" from iteration %" PRIu64 "; stall share %.2f\n", start, stall_share);
  std::printf("RTL build %s: %s (level %d)\n", rtl->name(), rtl->description(), level);
  if (external)
    std::printf("memory: random timing per case (latency 1, 2 .. 32 or 60 .. %u; jitter 0 .. %u; ready gaps 0.05 .. 0.5; "
                "1 .. 16 outstanding; a random base)\n", kMaxLatency, kMaxJitter);
  std::fflush(stdout);

  std::vector<ConfigStats> stats(configs.size());
  std::map<std::string, FailureKind> failures;
  uint64_t mutation_counts[kNumMutations] = {};
  std::map<std::string, uint64_t> messages;
  double t_c = 0, t_hls = 0;
  const auto t_start = Clock::now();
  auto t_progress = t_start;
  uint64_t done = 0;
  for (uint64_t it = start;; ++it) {
    if (iterations > 0 && done >= iterations) break;
    if (seconds > 0 && seconds_since(t_start) >= seconds) break;
    Rng rng(iteration_seed(seed, it));
    const size_t k = static_cast<size_t>(it % configs.size());
    Mutant m = make_mutant(rng, seeds);
    CaseOptions c;
    c.config = configs[k];
    c.arch = archs[k];
    c.intact_cycles = m.intact_cycles;
    c.level = level;
    c.external = external;
    if (stall_share > 0 && rng.chance(stall_share)) {
      c.stall = 0.1 + 0.1 * static_cast<double>(rng.below(5));
      c.stall_seed = rng.next();
    }
    if (external) {  // drawn after the mutant and the stalls: a seed's mutants are those of every build
      c.memory = draw_memory(rng, level);
      if (c.stall == 0) c.stall_seed = rng.next();
    }
    const Outcome o = check(*rtl, m.bytes, c);
    ++done;
    for (int kind : m.kinds) ++mutation_counts[kind];
    ConfigStats& st = stats[k];
    ++st.iterations;
    st.stalled += c.stall > 0;
    st.t_rtl += o.t_rtl;
    st.cycles += o.cycles;
    st.words += o.words;
    st.rejected_after_positions += o.code != 0 && o.pos_words > 0;
    st.beyond_hls += o.beyond_hls;
    if (external) {
      ++st.latency[c.memory.latency == 1 ? 0 : c.memory.latency <= 32 ? 1 : 2];
      st.jittered += c.memory.jitter > 0;
      st.gapped += c.memory.ready_gap > 0;
      st.one_outstanding += c.memory.outstanding == 1;
      st.read_bytes += o.memory.read.bytes;
      st.write_bytes += o.memory.write.bytes;
      st.bursts += o.memory.read.bursts + o.memory.write.bursts;
      st.max_budget_share = std::max(st.max_budget_share, static_cast<double>(o.cycles) / static_cast<double>(o.budget));
    }
    t_c += o.t_c;
    t_hls += o.t_hls;
    if (o.code == 0) {
      ++st.decoded;
      st.decoded_unchanged += m.unchanged;
    } else {
      ++st.rejected;
      ++messages[std::string(famc_hls::status_code_name(o.code)) + ": " + famc_hls::error_message(o.error)];
    }
    ++st.codes[famc_hls::status_code_name(o.code)];
    st.refusals += o.refusal;
    st.other_messages += !o.cmodel_message;
    if (o.cycles > st.max_cycles) {
      st.max_cycles = o.cycles;
      st.max_cycles_what = m.what;
    }
    if (!o.failure.empty()) {
      FailureKind& kind = failures[failure_kind(o.failure)];
      const std::string path = out_dir + "/rtl-fuzz-" + std::to_string(seed) + "-" + std::to_string(it) + ".famc";
      if (++kind.count <= kMaxMutantsPerKind)
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(m.bytes.data()), static_cast<std::streamsize>(m.bytes.size()));
      if (kind.count == 1) {  // a kind's first, in full
        kind.first_iteration = it;
        kind.config = c.config;
        std::printf("\nFAILURE at iteration %" PRIu64 " (seed %" PRIu64 "), configuration %s%s:\n  %s\n", it, seed,
                    c.config.c_str(), c.stall > 0 ? " with stalls" : "", o.failure.c_str());
        std::printf("  mutant: %s (%zu bytes)\n  written to %s\n", m.what.c_str(), m.bytes.size(), path.c_str());
        std::printf("  replay: %s --replay %s --build %s --configs %s%s", argv[0], path.c_str(), build.c_str(),
                    c.config.c_str(), replay_options(c).c_str());
        std::printf("\n      or: %s --build %s --seed %" PRIu64 " --start %" PRIu64 " --iterations 1 --configs %s --stall-share %g\n",
                    argv[0], build.c_str(), seed, it, c.config.c_str(), stall_share);
        std::printf("  (and famc_rtl_run --build %s --config %s %s; famc_hls_run %s)\n", build.c_str(), c.config.c_str(),
                    path.c_str(), path.c_str());
        std::fflush(stdout);
      }
      if (!keep_going) return 1;
    }
    if (progress > 0 && seconds_since(t_progress) >= progress) {
      t_progress = Clock::now();
      uint64_t decoded = 0;
      for (const ConfigStats& x : stats) decoded += x.decoded;
      std::printf("  %.0f s: %" PRIu64 " iterations, %" PRIu64 " decoded, %s\n", seconds_since(t_start), done, decoded,
                  failures_text(failures).c_str());
      std::fflush(stdout);
    }
  }

  const double wall = seconds_since(t_start);
  std::printf("\nfamc_rtl_fuzz: seed %" PRIu64 ", iterations %" PRIu64 " .. %" PRIu64 ": %" PRIu64
              " iterations in %.1f s (%.2f per second), %s\n",
              seed, start, start + done - (done > 0), done, wall, static_cast<double>(done) / std::max(wall, 1e-9),
              failures_text(failures).c_str());
  if (!failures.empty()) {
    std::printf("\n| failure (numbers left out) | iterations | the first (configuration) |\n|---|---:|---|\n");
    for (const auto& kv : failures)
      std::printf("| %s | %" PRIu64 " | %" PRIu64 " (%s) |\n", kv.first.c_str(), kv.second.count, kv.second.first_iteration,
                  kv.second.config.c_str());
  }
  std::printf("time: C model %.1f s, HLS model %.1f s, RTL %.1f s\n\n", t_c, t_hls,
              [&] {
                double t = 0;
                for (const ConfigStats& x : stats) t += x.t_rtl;
                return t;
              }());
  std::printf("| configuration | iterations | decoded | of which the seed unchanged | rejected | of which hardware refusals | rejected after position words | output words compared | with stalls | message not the C model's | max cycles | RTL cycles/s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (size_t k = 0; k < configs.size(); ++k) {
    const ConfigStats& s = stats[k];
    std::printf("| %s | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64
                " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %.0f |\n",
                configs[k].c_str(), s.iterations, s.decoded, s.decoded_unchanged, s.rejected, s.refusals, s.rejected_after_positions, s.words,
                s.stalled, s.other_messages,
                s.max_cycles, static_cast<double>(s.cycles) / std::max(s.t_rtl, 1e-9));
  }
  std::printf("\nstatus codes (the RTL's, equal to the HLS model's and the expected one%s):\n\n| configuration |",
              failures.empty() ? "" : " but in the failures above");
  std::map<std::string, bool> all_codes;
  for (const ConfigStats& s : stats)
    for (const auto& kv : s.codes) all_codes[kv.first] = true;
  for (const auto& kv : all_codes) std::printf(" %s |", kv.first.c_str());
  std::printf("\n|---|");
  for (size_t i = 0; i < all_codes.size(); ++i) std::printf("---:|");
  std::printf("\n");
  for (size_t k = 0; k < configs.size(); ++k) {
    std::printf("| %s |", configs[k].c_str());
    for (const auto& kv : all_codes) {
      const auto f = stats[k].codes.find(kv.first);
      std::printf(" %" PRIu64 " |", f == stats[k].codes.end() ? uint64_t{0} : f->second);
    }
    std::printf("\n");
  }
  if (level > 1) {
    std::printf("\nbeyond the HLS model's profile (V > %u or T > %u; the C model's status and output alone):",
                famc_hls::kMaxVertices, famc_hls::kMaxTriangles);
    for (size_t k = 0; k < configs.size(); ++k) std::printf(" %s %" PRIu64, configs[k].c_str(), stats[k].beyond_hls);
    std::printf("\n");
  }
  if (external) {
    std::printf("\nmemory timing (cases of each configuration; every case with one):\n\n"
                "| configuration | latency 1 | latency 2 .. 32 | latency 60 .. %u | with jitter | with ready gaps | one burst outstanding | bytes read | bytes written | bursts | largest share of the budget |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n", kMaxLatency);
    for (size_t k = 0; k < configs.size(); ++k) {
      const ConfigStats& x = stats[k];
      std::printf("| %s | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64 " | %" PRIu64
                  " | %" PRIu64 " | %" PRIu64 " | %.3f |\n",
                  configs[k].c_str(), x.latency[0], x.latency[1], x.latency[2], x.jittered, x.gapped, x.one_outstanding,
                  x.read_bytes, x.write_bytes, x.bursts, x.max_budget_share);
    }
  }
  std::printf("\nmutations applied (one to four per iteration):");
  for (int i = 0; i < kNumMutations; ++i) std::printf(" %s %" PRIu64 "%s", kMutationNames[i], mutation_counts[i], i + 1 < kNumMutations ? "," : "\n");
  std::vector<std::pair<uint64_t, std::string>> top;
  for (const auto& kv : messages) top.push_back({kv.second, kv.first});
  std::sort(top.rbegin(), top.rend());
  std::printf("\nthe most frequent errors (of %zu distinct messages):\n", top.size());
  for (size_t i = 0; i < top.size() && i < 12; ++i) std::printf("  %8" PRIu64 "  %s\n", top[i].first, top[i].second.c_str());
  for (size_t k = 0; k < configs.size(); ++k)
    std::printf("largest cycle count in %s: %" PRIu64 " (%s)\n", configs[k].c_str(), stats[k].max_cycles,
                stats[k].max_cycles_what.c_str());
  return failures.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return famc_tb::run("famc_rtl_fuzz", [&] { return run(argc, argv); });
}
