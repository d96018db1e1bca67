// famc cycles' estimator (cmodel/cycles/cycle_model.h) against the RTL decoder (rtl_sim/, Verilated;
// label cycles): the estimate is exact or it is wrong.
//
//  - every frozen stream, every conformance vector, the corner cases of tests/hls and the demo stream,
//    in each CI configuration
//    (standard, minimal, fast): the cycles, every process's busy cycles, the parser's steps in each
//    of its states (spec/parser_states.def, named on a mismatch), the bins and the peak of every
//    FIFO equal the RTL's, field by field;
//  - 20 random configurations within the RTL build's hardware (seed printed) on a subset of them:
//    the same fields;
//  - nary and coder1 streams are refused (hw_entropy_coder), streams that do not decode have no
//    estimate, a stream above the hardware profile is estimated and its excess reported (the RTL
//    refuses it with hw_limit);
//  - the profile's worst-case bound per frame is not below any stream's segment cycles per frame;
//  - the estimate is the same, field by field, on 1 thread (the sequential decode) and on several
//    (the segment-parallel one), also for streams that do not decode;
//  - level 2 (slow tier; skipped without the shared sequences): a shared sequence tiled to more than
//    40 000 vertices takes famc cycles --level 2's counts on the RTL built for level 2 (the build
//    "level2") in each CI configuration and decodes as the C model (its md5 too), also under random
//    input gaps and output back-pressure, and the level-1 RTL refuses it (hw_num_vertices); one
//    tiled to more than 100 000 vertices the same in standard and fast;
//  - the level-2 decoder with its per-vertex state in the external memory (the build "level2_axi",
//    docs/memory.md): every stream decodes as the C model with the memory traffic famc cycles counts
//    (bursts, beats, bus bytes, strobed bytes, both directions), also under seeded random memory
//    timing (latency jitter, ready and response gaps, outstanding bursts); every error vector ends
//    with the C model's code; the tiled meshes above 40 000 and 100 000 vertices (slow tier) the same
//    in memory configurations from latency 1 to a DRAM-like 120 cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cycles/arch_config.h"
#include "cycles/cycle_model.h"
#include "cycles/memory_traffic.h"
#include "enc/encoder.h"
#include "famc_rtl_decoder.h"
#include "hls_test_util.h"
#include "io/mesh_io.h"
#include "nlohmann/json.hpp"
#include "spec/famc_spec_text.h"
#include "synthetic.h"
#include "test_seed.h"
#include "tiling.h"

using namespace famc_hls_test;
using famc::cycles::ArchConfig;
using famc::cycles::Estimate;

