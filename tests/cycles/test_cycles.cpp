// famc cycles' estimator (cmodel/cycles/cycle_model.h) against the RTL decoder (rtl_sim/, Verilated;
// label cycles): the estimate is exact or it is wrong.
//
//  - every frozen stream, every conformance vector, the corner cases of tests/hls and the demo stream,
//    in each CI configuration
//    (standard, minimal, fast): the cycles, every process's busy cycles, the bins and the peak of
//    every FIFO equal the RTL's, field by field;
//  - 20 random configurations within the RTL build's hardware (seed printed) on a subset of them:
//    the same fields;
//  - nary and coder1 streams are refused (hw_entropy_coder), streams that do not decode have no
//    estimate, a stream above the hardware profile is estimated and its excess reported (the RTL
//    refuses it with hw_limit);
//  - the profile's worst-case bound per frame is not below any stream's segment cycles per frame;
//  - the estimate is the same, field by field, on 1 thread (the sequential decode) and on several
//    (the segment-parallel one), also for streams that do not decode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cycles/arch_config.h"
#include "cycles/cycle_model.h"
#include "enc/encoder.h"
#include "famc_rtl_decoder.h"
#include "hls_test_util.h"
#include "io/mesh_io.h"
#include "nlohmann/json.hpp"
#include "synthetic.h"
#include "test_seed.h"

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

famc_rtl::Report decode_rtl(const std::vector<uint8_t>& s, const ArchConfig& a) {
  Decoded out;
  famc_hls::Collector sink(out);
  famc_rtl::RunOptions opt;
  opt.arch = a;
  return rtl().decode(s.data(), s.size(), sink, opt);
}

// Empty when the estimate equals the RTL's counts, else every field that differs.
std::string difference(const Estimate& e, const famc_rtl::Report& r) {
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
  field("parse FIFO peak", e.parse.peak, static_cast<uint64_t>(r.fifo_parse.peak));
  field("levels FIFO peak", e.levels.peak, static_cast<uint64_t>(r.fifo_levels.peak));
  field("samples FIFO peak", e.samples.peak, static_cast<uint64_t>(r.fifo_samples.peak));
  field("out FIFO peak", e.out.peak, static_cast<uint64_t>(r.fifo_out.peak));
  field("assertion failures", 0, static_cast<uint64_t>(r.assertion_failures));
  return o.str();
}

void expect_exact(const Named& s, const ArchConfig& a, const std::string& what) {
  const Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a);
  ASSERT_TRUE(e.status.ok()) << s.name << ": " << e.status.message;
  EXPECT_EQ(difference(e, decode_rtl(s.bytes, a)), "") << s.name << " (" << what << ")";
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
    uint64_t cycles = 0, regular = 0, parser = 0;
    for (const famc::cycles::Phase& ph : e.phases) {
      cycles += ph.cycles;
      regular += ph.bins_regular;
      parser += ph.busy[0];
    }
    // the phases end at the end word's edge; the count is the edge after it
    EXPECT_EQ(cycles + 1, e.cycles) << s.name;
    EXPECT_EQ(regular, e.bins_regular) << s.name;
    EXPECT_EQ(parser, e.process[0].steps) << s.name;
  }
}
