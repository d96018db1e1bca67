// The RTL decoder with the testbench's memory model on its m_axi_* port (rtl_sim/tb/famc_axi_mem.h,
// docs/memory.md): with the vertices on chip the port stays idle whatever the memory's timing and the
// cycles do not move; with them in the external memory every memory timing (latency, jitter, ready gaps,
// outstanding bursts, base) decodes to the same output with the same traffic and no protocol failure;
// and famc_rtl_run's --mem-* options, checked before the first cycle, reach the JSON report.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "famc_rtl_decoder.h"
#include "hls_test_util.h"
#include "nlohmann/json.hpp"
#include "test_seed.h"

using namespace famc_hls_test;

namespace {

struct MemRun {
  famc_rtl::Report report;
  famc_hls::Decoded out;
};

MemRun decode(famc_rtl::Decoder& dec, const std::vector<uint8_t>& s, const famc_rtl::RunOptions& opt) {
  MemRun r;
  famc_hls::Collector sink(r.out);
  r.report = dec.decode(s.data(), s.size(), sink, opt);
  return r;
}

std::string memory_failures(const famc_rtl::MemoryReport& m) {
  std::string s;
  for (const std::string& x : m.messages) s += "  " + x + "\n";
  return s;
}

// The memory timings of a run: deterministic (latency 1 and DRAM-like), then random ones from `seed`.
std::vector<famc_rtl::RunOptions> memory_timings(uint64_t seed, int random_ones) {
  std::vector<famc_rtl::RunOptions> v(2);
  v[0].memory.latency = 1;
  v[1].memory.latency = 120;
  v[1].memory.base = 0x10000000;
  famc_rtl::Random pick(seed);
  for (int i = 0; i < random_ones; ++i) {
    famc_rtl::RunOptions o;
    o.seed = pick.next();
    o.memory.latency = static_cast<uint32_t>(1 + pick.upto(150));
    o.memory.jitter = static_cast<uint32_t>(pick.upto(60));
    o.memory.ready_gap = static_cast<double>(pick.upto(50)) / 100;
    o.memory.outstanding = static_cast<uint32_t>(1 + pick.upto(7));
    o.memory.base = static_cast<uint32_t>(pick.upto(16)) << 12;
    v.push_back(o);
  }
  return v;
}

std::string describe(const famc_rtl::RunOptions& o) {
  return "latency " + std::to_string(o.memory.latency) + ", jitter " + std::to_string(o.memory.jitter) +
         ", ready gaps " + std::to_string(o.memory.ready_gap) + ", outstanding " + std::to_string(o.memory.outstanding) +
         ", base " + std::to_string(o.memory.base) + ", seed " + std::to_string(o.seed);
}

TEST(RtlMemory, AtLevelOneThePortStaysIdleAndTheCyclesDoNotMove) {
  const std::unique_ptr<famc_rtl::Decoder> dec = famc_rtl::make_decoder("famc");
  ASSERT_TRUE(dec);
  ASSERT_TRUE(dec->vertices_on_chip());
  const std::vector<uint8_t> s = robustness_stream();
  const uint64_t seed = famc::test::test_seed();
  uint64_t cycles = 0;
  for (const famc_rtl::RunOptions& o : memory_timings(seed, 3)) {
    SCOPED_TRACE(describe(o) + " " + famc::test::seed_note(seed));
    const MemRun r = decode(*dec, s, o);
    ASSERT_TRUE(r.report.ok()) << memory_failures(r.report.memory);
    ASSERT_TRUE(r.report.memory.port);
    EXPECT_EQ(r.report.memory.total.read.bursts + r.report.memory.total.write.bursts, 0u);
    EXPECT_EQ(r.report.memory.failures, 0u) << memory_failures(r.report.memory);
    if (cycles == 0) cycles = r.report.cycles;
    EXPECT_EQ(r.report.cycles, cycles);
  }
}

TEST(RtlMemory, EveryMemoryTimingDecodesTheSameOutputWithTheSameTraffic) {
  std::string build;
  for (const std::string& b : famc_rtl::build_names())
    if (build.empty() && !famc_rtl::make_decoder(b)->vertices_on_chip()) build = b;
  if (build.empty()) GTEST_SKIP() << "no build with external vertex memory (-DFAMC_RTL_LEVEL2=ON: level2_axi)";
  const std::unique_ptr<famc_rtl::Decoder> dec = famc_rtl::make_decoder(build);
  const std::vector<uint8_t> s = robustness_stream();  // K = 3: the parser's passes and recon's
  const uint64_t seed = famc::test::test_seed();
  famc_rtl::MemoryReport first;
  std::string md5;
  for (const famc_rtl::RunOptions& o : memory_timings(seed, 4)) {
    SCOPED_TRACE(build + ": " + describe(o) + " " + famc::test::seed_note(seed));
    const MemRun r = decode(*dec, s, o);
    const famc_rtl::MemoryReport& m = r.report.memory;
    ASSERT_TRUE(r.report.ok()) << memory_failures(m);
    EXPECT_GT(m.total.read.bursts, 0u);
    EXPECT_GT(m.total.write.bursts, 0u);
    EXPECT_LE(m.peak_reads, o.memory.outstanding);
    EXPECT_LE(m.peak_writes, o.memory.outstanding);
    if (md5.empty()) {
      md5 = r.out.position_md5();
      first = m;
      continue;
    }
    EXPECT_EQ(r.out.position_md5(), md5);
    ASSERT_EQ(m.per_region.size(), first.per_region.size());
    for (size_t i = 0; i <= m.per_region.size(); ++i) {
      const famc_rtl::AxiCounts& a = i < m.per_region.size() ? m.per_region[i] : m.total;
      const famc_rtl::AxiCounts& b = i < m.per_region.size() ? first.per_region[i] : first.total;
      const std::string where = i < m.per_region.size() ? m.regions[i].name : "total";
      EXPECT_EQ(a.read.bursts, b.read.bursts) << where;
      EXPECT_EQ(a.read.beats, b.read.beats) << where;
      EXPECT_EQ(a.write.bursts, b.write.bursts) << where;
      EXPECT_EQ(a.write.beats, b.write.beats) << where;
      EXPECT_EQ(a.written_bytes, b.written_bytes) << where;
    }
  }
}

TEST(RtlMemory, FamcRtlRunTakesTheMemoryOptionsAndChecksThemFirst) {
  namespace fs = std::filesystem;
  const ToolInputs in = tool_inputs(fs::path(FAMC_RTL_WORK_DIR) / "memory");
  auto run = [&](const std::string& args) { return run_tool(std::string(FAMC_RTL_RUN) + " " + args, in.log); };
  ToolRun r = run("--json --mem-latency 7 --mem-jitter 3 --mem-ready 0.25 --mem-outstanding 5 --mem-base 0x20000000 "
                  "--seed 9 " + in.good);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json m = nlohmann::json::parse(r.out).at("memory");
  EXPECT_EQ(m.at("latency"), 7);
  EXPECT_EQ(m.at("jitter"), 3);
  EXPECT_EQ(m.at("ready_gap"), 0.25);
  EXPECT_EQ(m.at("outstanding"), 5);
  EXPECT_EQ(m.at("base"), 0x20000000);
  EXPECT_EQ(m.at("seed"), 9);
  EXPECT_EQ(m.at("data_width"), 64);
  EXPECT_EQ(m.at("window_bytes"), famc_rtl::memory_window_bytes(1));
  EXPECT_EQ(m.at("protocol_failures"), 0);
  EXPECT_EQ(m.at("read").at("bursts"), 0);  // level 1: idle
  ASSERT_EQ(m.at("regions").size(), 3u);
  EXPECT_EQ(m.at("regions")[1].at("name"), "PCLUSTER");
  r = run(in.good);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("memory: AXI4 64-bit at 0x80000000"), std::string::npos) << r.out;
  for (const char* bad : {"--mem-latency 0", "--mem-latency x", "--mem-jitter -1", "--mem-ready 1", "--mem-ready",
                          "--mem-outstanding 0", "--mem-base 0x80000010", "--mem-base 0xfffff000",
                          "--mem-base 0x100000000"}) {
    r = run(std::string(bad) + " " + in.good);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("famc_rtl_run: ", 0), 0u) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
}

}  // namespace