namespace {

famc_rtl::Decoder& rtl() {
  static const std::unique_ptr<famc_rtl::Decoder> d = famc_rtl::make_decoder("famc");
  return *d;
}

struct Named {
  std::string name;
  std::vector<uint8_t> bytes;
};

// The frozen streams, the conformance suite's valid vectors, the HLS tests' small animations that reach
// the corners of the syntax (no P frame, DCT lengths 1 and 64, ...) and the demo stream (the bundled
// excerpt at Q 8 with the encoder's defaults, as scripts/demo encodes it).
const std::vector<Named>& streams() {
  static const std::vector<Named> v = [] {
    std::vector<Named> r;
    for (const FrozenStream& f : frozen_streams()) r.push_back({f.name, f.bytes});
    for (const famc::test::NamedStream& s : famc::test::vector_streams()) r.push_back({s.name, s.bytes});
    for (const SyntheticCase& c : synthetic_cases()) r.push_back({c.name, encode(c)});
    if (!std::string(FAMC_EXCERPT_FRAMES).empty()) {
      famc::EncoderConfig cfg;
      cfg.quant_bits = 8;
      r.push_back({"demo", famc::encode_animation(famc::read_animation(FAMC_EXCERPT_FRAMES), cfg).stream});
    }
    return r;
  }();
  return v;
}

famc_rtl::Report decode_rtl(const std::vector<uint8_t>& s, const ArchConfig& a,
                            famc_rtl::Coverage* coverage = nullptr) {
  Decoded out;
  famc_hls::Collector sink(out);
  famc_rtl::RunOptions opt;
  opt.arch = a;
  opt.coverage = coverage;
  return rtl().decode(s.data(), s.size(), sink, opt);
}

// The RTL built for hardware level 2 (famc_dec_top's LEVEL; rtl_sim/CMakeLists.txt, FAMC_RTL_LEVEL2),
// or null when this build tree has none.
famc_rtl::Decoder* rtl_level2() {
  static const std::unique_ptr<famc_rtl::Decoder> d = famc_rtl::make_decoder("level2");
  return d.get();
}

// A decode of `s` by decoder `d` in `a` with its output and the parser's busy cycles by state.
struct RtlRun {
  Decoded out;
  famc_rtl::Report report;
  famc_rtl::Coverage coverage;
};
RtlRun run_rtl(famc_rtl::Decoder& d, const std::vector<uint8_t>& s, const ArchConfig& a, famc_rtl::RunOptions opt = {}) {
  RtlRun r;
  famc_hls::Collector sink(r.out);
  opt.arch = a;
  opt.coverage = &r.coverage;
  r.report = d.decode(s.data(), s.size(), sink, opt);
  r.out.code = static_cast<uint32_t>(r.report.status.code);
  r.out.error = static_cast<uint32_t>(r.report.status.error);
  return r;
}

// horse-gallop (8431 vertices) tiled `copies` times side by side, its first `frames` frames (one
// segment) at Q 8 with the encoder's defaults; empty without the shared sequence.
std::vector<uint8_t> tiled_gallop(uint32_t copies, uint32_t frames) {
  if (std::string(FAMC_GALLOP_FRAMES).empty()) return {};
  famc::EncoderConfig cfg;
  cfg.quant_bits = 8;
  return famc::encode_animation(famc::tiled(famc::read_animation(FAMC_GALLOP_FRAMES), copies, frames), cfg).stream;
}

// 5 copies, 5 frames: 42 155 vertices, 1 + 4 frames.
const std::vector<uint8_t>& gallop_x5() {
  static const std::vector<uint8_t> s = tiled_gallop(5, 5);
  return s;
}

// Empty when the estimate equals the RTL's counts, else every field that differs; with the run's
// coverage, also the parser's steps in each state (named).
std::string difference(const Estimate& e, const famc_rtl::Report& r, const famc_rtl::Coverage* per_state = nullptr) {
  std::ostringstream o;
  auto field = [&](const char* name, uint64_t est, uint64_t rtl_value) {
    if (est != rtl_value) o << " " << name << " " << est << " (RTL " << rtl_value << ")";
  };
  field("status", e.status.ok() ? 0 : 1, static_cast<unsigned>(r.status.code) == 0 ? 0 : 1);
  field("cycles", e.cycles, r.cycles);
  field("regular bins", e.bins_regular, r.parser.bins_regular);
  field("bypass bins", e.bins_bypass, r.parser.bins_bypass);
  field("terminating bins", e.bins_terminate, r.parser.bins_terminate);
  // the RTL's per-process probe counts the busy cycles (famc_rtl_decoder_impl.h)
  field("parser busy", e.process[0].busy, r.parser.steps);
  field("delta busy", e.process[1].busy, r.delta.steps);
  field("dequant_idct busy", e.process[2].busy, r.dequant_idct.steps);
  field("recon busy", e.process[3].busy, r.recon.steps);
  // the stalls as famc cycles' process table counts them (the RTL's probes: famc_rtl::Report::stalls),
  // in all and in each phase
  for (int p = 0; p < famc::cycles::kProcesses; ++p) {
    const std::string n = famc::cycles::process_name(static_cast<famc::cycles::Process>(p));
    field((n + " stall in").c_str(), e.process[p].stall_in, r.stalls[p].in);
    field((n + " stall out").c_str(), e.process[p].stall_out, r.stalls[p].out);
    for (size_t i = 0; i < std::min(e.phases.size(), r.phase_stalls.size()); ++i) {
      const std::string in_phase = " in phase " + e.phases[i].name;
      field((n + " stall in" + in_phase).c_str(), e.phases[i].stall_in[p], r.phase_stalls[i][p].in);
      field((n + " stall out" + in_phase).c_str(), e.phases[i].stall_out[p], r.phase_stalls[i][p].out);
    }
  }
  field("parse FIFO peak", e.parse.peak, static_cast<uint64_t>(r.fifo_parse.peak));
  field("levels FIFO peak", e.levels.peak, static_cast<uint64_t>(r.fifo_levels.peak));
  field("samples FIFO peak", e.samples.peak, static_cast<uint64_t>(r.fifo_samples.peak));
  field("out FIFO peak", e.out.peak, static_cast<uint64_t>(r.fifo_out.peak));
  field("assertion failures", 0, static_cast<uint64_t>(r.assertion_failures));
  if (per_state) {
    // The RTL counts the parser's busy cycles by the state register's value (famc_pkg::parser_state_e,
    // spec/parser_states.def), the estimate its steps by their state: equal when no word of the parser
    // was held (busy = steps). A held word's write is a busy cycle of the state the parser steps in
    // next, which the estimate does not place: then each state has at least the estimate's steps.
    const bool held = e.process[0].busy != e.process[0].steps;
    for (size_t st = 0; st < per_state->state_steps.size(); ++st) {
      const uint64_t est = st < e.state_steps.size() ? e.state_steps[st] : 0;
      const uint64_t rtl_value = per_state->state_steps[st];
      const std::string name = st < e.state_steps.size()
                                   ? famc::parser_state_name(static_cast<famc::ParserState>(st))
                                   : "state " + std::to_string(st) + " (none of parser_states.def)";
      if (held ? rtl_value < est : rtl_value != est)
        o << " parser steps in " << name << " " << est << " (RTL busy " << rtl_value << ")";
    }
  }
  return o.str();
}

// The level-2 RTL's counts equal famc cycles --level 2's and its output the C model's (and so its md5)
// in each configuration of `configs`; `name` for the messages.
void expect_level2_exact(const std::vector<uint8_t>& s, const std::string& name, const std::vector<std::string>& configs) {
  const Reference ref = decode_reference(s, false);
  ASSERT_TRUE(ref.status.ok()) << name << ": " << ref.status.message;
  ASSERT_GT(ref.out.V, famc::profile::level(1).max_vertices) << name;
  ASSERT_LE(ref.out.V, famc::profile::level(2).max_vertices) << name;
  for (const std::string& config : configs) {
    ArchConfig a;
    ASSERT_TRUE(famc::cycles::preset(config, a));
    const Estimate e = famc::cycles::estimate(s.data(), s.size(), a, 0, 2);
    ASSERT_TRUE(e.status.ok()) << e.status.message;
    EXPECT_TRUE(e.needs.above_profile.empty()) << e.needs.above_profile[0];
    EXPECT_EQ(e.needs.level, 2);
    const RtlRun r = run_rtl(*rtl_level2(), s, a);
    EXPECT_EQ(difference(e, r.report, &r.coverage), "") << name << " (" << config << ")";
    EXPECT_EQ(first_divergence(ref.out, r.out), "") << name << " (" << config << ")";
    EXPECT_EQ(r.out.position_md5(), ref.out.position_md5()) << name << " (" << config << ")";
    std::printf("%s (%u vertices, 1 + %u frames), %s: %llu cycles, output md5 %s\n", name.c_str(), ref.out.V,
                ref.out.F, config.c_str(), static_cast<unsigned long long>(r.report.cycles),
                r.out.position_md5().c_str());
  }
}

void expect_exact(const Named& s, const ArchConfig& a, const std::string& what) {
  const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a);
  ASSERT_TRUE(e.status.ok()) << s.name << ": " << e.status.message;
  famc_rtl::Coverage per_state;
  const famc_rtl::Report r = decode_rtl(s.bytes, a, &per_state);
  EXPECT_EQ(difference(e, r, &per_state), "") << s.name << " (" << what << ")";
}

