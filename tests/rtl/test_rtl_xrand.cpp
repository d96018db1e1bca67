// The RTL decoder with every X random (build "xrand": verilated with --x-assign unique --x-initial
// unique; docs/robustness.md, "X-randomised RTL") against the same decoder started from zeros (build
// "famc"): every conformance vector, error vector and frozen stream, each from a freshly built model
// under 20 seeds, must end with the same status, the same output and the same counters (cycles, bins,
// busy counts, FIFO peaks), with no assertion failing. A register read before it is written, a
// missing reset or an X that reaches the datapath changes one of them. Label rtl_slow.
#include <gtest/gtest.h>

#include <verilated.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Vxrand_probe.h"
#include "famc_rtl_decoder.h"
#include "hls_test_util.h"
#include "test_corpus.h"
#include "test_seed.h"

using famc_hls_test::Decoded;
using famc_hls_test::first_divergence;

namespace {

constexpr int kSeeds = 20;

struct Run {
  Decoded out;
  famc_rtl::Report report;
};

Run decode(famc_rtl::Decoder& d, const std::vector<uint8_t>& s, uint64_t max_cycles) {
  Run r;
  famc_hls::Collector sink(r.out);
  famc_rtl::RunOptions opt;
  EXPECT_TRUE(famc::cycles::preset("standard", opt.arch));
  opt.max_cycles = max_cycles;
  r.report = d.decode(s.data(), s.size(), sink, opt);
  r.out.code = static_cast<uint32_t>(r.report.status.code);
  r.out.error = static_cast<uint32_t>(r.report.status.error);
  r.out.process = static_cast<uint32_t>(r.report.status.process);
  return r;
}

// Every counter of two RTL reports that differs, by name.
std::string report_difference(const famc_rtl::Report& a, const famc_rtl::Report& b) {
  std::ostringstream o;
  auto field = [&](const char* name, uint64_t x, uint64_t y) {
    if (x != y) o << " " << name << " " << y << " (from zeros " << x << ")";
  };
  field("cycles", a.cycles, b.cycles);
  field("watchdog", a.watchdog, b.watchdog);
  field("deadlock", a.deadlock, b.deadlock);
  field("assertion failures", static_cast<uint64_t>(a.assertion_failures), static_cast<uint64_t>(b.assertion_failures));
  field("regular bins", a.parser.bins_regular, b.parser.bins_regular);
  field("bypass bins", a.parser.bins_bypass, b.parser.bins_bypass);
  field("terminating bins", a.parser.bins_terminate, b.parser.bins_terminate);
  field("section bytes", a.parser.bytes, b.parser.bytes);
  field("parser steps", a.parser.steps, b.parser.steps);
  field("delta steps", a.delta.steps, b.delta.steps);
  field("dequant_idct steps", a.dequant_idct.steps, b.dequant_idct.steps);
  field("recon steps", a.recon.steps, b.recon.steps);
  field("levels", a.delta.levels, b.delta.levels);
  field("IDCT MACs", a.dequant_idct.idct_macs, b.dequant_idct.idct_macs);
  field("recon MACs", a.recon.macs, b.recon.macs);
  field("parse FIFO peak", a.fifo_parse.peak, b.fifo_parse.peak);
  field("levels FIFO peak", a.fifo_levels.peak, b.fifo_levels.peak);
  field("samples FIFO peak", a.fifo_samples.peak, b.fifo_samples.peak);
  field("out FIFO peak", a.fifo_out.peak, b.fifo_out.peak);
  return o.str();
}

void expect_seed_independent(const std::vector<famc::test::NamedStream>& streams, const char* what) {
  const uint64_t base_seed = famc::test::test_seed();
  const std::unique_ptr<famc_rtl::Decoder> zeros = famc_rtl::make_decoder("famc");
  const std::unique_ptr<famc_rtl::Decoder> xrand = famc_rtl::make_decoder("xrand");
  ASSERT_TRUE(zeros && xrand) << "the xrand build needs -DFAMC_RTL_XRAND=ON";
  size_t runs = 0;
  for (const famc::test::NamedStream& s : streams) {
    const Run plain = decode(*zeros, s.bytes, 0);
    ASSERT_FALSE(plain.report.watchdog || plain.report.deadlock) << s.name;
    for (int i = 0; i < kSeeds; ++i) {
      const uint64_t seed = base_seed + static_cast<uint64_t>(i);
      xrand->randomise_initial_state(static_cast<uint32_t>(seed));
      const Run r = decode(*xrand, s.bytes, 4 * plain.report.cycles + 1000);
      EXPECT_EQ(report_difference(plain.report, r.report), "") << s.name << " x seed " << seed;
      EXPECT_EQ(first_divergence(plain.out, r.out), "") << s.name << " x seed " << seed;
      ++runs;
    }
  }
  std::printf("[ result   ] %s: %zu streams x %d seeds (%llu + 0 .. %d) = %zu X-randomised runs, each as from zeros\n",
              what, streams.size(), kSeeds, static_cast<unsigned long long>(base_seed), kSeeds - 1, runs);
}

}  // namespace

// The control: with the xrand build's flags a never-reset register starts from the seed's value, so
// the comparisons below compare decoders that really start from different states.
TEST(RtlXrand, AnUnresetRegisterStartsFromTheSeed) {
  auto initial_value = [](int reset_mode, int seed) {
    VerilatedContext ctx;
    ctx.randReset(reset_mode);
    ctx.randSeed(seed);
    Vxrand_probe probe(&ctx);
    probe.clk_i = 0;
    probe.eval();
    const uint64_t v = probe.value_o;
    probe.final();
    return v;
  };
  EXPECT_EQ(initial_value(0, 1), 0u);  // randReset 0: zeros
  const uint64_t a = initial_value(2, 1), b = initial_value(2, 2);
  EXPECT_NE(a, b) << "two seeds gave the same initial value " << a;
  EXPECT_EQ(initial_value(2, 1), a) << "a seed must give the same state again";
}

TEST(RtlXrand, EveryVectorDecodesAsFromZerosUnderTwentySeeds) {
  expect_seed_independent(famc::test::vector_streams(), "vectors");
}

TEST(RtlXrand, EveryErrorVectorEndsAsFromZerosUnderTwentySeeds) {
  expect_seed_independent(famc::test::error_vector_streams(), "error vectors");
}

TEST(RtlXrand, EveryFrozenStreamDecodesAsFromZerosUnderTwentySeeds) {
  expect_seed_independent(famc::test::frozen_streams(), "frozen streams");
}