// Empty when two estimates are the same in every field, else the fields that differ.
std::string estimate_difference(const Estimate& a, const Estimate& b) {
  std::ostringstream o;
  auto field = [&](const std::string& name, uint64_t x, uint64_t y) {
    if (x != y) o << " " << name << " " << x << " vs " << y;
  };
  field("status", static_cast<uint64_t>(a.status.error), static_cast<uint64_t>(b.status.error));
  field("cycles", a.cycles, b.cycles);
  field("regular bins", a.bins_regular, b.bins_regular);
  field("bypass bins", a.bins_bypass, b.bins_bypass);
  field("terminating bins", a.bins_terminate, b.bins_terminate);
  for (int p = 0; p < famc::cycles::kProcesses; ++p) {
    const std::string n = famc::cycles::process_name(static_cast<famc::cycles::Process>(p));
    field(n + " steps", a.process[p].steps, b.process[p].steps);
    field(n + " busy", a.process[p].busy, b.process[p].busy);
    field(n + " stall in", a.process[p].stall_in, b.process[p].stall_in);
    field(n + " stall out", a.process[p].stall_out, b.process[p].stall_out);
  }
  const famc::cycles::FifoStats* fa[] = {&a.parse, &a.levels, &a.samples, &a.out};
  const famc::cycles::FifoStats* fb[] = {&b.parse, &b.levels, &b.samples, &b.out};
  for (int f = 0; f < 4; ++f) {
    field("FIFO " + std::to_string(f) + " words", fa[f]->words, fb[f]->words);
    field("FIFO " + std::to_string(f) + " peak", fa[f]->peak, fb[f]->peak);
  }
  field("phases", a.phases.size(), b.phases.size());
  for (size_t i = 0; i < std::min(a.phases.size(), b.phases.size()); ++i) {
    const famc::cycles::Phase &x = a.phases[i], &y = b.phases[i];
    if (x.name != y.name) o << " phase " << i << " name " << x.name << " vs " << y.name;
    field(x.name + " frames", x.frames, y.frames);
    field(x.name + " regular bins", x.bins_regular, y.bins_regular);
    field(x.name + " bypass bins", x.bins_bypass, y.bins_bypass);
    field(x.name + " parser steps", x.parser_steps, y.parser_steps);
    field(x.name + " end", x.end, y.end);
    for (int p = 0; p < famc::cycles::kProcesses; ++p) field(x.name + " busy " + std::to_string(p), x.busy[p], y.busy[p]);
  }
  field("memory bits", a.needs.memory_bits, b.needs.memory_bits);
  field("max DCT length", a.needs.max_dct_length, b.needs.max_dct_length);
  field("max segment frames", a.needs.max_segment_frames, b.needs.max_segment_frames);
  field("weights", a.needs.weights, b.needs.weights);
  return o.str();
}

class CiConfig : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Ci, CiConfig, ::testing::Values("standard", "minimal", "fast"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

std::vector<uint8_t> synthetic_stream(int nx, int ny, int frames, famc::EntropyCoder coder) {
  famc::EncoderConfig cfg;
  cfg.clusters = 2;
  cfg.segment_frames = 4;
  cfg.quant_bits = 8;
  cfg.coder = coder;
  return famc::encode_animation(famc::test::synthetic_animation(nx, ny, frames), cfg).stream;
}

}  // namespace

TEST_P(CiConfig, EveryFrozenStreamVectorAndTheDemoTakeTheRtlsCycles) {
  ArchConfig a;
  ASSERT_TRUE(famc::cycles::preset(GetParam(), a));
  uint64_t cycles = 0;
  for (const Named& s : streams()) {
    expect_exact(s, a, GetParam());
    if (HasFatalFailure()) return;
    cycles += famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a).cycles;
  }
  std::printf("[ cycles   ] %-8s %zu streams: cycles, busy counts, bins and FIFO peaks equal the RTL's (%llu cycles "
              "in all)\n",
              GetParam().c_str(), streams().size(), static_cast<unsigned long long>(cycles));
}

TEST(Cycles, TwentyRandomConfigurationsTakeTheRtlsCycles) {
  const uint64_t seed = famc::test::test_seed();
  uint64_t state = seed;
  // a subset: every 6th stream (frozen streams, vectors), and the demo when it is there
  std::vector<const Named*> subset;
  for (size_t i = 0; i < streams().size(); ++i)
    if (i % 6 == 0 || streams()[i].name == "demo") subset.push_back(&streams()[i]);
  for (int c = 0; c < 20; ++c) {
    const ArchConfig a = famc::cycles::random_config(state, rtl().hardware());
    ASSERT_EQ(famc::cycles::check_within(a, rtl().hardware()), "");
    for (const Named* s : subset) {
      expect_exact(*s, a, famc::cycles::describe(a) + ", " + famc::test::seed_note(seed));
      if (HasFatalFailure()) return;
    }
    std::printf("[ cycles   ] %s: %zu streams as the RTL\n", famc::cycles::describe(a).c_str(), subset.size());
  }
}

TEST(Cycles, NaryAndCoder1StreamsAreRefused) {
  for (famc::EntropyCoder coder : {famc::EntropyCoder::nary, famc::EntropyCoder::coder1}) {
    const std::vector<uint8_t> s = synthetic_stream(5, 4, 6, coder);
    const Estimate e = famc::cycles::estimate(s.data(), s.size(), ArchConfig{});
    EXPECT_EQ(e.status.error, famc::ErrorId::hw_entropy_coder) << static_cast<int>(coder);
    EXPECT_EQ(e.cycles, 0u);
  }
}

TEST(Cycles, AStreamThatDoesNotDecodeHasNoEstimate) {
  const std::vector<uint8_t> s = synthetic_stream(5, 4, 6, famc::EntropyCoder::coder3);
  size_t refused = 0;
  for (size_t len = 0; len < s.size(); len += 7) {
    const Estimate e = famc::cycles::estimate(s.data(), len, ArchConfig{});
    EXPECT_FALSE(e.status.ok()) << "prefix of " << len << " bytes";
    refused += !e.status.ok();
  }
  EXPECT_GT(refused, 0u);
}

TEST(Cycles, AStreamAboveTheHardwareProfileIsEstimatedAndItsExcessReported) {
  // 131 x 126 = 16 506 vertices: above the profile's 16 384, which the RTL refuses
  const std::vector<uint8_t> s = synthetic_stream(131, 126, 5, famc::EntropyCoder::coder3);
  const Estimate e = famc::cycles::estimate(s.data(), s.size(), ArchConfig{});
  ASSERT_TRUE(e.status.ok()) << e.status.message;
  EXPECT_EQ(e.vertices, 131u * 126u);
  EXPECT_GT(e.cycles, 0u);
  ASSERT_FALSE(e.needs.above_profile.empty());
  EXPECT_NE(e.needs.above_profile[0].find("num_vertices 16506"), std::string::npos) << e.needs.above_profile[0];
  EXPECT_EQ(static_cast<unsigned>(decode_rtl(s, ArchConfig{}).status.error),
            static_cast<unsigned>(famc::ErrorId::hw_num_vertices));

  // The level it needs: above level 1's vertices, within level 2's (spec/profile.def). Estimated for a
  // level-2 decoder, nothing is above its limits and the cycles are the same (the level sizes memories
  // and counters, not steps); its worst case is that of level 2's largest stream.
  namespace profile = famc::profile;
  ASSERT_GT(e.vertices, profile::level(1).max_vertices);
  ASSERT_LE(e.vertices, profile::level(2).max_vertices);
  EXPECT_EQ(e.level, profile::decoder_level::rtl);
  EXPECT_EQ(e.needs.level, 2);
  const Estimate e2 = famc::cycles::estimate(s.data(), s.size(), ArchConfig{}, 0, 2);
  ASSERT_TRUE(e2.status.ok()) << e2.status.message;
  EXPECT_EQ(e2.level, 2);
  EXPECT_TRUE(e2.needs.above_profile.empty()) << e2.needs.above_profile[0];
  EXPECT_EQ(e2.needs.level, 2);
  EXPECT_EQ(estimate_difference(e, e2), "");
  EXPECT_EQ(e2.worst_case_frame_cycles, famc::cycles::worst_case_frame_cycles(ArchConfig{}, 2));
  EXPECT_GT(e2.worst_case_frame_cycles, e.worst_case_frame_cycles);
}

TEST(Cycles, EveryStreamOfTheSuiteNeedsLevelOne) {
  for (const Named& s : streams()) {
    const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), ArchConfig{});
    ASSERT_TRUE(e.status.ok()) << s.name;
    ASSERT_LE(e.vertices, famc::profile::level(1).max_vertices) << s.name;
    EXPECT_EQ(e.needs.level, 1) << s.name;
    EXPECT_TRUE(e.needs.above_profile.empty()) << s.name << ": " << e.needs.above_profile[0];
  }
}

TEST(Cycles, NoStreamsSegmentTakesMoreCyclesPerFrameThanTheProfilesWorstCase) {
  for (const std::string& name : famc::cycles::preset_names()) {
    ArchConfig a;
    ASSERT_TRUE(famc::cycles::preset(name, a));
    const uint64_t bound = famc::cycles::worst_case_frame_cycles(a);
    for (const Named& s : streams()) {
      const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a);
      ASSERT_TRUE(e.status.ok()) << s.name;
      EXPECT_EQ(e.worst_case_frame_cycles, bound);
      for (const famc::cycles::Phase& ph : e.phases) {
        if (ph.frames == 0) continue;
        EXPECT_LE(ph.cycles, bound * ph.frames) << s.name << " " << ph.name << " (" << name << ")";
      }
    }
  }
}

TEST(Cycles, TheEstimateIsTheSameOnAnyNumberOfThreads) {
  ArchConfig a;
  ASSERT_TRUE(famc::cycles::preset("fast", a));
  for (const Named& s : streams()) {
    const Estimate one = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a, 1);
    ASSERT_TRUE(one.status.ok()) << s.name;
    for (unsigned threads : {2u, 5u})
      EXPECT_EQ(estimate_difference(one, famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a, threads)), "")
          << s.name << " on " << threads << " threads";
  }
  // streams that stop decoding in a segment (the parallel decode abandons the segments after it)
  const std::vector<uint8_t> s = synthetic_stream(5, 4, 13, famc::EntropyCoder::coder3);
  for (size_t len = 0; len < s.size(); len += 5) {
    const Estimate one = famc::cycles::estimate(s.data(), len, a, 1);
    EXPECT_EQ(estimate_difference(one, famc::cycles::estimate(s.data(), len, a, 3)), "") << "prefix of " << len;
  }
}

TEST(Cycles, ThePhasesAddUpToTheStream) {
  ArchConfig a;
  ASSERT_TRUE(famc::cycles::preset("fast", a));
  for (const Named& s : streams()) {
    const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a);
    uint64_t cycles = 0, regular = 0, parser = 0, by_state = 0;
    for (const famc::cycles::Phase& ph : e.phases) {
      cycles += ph.cycles;
      regular += ph.bins_regular;
      parser += ph.busy[0];
    }
    for (const uint64_t n : e.state_steps) by_state += n;
    // the phases end at the end word's edge; the count is the edge after it
    EXPECT_EQ(cycles + 1, e.cycles) << s.name;
    EXPECT_EQ(regular, e.bins_regular) << s.name;
    EXPECT_EQ(parser, e.process[0].steps) << s.name;
    EXPECT_EQ(by_state, e.process[0].steps) << s.name;
  }
}

TEST(CyclesLevel2, ATiledMeshAboveLevelOneTakesTheEstimatesCyclesAndDecodesAsTheCModel) {
  const std::vector<uint8_t>& s = gallop_x5();
  if (s.empty()) GTEST_SKIP() << "the shared sequence horse-gallop is absent (FAMC_SHARED_DATA)";
  if (!rtl_level2()) GTEST_SKIP() << "no level-2 RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  expect_level2_exact(s, "horse-gallop x 5", {"standard", "minimal", "fast"});
  // the level-1 RTL refuses it after the header, as the estimate for level 1 says
  const Estimate e1 = famc::cycles::estimate(s.data(), s.size(), ArchConfig{});
  ASSERT_TRUE(e1.status.ok());
  EXPECT_FALSE(e1.needs.above_profile.empty());
  EXPECT_EQ(static_cast<unsigned>(decode_rtl(s, ArchConfig{}).status.error),
            static_cast<unsigned>(famc::ErrorId::hw_num_vertices));
}

// Above 100 000 vertices: horse-gallop tiled 12 times (101 172 vertices), 1 + 2 frames.
TEST(CyclesLevel2, AMeshOfMoreThan100000VerticesTakesTheEstimatesCyclesAndDecodesAsTheCModel) {
  if (std::string(FAMC_GALLOP_FRAMES).empty()) GTEST_SKIP() << "the shared sequence horse-gallop is absent (FAMC_SHARED_DATA)";
  if (!rtl_level2()) GTEST_SKIP() << "no level-2 RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  expect_level2_exact(tiled_gallop(12, 3), "horse-gallop x 12", {"standard", "fast"});
}

TEST(CyclesLevel2, RandomGapsAndBackPressureChangeNoOutput) {
  const std::vector<uint8_t>& s = gallop_x5();
  if (s.empty()) GTEST_SKIP() << "the shared sequence horse-gallop is absent (FAMC_SHARED_DATA)";
  if (!rtl_level2()) GTEST_SKIP() << "no level-2 RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  const RtlRun plain = run_rtl(*rtl_level2(), s, ArchConfig{});
  ASSERT_TRUE(plain.report.ok());
  const uint64_t base = famc::test::test_seed();
  for (uint64_t k = 0; k < 3; ++k) {
    famc_rtl::RunOptions opt;
    opt.seed = base + k;
    opt.stall = 0.1 + 0.2 * static_cast<double>(k);
    const RtlRun r = run_rtl(*rtl_level2(), s, ArchConfig{}, opt);
    EXPECT_EQ(r.report.assertion_failures, 0) << famc::test::seed_note(opt.seed);
    EXPECT_EQ(first_divergence(plain.out, r.out), "") << "stall " << opt.stall << " " << famc::test::seed_note(opt.seed);
  }
}

// ---- the level-2 decoder with its vertex state in the external memory (docs/memory.md) ----------

namespace {

// The builds level2_axi (64-bit port) and level2_axi128 (rtl_sim/CMakeLists.txt, with FAMC_RTL_LEVEL2),
// or null when this tree has none.
famc_rtl::Decoder* rtl_level2_axi(int width = 64) {
  static const std::unique_ptr<famc_rtl::Decoder> narrow = famc_rtl::make_decoder("level2_axi");
  static const std::unique_ptr<famc_rtl::Decoder> wide = famc_rtl::make_decoder("level2_axi128");
  return width == 128 ? wide.get() : narrow.get();
}

// Empty when the memory model saw the traffic famc cycles --level 2 counts for stream `s` (the whole
// stream: both directions' bursts, beats and bus bytes, and the bytes written under strobes), else
// every figure that differs.
std::string traffic_difference(const std::vector<uint8_t>& s, const famc_rtl::MemoryReport& m) {
  const Estimate e = famc::cycles::estimate(s.data(), s.size(), ArchConfig{}, 0, 2);
  if (!e.status.ok()) return std::string("no estimate: ") + e.status.message;
  const famc::cycles::MemoryTraffic t =
      famc::cycles::memory_traffic(famc::cycles::memory_stream(s.data(), s.size(), e), m.data_w);
  std::ostringstream o;
  auto field = [&](const char* name, uint64_t estimate, uint64_t rtl) {
    if (estimate != rtl) o << " " << name << " " << rtl << " (famc cycles: " << estimate << ")";
  };
  field("read bursts", t.read.bursts, m.total.read.bursts);
  field("read beats", t.read.beats, m.total.read.beats);
  field("read bus bytes", t.read.bus_bytes, m.total.read.bytes);
  field("write bursts", t.write.bursts, m.total.write.bursts);
  field("write beats", t.write.beats, m.total.write.beats);
  field("write bus bytes", t.write.bus_bytes, m.total.write.bytes);
  field("strobed bytes", t.write.bytes, m.total.written_bytes);
  return o.str();
}

// A decode by level2_axi: the C model's output and the estimate's traffic, no assertion or memory
// failure; returns the run.
RtlRun expect_axi_decode(const std::vector<uint8_t>& s, const std::string& what, const famc_rtl::RunOptions& opt,
                         const Reference& ref, int width = 64) {
  RtlRun r = run_rtl(*rtl_level2_axi(width), s, ArchConfig{}, opt);
  EXPECT_EQ(r.report.memory.data_w, width) << what;
  EXPECT_TRUE(r.report.memory.port) << what;
  EXPECT_EQ(r.report.assertion_failures, 0) << what;
  EXPECT_EQ(r.report.memory.failures, 0u) << what << ": " << (r.report.memory.messages.empty() ? "" : r.report.memory.messages[0]);
  EXPECT_FALSE(r.report.deadlock || r.report.watchdog) << what;
  EXPECT_EQ(first_divergence(ref.out, r.out), "") << what;
  if (ref.status.ok()) {
    EXPECT_EQ(traffic_difference(s, r.report.memory), "") << what;
  }
  return r;
}

famc_rtl::RunOptions memory_options(uint32_t latency, uint32_t outstanding) {
  famc_rtl::RunOptions opt;
  opt.memory.latency = latency;
  opt.memory.outstanding = outstanding;
  return opt;
}

}  // namespace

TEST(CyclesMemory, EveryStreamDecodesThroughTheExternalMemoryWithTheEstimatesTraffic) {
  if (!rtl_level2_axi()) GTEST_SKIP() << "no level2_axi RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  for (const int width : {64, 128}) {
    if (!rtl_level2_axi(width)) continue;
    uint64_t onchip = 0, external = 0, bytes = 0;
    for (const Named& s : streams()) {
      const Reference ref = decode_reference(s.bytes, false);
      ASSERT_TRUE(ref.status.ok()) << s.name;
      const RtlRun r = expect_axi_decode(s.bytes, s.name + " (" + std::to_string(width) + " bits)",
                                         memory_options(20, 8), ref, width);
      const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), ArchConfig{}, 0, 2);
      onchip += e.cycles;
      external += r.report.cycles;
      bytes += r.report.memory.total.read.bytes + r.report.memory.total.write.bytes;
      // the memory adds stalls, never removes a step
      EXPECT_GE(r.report.cycles, e.cycles) << s.name;
    }
    std::printf("[ result   ] %zu streams through the external memory (%d bits, latency 20): the C model's output and "
                "famc cycles' traffic (%llu bus bytes); %llu cycles against %llu with the vertex state on chip "
                "(%.3fx)\n",
                streams().size(), width, static_cast<unsigned long long>(bytes),
                static_cast<unsigned long long>(external), static_cast<unsigned long long>(onchip),
                static_cast<double>(external) / static_cast<double>(onchip));
  }
}

TEST(CyclesMemory, RandomMemoryTimingChangesNeitherTheOutputNorTheTraffic) {
  if (!rtl_level2_axi()) GTEST_SKIP() << "no level2_axi RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  const uint64_t base = famc::test::test_seed();
  std::mt19937_64 rng(base);
  const std::vector<FrozenStream> frozen = frozen_streams();
  for (uint64_t k = 0; k < 20; ++k) {
    const FrozenStream& f = frozen[k % frozen.size()];
    const Reference ref = decode_reference(f.bytes, false);
    famc_rtl::RunOptions opt;
    opt.seed = base + k;
    opt.memory.latency = 1 + static_cast<uint32_t>(rng() % 150);
    opt.memory.jitter = static_cast<uint32_t>(rng() % 64);
    opt.memory.ready_gap = 0.05 * static_cast<double>(1 + rng() % 10);
    opt.memory.outstanding = 1 + static_cast<uint32_t>(rng() % 16);
    opt.stall = 0.1 * static_cast<double>(rng() % 4);
    const int width = k % 2 == 1 && rtl_level2_axi(128) ? 128 : 64;
    std::ostringstream what;
    what << f.name << ", " << width << " bits, latency " << opt.memory.latency << " + 0.." << opt.memory.jitter << ", gap "
         << opt.memory.ready_gap << ", outstanding " << opt.memory.outstanding << ", stall " << opt.stall << " ("
         << famc::test::seed_note(opt.seed) << ")";
    expect_axi_decode(f.bytes, what.str(), opt, ref, width);
  }
}

TEST(CyclesMemory, EveryErrorVectorEndsWithTheCModelsCode) {
  if (!rtl_level2_axi()) GTEST_SKIP() << "no level2_axi RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  size_t n = 0, refused = 0;
  for (const famc::test::NamedStream& v : famc::test::error_vector_streams()) {
    const Reference ref = decode_reference(v.bytes, false);
    famc_rtl::RunOptions opt = memory_options(30, 4);
    opt.max_cycles = 200'000'000;
    const RtlRun r = run_rtl(*rtl_level2_axi(), v.bytes, ArchConfig{}, opt);
    EXPECT_EQ(r.report.assertion_failures, 0) << v.name;
    EXPECT_EQ(r.report.memory.failures, 0u) << v.name;
    EXPECT_FALSE(r.report.deadlock || r.report.watchdog) << v.name;
    // level 2 has the v1 profile's limits: the C model's code and error, but for the entropy coders
    // no hardware decodes (nary, coder1: unsupported_version)
    const uint32_t unsupported = famc_hls::to_word(famc::StatusCode::unsupported_version);
    if (expected_code(v.bytes, ref) == unsupported) {
      EXPECT_EQ(r.out.code, unsupported) << v.name;
      ++refused;
    } else {
      EXPECT_EQ(r.out.code, ref.out.code) << v.name;
      EXPECT_EQ(r.out.error, static_cast<uint32_t>(ref.status.error)) << v.name;
    }
    ++n;
  }
  std::printf("[ result   ] %zu error vectors through the external memory: the C model's code and error (%zu in an "
              "entropy coder no hardware decodes: unsupported_version)\n",
              n, refused);
}

// Slow tier: the tiled meshes, at latency 1, a DRAM-like 120 cycles (64 and 128 bits), one outstanding burst
// and random timing.
TEST(CyclesLevel2Axi, ATiledMeshDecodesAsTheCModelInEveryMemoryConfiguration) {
  const std::vector<uint8_t>& s = gallop_x5();
  if (s.empty()) GTEST_SKIP() << "the shared sequence horse-gallop is absent (FAMC_SHARED_DATA)";
  if (!rtl_level2_axi()) GTEST_SKIP() << "no level2_axi RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  const Reference ref = decode_reference(s, false);
  ASSERT_TRUE(ref.status.ok());
  const Estimate e = famc::cycles::estimate(s.data(), s.size(), ArchConfig{}, 0, 2);
  struct Memory {
    uint32_t latency, outstanding;
    int width;
  };
  for (const Memory& m : std::vector<Memory>{{1, 16, 64}, {120, 16, 64}, {40, 1, 64}, {120, 16, 128}}) {
    if (!rtl_level2_axi(m.width)) continue;
    const std::string what = "horse-gallop x 5, " + std::to_string(m.width) + " bits, latency " +
                             std::to_string(m.latency) + ", " + std::to_string(m.outstanding) + " outstanding";
    const RtlRun r = expect_axi_decode(s, what, memory_options(m.latency, m.outstanding), ref, m.width);
    EXPECT_EQ(r.out.position_md5(), ref.out.position_md5()) << what;
    std::printf("%s: %llu cycles (%.3fx the on-chip %llu), %llu bytes read, %llu written, output md5 %s\n", what.c_str(),
                static_cast<unsigned long long>(r.report.cycles),
                static_cast<double>(r.report.cycles) / static_cast<double>(e.cycles),
                static_cast<unsigned long long>(e.cycles),
                static_cast<unsigned long long>(r.report.memory.total.read.bytes),
                static_cast<unsigned long long>(r.report.memory.total.write.bytes), r.out.position_md5().c_str());
  }
  // random memory timing (CyclesMemory runs 20 seeds on the frozen streams)
  famc_rtl::RunOptions opt = memory_options(100, 8);
  opt.seed = famc::test::test_seed();
  opt.memory.jitter = 100;
  opt.memory.ready_gap = 0.3;
  opt.stall = 0.2;
  expect_axi_decode(s, "horse-gallop x 5, random memory timing (" + famc::test::seed_note(opt.seed) + ")", opt, ref);
}

TEST(CyclesLevel2Axi, AMeshOfMoreThan100000VerticesDecodesAsTheCModel) {
  if (std::string(FAMC_GALLOP_FRAMES).empty()) GTEST_SKIP() << "the shared sequence horse-gallop is absent (FAMC_SHARED_DATA)";
  if (!rtl_level2_axi()) GTEST_SKIP() << "no level2_axi RTL build (-DFAMC_RTL_LEVEL2=ON builds it; scripts/test does)";
  const std::vector<uint8_t> s = tiled_gallop(12, 3);
  const Reference ref = decode_reference(s, false);
  ASSERT_TRUE(ref.status.ok());
  const RtlRun r = expect_axi_decode(s, "horse-gallop x 12, latency 100", memory_options(100, 8), ref);
  EXPECT_EQ(r.out.position_md5(), ref.out.position_md5());
  std::printf("horse-gallop x 12 (%u vertices, 1 + %u frames), latency 100: %llu cycles, %llu bytes read, %llu written, "
              "output md5 %s\n",
              ref.out.V, ref.out.F, static_cast<unsigned long long>(r.report.cycles),
              static_cast<unsigned long long>(r.report.memory.total.read.bytes),
              static_cast<unsigned long long>(r.report.memory.total.write.bytes), r.out.position_md5().c_str());
}
