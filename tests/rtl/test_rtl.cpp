// The RTL decoder (rtl_sim/, Verilated) against the HLS model and the golden C model (label rtl), in
// the CI configurations (cmodel/cycles/arch_config.h): standard (the HLS model's architecture),
// minimal (every FIFO of depth 1) and fast (32 IDCT lanes, 3 bypass bins per cycle), all run by the
// one build of the hardware with the most of each knob.
//
//  - cycles: every frozen stream, every conformance vector and the demo stream take exactly the HLS
//    cycle model's cycles in the configurations it models ("standard" against the HLS model's
//    standard FIFO depths, "minimal" against every FIFO of depth 1), with every process's busy count,
//    the bins, levels, multiply-accumulates and FIFO peaks (field by field); in the others the bins,
//    levels and MACs are the HLS model's (the cycles are checked against famc cycles, tests/cycles);
//  - output and dumps: every vector's output md5 and output.bin, and its nine stage dumps of the RTL
//    (syntax, bins, imesh, triangles, levels, coeffs, idct, pred, recon; text and hex) byte for byte,
//    and `famc verify` on them;
//  - phases: every phase's end cycle, cycles, bins and busy cycles and every frame's cycles equal
//    `famc cycles --json`'s;
//  - errors: every error vector ends with the HLS model's code and message (the C model's, or this
//    hardware's own refusal);
//  - robustness: every truncated prefix, a seeded sample of bit flips and byte replacements, and
//    random payloads of one stream end with the HLS model's status and output (and cycle count, in
//    the configurations it models), within a watchdog budget derived from the stream;
//  - stalls: random input gaps and output back-pressure (20 seeds per vector, seed printed) and the
//    depth-1 FIFOs change no output; streams back to back without a reset decode as alone;
//  - assertions: none fires on any of the above, and the protocol assertion does fire when the
//    testbench breaks the input's valid/ready rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "enc/encoder.h"
#include "famc_hls_report.h"
#include "famc_rtl_compare.h"
#include "famc_rtl_decoder.h"
#include "famc_rtl_dumps.h"
#include "famc_tb_json.h"
#include "hls_test_util.h"
#include "io/mesh_io.h"
#include "md5.h"
#include "nlohmann/json.hpp"
#include "spec/famc_spec_text.h"
#include "test_seed.h"
#include "vectors/dumps.h"

using namespace famc_hls_test;
using famc_rtl::budget_for;
using famc_rtl::counter_difference;

namespace {

// The configurations CI runs every RTL check in.
const std::vector<std::string> kCiConfigs = {"standard", "minimal", "fast"};

famc_rtl::Decoder& rtl() {
  static const std::unique_ptr<famc_rtl::Decoder> d = famc_rtl::make_decoder("famc");
  return *d;
}

famc::cycles::ArchConfig arch(const std::string& config) {
  famc::cycles::ArchConfig a;
  EXPECT_TRUE(famc::cycles::preset(config, a)) << config;
  return a;
}

// Whether the HLS cycle model models a configuration (its parser and inverse DCT, its FIFO depths).
bool hls_models(const std::string& config) { return config == "standard" || config == "minimal"; }

// The HLS model's FIFO depths of each configuration it models.
famc_hls::Depths hls_depths(const std::string& config) {
  return config == "minimal" ? famc_hls::Depths::minimal : famc_hls::Depths::standard;
}

struct RtlRun {
  Decoded out;
  famc_rtl::Report report;
};

RtlRun decode_rtl(const std::vector<uint8_t>& s, const std::string& config = "standard",
                  famc_rtl::RunOptions opt = {}) {
  RtlRun r;
  famc_hls::Collector sink(r.out);
  opt.arch = arch(config);
  r.report = rtl().decode(s.data(), s.size(), sink, opt);
  r.out.code = static_cast<uint32_t>(r.report.status.code);
  r.out.error = static_cast<uint32_t>(r.report.status.error);
  r.out.process = static_cast<uint32_t>(r.report.status.process);
  return r;
}

const std::vector<FrozenStream>& frozen() {
  static const std::vector<FrozenStream> v = frozen_streams();
  return v;
}

nlohmann::json manifest() {
  return famc::test::suite_manifest();
}

struct Named {
  std::string name;
  std::vector<uint8_t> bytes;
};

const std::vector<Named>& vectors() {
  static const std::vector<Named> v = [] {
    std::vector<Named> r;
    for (const famc::test::NamedStream& s : famc::test::vector_streams()) r.push_back({s.name, s.bytes});
    return r;
  }();
  return v;
}

// The demo's stream: the bundled chicken excerpt encoded at Q 8 with the encoder's defaults, as
// scripts/demo encodes it.
const std::vector<uint8_t>& demo_stream() {
  static const std::vector<uint8_t> s = [] {
    famc::EncoderConfig cfg;
    cfg.quant_bits = 8;
    return famc::encode_animation(famc::read_animation(FAMC_EXCERPT_FRAMES), cfg).stream;
  }();
  return s;
}

// Every stream the cycle counts are checked on.
std::vector<Named> count_streams() {
  std::vector<Named> v;
  for (const FrozenStream& f : frozen()) v.push_back({f.name, f.bytes});
  for (const Named& n : vectors()) v.push_back(n);
  return v;
}

void expect_cycle_exact(const std::string& config, const std::string& name, const std::vector<uint8_t>& s) {
  const HlsRun hls = decode_hls(s, hls_depths(config));
  const RtlRun r = decode_rtl(s, config);
  EXPECT_EQ(counter_difference(hls.report, r.report), "") << name << " (" << config << ")";
  EXPECT_EQ(first_divergence(hls.out, r.out), "") << name << " (" << config << ")";
}

// The RTL checks, once per CI configuration.
class RtlConfig : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Ci, RtlConfig, ::testing::ValuesIn(kCiConfigs),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// The configurations the HLS cycle model models: the cycles themselves.
class RtlHlsConfig : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Hls, RtlHlsConfig, ::testing::Values("standard", "minimal"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace

TEST_P(RtlHlsConfig, EveryFrozenStreamAndVectorTakesTheHlsModelsCycles) {
  const std::string config = GetParam();
  size_t n = 0;
  uint64_t cycles = 0;
  for (const Named& s : count_streams()) {
    expect_cycle_exact(config, s.name, s.bytes);
    cycles += decode_hls(s.bytes, hls_depths(config)).report.cycles;
    ++n;
  }
  std::printf("[ rtl      ] %-8s %zu streams: cycles, busy counts, bins, MACs and FIFO peaks equal the HLS model's "
              "(%llu cycles in all)\n",
              config.c_str(), n, static_cast<unsigned long long>(cycles));
}

TEST_P(RtlHlsConfig, TheDemoStreamTakesTheHlsModelsCycles) {
  if (std::string(FAMC_EXCERPT_FRAMES).empty()) GTEST_SKIP() << "the bundled excerpt is not unpacked";
  const std::string config = GetParam();
  expect_cycle_exact(config, "demo", demo_stream());
  std::printf("[ rtl      ] %-8s demo stream: %llu cycles, as the HLS model\n", config.c_str(),
              static_cast<unsigned long long>(decode_rtl(demo_stream(), config).report.cycles));
}

TEST_P(RtlConfig, EveryFrozenStreamAndTheDemoDecodeAsTheHlsModelDoes) {
  // The output and the work of every stream; in the configurations the HLS model does not model the
  // cycles are famc cycles' to check (tests/cycles).
  const std::string config = GetParam();
  std::vector<Named> streams;
  for (const FrozenStream& f : frozen()) streams.push_back({f.name, f.bytes});
  if (!std::string(FAMC_EXCERPT_FRAMES).empty()) streams.push_back({"demo", demo_stream()});
  for (const Named& s : streams) {
    const HlsRun hls = decode_hls(s.bytes, hls_models(config) ? hls_depths(config) : famc_hls::Depths::standard);
    const RtlRun r = decode_rtl(s.bytes, config);
    EXPECT_EQ(counter_difference(hls.report, r.report, hls_models(config)), "") << s.name << " (" << config << ")";
    EXPECT_EQ(first_divergence(hls.out, r.out), "") << s.name << " (" << config << ")";
    std::printf("[ rtl      ] %-8s %-28s %llu cycles (HLS model%s: %llu)\n", config.c_str(), s.name.c_str(),
                static_cast<unsigned long long>(r.report.cycles), hls_models(config) ? "" : ", standard",
                static_cast<unsigned long long>(hls.report.cycles));
  }
}

TEST_P(RtlConfig, EveryVectorReproducesItsOutputAndStageDumps) {
  const std::string config = GetParam();
  const auto m = manifest();
  const std::filesystem::path work = std::filesystem::path(FAMC_RTL_WORK_DIR) / ("dumps_" + config);
  size_t vectors_checked = 0, files = 0;
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name");
    const std::string vdir = std::string(FAMC_VECTORS_DIR) + "/" + name + "/";
    const std::vector<uint8_t> s = read_file(vdir + "stream.famc");
    famc::vectors::DecodeDump dumps;
    famc::vectors::DumpWriter writer(dumps);
    famc_rtl::RunOptions opt;
    opt.observer = &writer.observer();
    const RtlRun r = decode_rtl(s, config, opt);
    famc_rtl::write_imesh(writer, r.out);
    writer.finish();
    ASSERT_TRUE(r.report.ok()) << name << ": " << famc_hls::status_code_name(r.out.code) << " ("
                               << famc_hls::error_message(r.out.error) << ")";
    const std::vector<uint8_t> bytes = r.out.position_bytes();
    EXPECT_EQ(famc::test::md5_hex(bytes), v.at("output_md5").get<std::string>()) << name;
    EXPECT_TRUE(bytes == read_file(vdir + "output.bin")) << name << ": output.bin differs";
    // The dumps byte for byte, then through famc verify (the tool users run on their own decoder).
    const std::filesystem::path cand = work / name;
    std::filesystem::create_directories(cand);
    {
      std::ofstream(cand / "output.bin", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                                  static_cast<std::streamsize>(bytes.size()));
    }
    for (const famc::vectors::Stage stage : famc_rtl::kDumpedStages)
      for (const char* ext : {".txt", ".hex"}) {
        const std::string file = std::string(famc::vectors::stage_name(stage)) + ext;
        const std::vector<uint8_t> golden = read_file(vdir + file);
        const std::string& mine = dumps.files[file];
        EXPECT_TRUE(std::string(golden.begin(), golden.end()) == mine) << name << "/" << file << " differs (" << config
                                                                       << ")";
        std::ofstream(cand / file, std::ios::binary) << mine;
        ++files;
      }
    const std::string cmd = std::string(FAMC_CLI) + " verify --golden " + vdir + " --candidate " + cand.string() +
                            " > " + (cand / "verify.log").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << name << ": famc verify finds a difference (" << cand / "verify.log" << ")";
    ++vectors_checked;
  }
  std::printf("[ result   ] %s: %zu vectors: output md5, output.bin and %zu stage dumps identical; famc verify: exact "
              "match\n",
              config.c_str(), vectors_checked, files);
}

TEST_P(RtlConfig, EveryErrorVectorEndsWithTheHlsModelsCodeAndMessage) {
  const std::string config = GetParam();
  const auto m = manifest();
  size_t n = 0, hardware_refusals = 0;
  for (const auto& v : m.at("error_vectors")) {
    const std::string name = v.at("name");
    const std::vector<uint8_t> s =
        read_file(std::string(FAMC_VECTORS_DIR) + "/" + v.at("folder").get<std::string>() + "/stream.famc");
    const Reference ref = decode_reference(s, false);
    const HlsRun hls = decode_hls(s, hls_models(config) ? hls_depths(config) : famc_hls::Depths::standard);
    famc_rtl::RunOptions opt;
    opt.max_cycles = 10 * hls.report.cycles + 100 * uint64_t{famc_hls::kMaxVertices};
    const RtlRun r = decode_rtl(s, config, opt);
    EXPECT_EQ(counter_difference(hls.report, r.report, hls_models(config)), "") << name << " (" << config << ")";
    const uint32_t want = expected_code(s, ref);
    EXPECT_EQ(std::string(famc_hls::status_code_name(r.out.code)),
              want == ref.out.code ? v.at("expected_error").get<std::string>() : famc_hls::status_code_name(want))
        << name;
    if (want != ref.out.code) ++hardware_refusals;
    ++n;
  }
  std::printf("[ result   ] %s: %zu error vectors: the HLS model's code and message%s (%zu refused by the hardware "
              "profile)\n",
              config.c_str(), n, hls_models(config) ? " and cycles" : "", hardware_refusals);
}

namespace {

struct Tally {
  size_t cases = 0, rejected = 0;
  uint64_t max_cycles = 0;
};

void check_damaged(const std::string& config, const std::vector<uint8_t>& s, uint64_t budget, Tally& tally,
                   const std::string& what) {
  const HlsRun hls =
      decode_hls(s, hls_models(config) ? hls_depths(config) : famc_hls::Depths::standard, nullptr, budget);
  famc_rtl::RunOptions opt;
  opt.max_cycles = budget;
  const RtlRun r = decode_rtl(s, config, opt);
  ++tally.cases;
  ASSERT_FALSE(r.report.watchdog) << what << ": no end word within " << budget << " cycles";
  ASSERT_FALSE(r.report.deadlock) << what;
  ASSERT_EQ(counter_difference(hls.report, r.report, hls_models(config)), "") << what;
  ASSERT_EQ(first_divergence(hls.out, r.out), "") << what;
  if (r.out.code != 0) ++tally.rejected;
  if (r.report.cycles > tally.max_cycles) tally.max_cycles = r.report.cycles;
}

// The bits or bytes a sample of `count` out of `total` positions covers, drawn without repetition.
std::vector<size_t> sample_positions(size_t total, size_t count, std::mt19937_64& rng) {
  std::vector<size_t> all(total);
  for (size_t i = 0; i < total; ++i) all[i] = i;
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(std::min(count, total));
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

TEST_P(RtlConfig, EveryTruncatedPrefixEndsLikeTheHlsModel) {
  const std::string config = GetParam();
  const std::vector<uint8_t> s = robustness_stream();
  const uint64_t budget = budget_for(decode_hls(s).report.cycles);
  Tally tally;
  for (size_t len = 0; len < s.size(); ++len) {
    check_damaged(config, std::vector<uint8_t>(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(len)), budget,
                  tally, "prefix of " + std::to_string(len) + " bytes (" + config + ")");
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.rejected, tally.cases);
  std::printf("[ result   ] %s: %zu prefixes: status, message and output of the HLS model%s, at most %llu cycles "
              "(budget %llu)\n",
              config.c_str(), tally.cases, hls_models(config) ? " and its cycles" : "",
              static_cast<unsigned long long>(tally.max_cycles), static_cast<unsigned long long>(budget));
}

TEST_P(RtlConfig, BitFlipsAndByteReplacementsEndLikeTheHlsModel) {
  const std::string config = GetParam();
  const uint64_t seed = famc::test::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<uint8_t> s = robustness_stream();
  const uint64_t budget = budget_for(decode_hls(s).report.cycles);
  // the standard configuration takes the full sample, the others a third of it
  const size_t share = config == "standard" ? 1 : 3;
  Tally flips, bytes;
  for (size_t bit : sample_positions(s.size() * 8, 1500 / share, rng)) {
    std::vector<uint8_t> c = s;
    c[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    check_damaged(config, c, budget, flips,
                  "bit " + std::to_string(bit) + " flipped (" + config + ") " + famc::test::seed_note(seed));
    if (HasFatalFailure()) return;
  }
  for (size_t i : sample_positions(s.size(), 500 / share, rng))
    for (uint8_t v : {uint8_t{0x00}, uint8_t{0xff}, static_cast<uint8_t>(s[i] + 0x35)}) {
      if (v == s[i]) continue;
      std::vector<uint8_t> c = s;
      c[i] = v;
      check_damaged(config, c, budget, bytes,
                    "byte " + std::to_string(i) + " = " + std::to_string(v) + " (" + config + ") " +
                        famc::test::seed_note(seed));
      if (HasFatalFailure()) return;
    }
  std::printf("[ result   ] %s: %zu bit flips (%zu rejected) and %zu byte replacements (%zu rejected) of %zu bytes, "
              "seed %llu: as the HLS model; at most %llu cycles\n",
              config.c_str(), flips.cases, flips.rejected, bytes.cases, bytes.rejected, s.size(),
              static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(std::max(flips.max_cycles, bytes.max_cycles)));
}

TEST_P(RtlConfig, RandomPayloadBehindAValidHeaderEndsLikeTheHlsModel) {
  const std::string config = GetParam();
  const uint64_t seed = famc::test::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<uint8_t> s = robustness_stream();
  const uint64_t budget = budget_for(decode_hls(s).report.cycles);
  Tally tally;
  const int trials = config == "standard" ? 300 : 100;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<uint8_t> c(s.begin(), s.begin() + famc::kStreamHeaderBytes);
    const size_t extra = rng() % 3000;
    for (size_t i = 0; i < extra; ++i) c.push_back(static_cast<uint8_t>(rng()));
    if (trial % 2) {  // plausible section sizes, so that the CABAC parsers are reached
      const uint32_t n = static_cast<uint32_t>(rng() % 2000);
      for (size_t i = 0; i < 4 && famc::kStreamHeaderBytes + i < c.size(); ++i)
        c[famc::kStreamHeaderBytes + i] = static_cast<uint8_t>(n >> (8 * i));
    }
    check_damaged(config, c, budget, tally,
                  "trial " + std::to_string(trial) + " (" + config + ") " + famc::test::seed_note(seed));
    if (HasFatalFailure()) return;
  }
  std::printf("[ result   ] %s: %zu random payloads: %zu rejected, as the HLS model; at most %llu cycles\n",
              config.c_str(), tally.cases, tally.rejected, static_cast<unsigned long long>(tally.max_cycles));
}

TEST_P(RtlConfig, RandomGapsAndBackPressureChangeNoOutput) {
  const std::string config = GetParam();
  const uint64_t base_seed = famc::test::test_seed();
  const int seeds = config == "standard" ? 20 : 5;
  size_t runs = 0;
  for (const Named& v : vectors()) {
    const RtlRun plain = decode_rtl(v.bytes, config);
    ASSERT_TRUE(plain.report.ok()) << v.name;
    for (int i = 0; i < seeds; ++i) {
      famc_rtl::RunOptions opt;
      opt.seed = base_seed + static_cast<uint64_t>(i);
      opt.stall = 0.1 + 0.05 * (i % 10);  // 10 .. 55 % of the cycles without input or output
      opt.max_cycles = 40 * plain.report.cycles + 1000;
      const RtlRun r = decode_rtl(v.bytes, config, opt);
      ASSERT_FALSE(r.report.watchdog || r.report.deadlock) << v.name << " " << config << " seed " << opt.seed;
      EXPECT_EQ(r.report.assertion_failures, 0) << v.name << " " << config << " seed " << opt.seed;
      EXPECT_EQ(first_divergence(plain.out, r.out), "") << v.name << " " << config << " seed " << opt.seed
                                                        << " stall " << opt.stall;
      EXPECT_GE(r.report.cycles, plain.report.cycles) << v.name;
      ++runs;
    }
  }
  std::printf("[ result   ] %s: %zu runs with random input gaps and output back-pressure (seeds %llu + 0 .. %d): every "
              "output as without stalls\n",
              config.c_str(), runs, static_cast<unsigned long long>(base_seed), seeds - 1);
}

TEST_P(RtlConfig, StreamsBackToBackWithoutAResetDecodeAsAlone) {
  // Valid streams and damaged ones in turn: every process must return to its start after each end.
  const std::string config = GetParam();
  std::vector<Named> streams;
  for (size_t i = 0; i < vectors().size(); i += 5) streams.push_back(vectors()[i]);
  const std::vector<uint8_t> s = robustness_stream();
  streams.push_back({"prefix", std::vector<uint8_t>(s.begin(), s.begin() + 700)});
  std::vector<uint8_t> flipped = s;
  flipped[900] ^= 0x10;
  streams.push_back({"flipped", flipped});
  streams.push_back({"after the damage", s});
  std::vector<Decoded> alone;
  for (const Named& n : streams) alone.push_back(decode_rtl(n.bytes, config).out);
  famc_rtl::RunOptions opt;
  opt.arch = arch(config);  // the configuration of the last decode: no reset from here on
  for (size_t i = 0; i < streams.size(); ++i) {
    Decoded out;
    famc_hls::Collector sink(out);
    const famc_rtl::Report r = rtl().decode_next(streams[i].bytes.data(), streams[i].bytes.size(), sink, opt);
    out.code = static_cast<uint32_t>(r.status.code);
    out.error = static_cast<uint32_t>(r.status.error);
    EXPECT_EQ(first_divergence(alone[i], out), "") << streams[i].name << " after " << i << " streams (" << config << ")";
    EXPECT_EQ(out.code, alone[i].code) << streams[i].name;
    EXPECT_EQ(r.assertion_failures, 0) << streams[i].name;
  }
}

TEST(RtlAssertions, TheProtocolAssertionFiresWhenTheInputBreaksValidReady) {
  // The input FIFO fills after 4 bytes while the parser works, so bytes are refused; the testbench
  // then changes the refused byte.
  famc_rtl::RunOptions opt;
  opt.break_input_protocol = true;
  opt.max_cycles = 1000000;
  const RtlRun r = decode_rtl(frozen()[0].bytes, "standard", opt);
  EXPECT_GT(r.report.assertion_failures, 0) << "famc_fifo's a_wdata_held did not fire";
  const RtlRun clean = decode_rtl(frozen()[0].bytes, "standard");
  EXPECT_EQ(clean.report.assertion_failures, 0);
}

TEST(RtlAssertions, AConfigurationOutsideTheHardwareIsRefused) {
  famc::cycles::ArchConfig too_much = rtl().hardware();
  too_much.idct_lanes *= 2;
  famc_hls::Decoded out;
  famc_hls::Collector sink(out);
  famc_rtl::RunOptions opt;
  opt.arch = too_much;
  EXPECT_THROW(rtl().decode(frozen()[0].bytes.data(), frozen()[0].bytes.size(), sink, opt), std::invalid_argument);
}

TEST_P(RtlConfig, TheSuiteReachesEveryParserStateAndCodesEveryReachableContextBothWays) {
  const std::string config = GetParam();
  famc_rtl::Coverage cov;
  famc_rtl::RunOptions opt;
  opt.coverage = &cov;
  for (const Named& v : vectors()) decode_rtl(v.bytes, config, opt);
  const auto m = manifest();
  for (const auto& v : m.at("error_vectors"))
    decode_rtl(read_file(std::string(FAMC_VECTORS_DIR) + "/" + v.at("folder").get<std::string>() + "/stream.famc"),
               config, opt);
  // famc_pkg::parser_state_e has the states of spec/parser_states.def, in its order; with bypass bins
  // after a regular one, ROW_COEFF_SIGN_FLAG (the last) is part of ROW_ABS_LEVEL_MINUS1's element.
  constexpr int kParserStates = famc::kNumParserStates;
  static_assert(static_cast<int>(famc::ParserState::ROW_COEFF_SIGN_FLAG) == kParserStates - 1,
                "the coefficient sign is no longer the last state");
  const int used_states = arch(config).bypass_per_cycle > 0 ? kParserStates - 1 : kParserStates;
  int reached = 0;
  for (int st = 0; st < used_states; ++st) {
    EXPECT_GT(cov.state_steps[st], 0u) << "parser state " << famc::parser_state_name(static_cast<famc::ParserState>(st))
                                       << " never did work (" << config << ")";
    reached += cov.state_steps[st] > 0;
  }
  for (int st = used_states; st < 64; ++st) EXPECT_EQ(cov.state_steps[st], 0u) << "parser state " << st << " did work";
  int both = 0, reachable = 0;
  for (int g = 0; g < famc::kNumGlobalContexts; ++g) {
    if (!famc::vectors::context_reachable(g)) {
      EXPECT_EQ(cov.ctx_zeros[g] + cov.ctx_ones[g], 0u) << famc::context_name(g) << " is decoded";
      continue;
    }
    ++reachable;
    EXPECT_TRUE(cov.ctx_zeros[g] > 0 && cov.ctx_ones[g] > 0) << famc::context_name(g) << ": " << cov.ctx_zeros[g]
                                                             << " zeros, " << cov.ctx_ones[g] << " ones";
    both += cov.ctx_zeros[g] > 0 && cov.ctx_ones[g] > 0;
  }
  std::printf("[ result   ] %s: the suite on the RTL: %d of %d parser states did work; %d of %d reachable contexts (of "
              "%d) decoded with both bin values\n",
              config.c_str(), reached, used_states, both, reachable, famc::kNumGlobalContexts);
}

// The command lines of famc_rtl_run and famc_rtl_fuzz (hls/tb/famc_tb_cli.h): every option, input and
// output (the --trace file's folder, the --dump folder) checked before the first cycle; the famc
// CLI's exit codes (0 decoded, 2 usage, 3 a stream did not decode, 4 I/O) with a line that says why; a
// --stall at which the testbench could not make progress is a usage error, not a design deadlock.
TEST(RtlTools, CheckTheirCommandLineAndExitWithTheCliCodes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_RTL_WORK_DIR) / "tools";
  const ToolInputs in = tool_inputs(dir);
  const std::string &good = in.good, &cut = in.cut, &log = in.log;
  auto run = [&](const std::string& args) { return run_tool(std::string(FAMC_RTL_RUN) + " " + args, log); };

  ToolRun r = run(good);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("output md5"), std::string::npos) << r.out;
  r = run("--stall 0.3 --seed 0x2a " + good);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  r = run(cut);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  // a stream of bitstream version 2, which only the C model decodes: bad input, before any cycle
  r = run(FAMC_FROZEN_DIR "/../frozen_v2/chicken4_v2_k4.famc");
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("bitstream version 2, which only the C model decodes"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  r = run("--table " + good + " " + cut);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  for (const char* bad : {"--stall abc", "--stall -0.2", "--stall 1.0", "--stall 0.995", "--stall", "--seed abc",
                          "--seed -1", "--idct-lanes 3", "--config nowhere", "--build nowhere", "--bogus",
                          "--level 0", "--level 3", "--level 2 --build famc", "--x-seed 3", "--x-seed abc"}) {
    r = run(std::string(bad) + " " + good);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("famc_rtl_run: ", 0), 0u) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;  // nothing simulated
  }
  r = run("--stall 1.0 " + good);
  EXPECT_NE(r.err.find("the testbench, not the design"), std::string::npos) << r.err;
  // --level picks the build of that hardware level (famc: 1; level2: 2, when built)
  for (int level : {1, 2}) {
    const std::string build = level == 1 ? "famc" : "level2";
    if (!famc_rtl::make_decoder(build)) continue;
    r = run("--level " + std::to_string(level) + " --json " + good);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("build"), build);
    EXPECT_EQ(j.at("level"), level);
  }
  r = run((dir / "nothere.famc").string());
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
  // outputs that cannot be made: refused before the first cycle
  std::ofstream(dir / "a_file") << "x";
  for (const std::string& bad : {"--trace " + (dir / "no_folder" / "w.fst").string(),
                                 "--dump " + (dir / "a_file" / "d").string()}) {
    r = run(bad + " " + good);
    EXPECT_TRUE(r.code == 4 || (r.code == 2 && bad.rfind("--trace", 0) == 0 &&
                                r.err.find("without waveform tracing") != std::string::npos))
        << bad << ": " << r.code << " " << r.err;
    EXPECT_EQ(r.out, "") << bad;
  }
  EXPECT_FALSE(fs::exists(dir / "no_folder"));

  auto fuzz = [&](const std::string& args) { return run_tool(std::string(FAMC_RTL_FUZZ) + " " + args, log); };
  for (const char* bad : {"--stall-share 2", "--seed abc", "--seconds -1", "--iterations x", "--configs nowhere",
                          "--stall 1 --replay x.famc", "--stall 0.2", "--bogus", "--build nowhere", "--mem-latency 5",
                          "--mem-latency 5 --replay x.famc --build famc", "--mem-ready 1 --replay x.famc"}) {
    r = fuzz(bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("famc_rtl_fuzz: ", 0), 0u) << bad << ": " << r.err;
  }
  r = fuzz("--replay " + (dir / "nothere.famc").string());
  EXPECT_EQ(r.code, 4) << r.err;
  r = fuzz("--corpus " + (dir / "no_folder").string());
  EXPECT_EQ(r.code, 4) << r.err;
  r = fuzz("--iterations 1 --out " + (dir / "a_file" / "out").string());
  EXPECT_EQ(r.code, 4) << r.err;
  r = fuzz("--replay " + good + " --configs standard");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  // the build with the external memory replays a case with the memory timing it is given
  if (famc_rtl::make_decoder("level2_axi")) {
    const std::string timing = "--mem-latency 120 --mem-jitter 30 --mem-ready 0.2 --mem-outstanding 2";
    r = fuzz("--replay " + good + " --build level2_axi --configs standard " + timing + " --stall-seed 9");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("level2_axi standard " + timing), std::string::npos) << r.out;
  }
}

// The phases: the probes' end cycle of every phase (the last cycle recon works on its words), its
// cycles, bins and every process's busy cycles, and every frame's cycles, against `famc cycles --json
// --per frame` (its phases are those of --per section and --per segment) on every frozen stream and
// vector, in every CI configuration; a mismatch names the stream, the phase and the field.
TEST_P(RtlConfig, EveryPhaseAndFrameTakesFamcCyclesCycles) {
  namespace fs = std::filesystem;
  const std::string config = GetParam();
  const fs::path dir = fs::path(FAMC_RTL_WORK_DIR) / ("phases_" + config);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "log").string();
  size_t streams = 0, phases = 0, frames = 0;
  for (const Named& s : count_streams()) {
    const fs::path path = dir / "stream.famc";
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(s.bytes.data()), static_cast<std::streamsize>(s.bytes.size()));
    const ToolRun est_run =
        run_tool(std::string(FAMC_CLI) + " cycles --json --per frame --config " + config + " " + path.string(), log);
    ASSERT_EQ(est_run.code, 0) << s.name << ": " << est_run.err;
    const nlohmann::json est = nlohmann::json::parse(est_run.out);
    const RtlRun r = decode_rtl(s.bytes, config);
    ASSERT_TRUE(r.report.ok()) << s.name;
    const famc_tb::Json run_phases = famc_tb::phases_json(r.report.phases, r.out.F, s.bytes.size() > 9 ? s.bytes[9] : 0);
    const nlohmann::json got = nlohmann::json::parse(run_phases.dump());
    const nlohmann::json got_frames = nlohmann::json::parse(famc_tb::frames_json(run_phases).dump());
    const nlohmann::json& want = est.at("phases");
    ASSERT_EQ(got.size(), want.size()) << s.name << " (" << config << "): phases " << got << " against " << want;
    for (size_t p = 0; p < want.size(); ++p) {
      const std::string phase = want[p].at("name");
      EXPECT_EQ(got[p].at("name"), phase) << s.name;
      for (const char* field : {"end_cycle", "cycles", "bins", "busy", "parser_steps", "frames", "first_frame"})
        EXPECT_EQ(got[p].at(field), want[p].at(field))
            << s.name << " (" << config << "), phase " << phase << ": " << field << " differs";
    }
    EXPECT_EQ(got.back().at("end_cycle").get<uint64_t>() + 1, r.report.cycles) << s.name << ": the end word";
    ASSERT_EQ(got_frames.size(), est.at("frames").size()) << s.name;
    for (size_t f = 0; f < got_frames.size(); ++f)
      EXPECT_EQ(got_frames[f], est.at("frames")[f]) << s.name << " (" << config << "), frame " << f;
    ++streams;
    phases += want.size();
    frames += got_frames.size();
  }
  std::printf("[ result   ] %s: %zu streams, %zu phases and %zu frames: end cycle, cycles, bins and busy cycles equal "
              "famc cycles'\n",
              config.c_str(), streams, phases, frames);
}

// famc_rtl_run --json: the fields of `famc cycles --json` under the same names, with the estimate's
// values (cycle-exact: cycles, bins, each process's busy cycles, the FIFO peaks, the phases and
// frames) in two configurations; the output md5 is the text report's; a stream that does not decode
// and a bad option still give one document, with the exit status.
TEST(RtlTools, JsonHasTheFieldsAndValuesOfFamcCycles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FAMC_RTL_WORK_DIR) / "tools_json";
  const ToolInputs in = tool_inputs(dir);
  const std::vector<uint8_t>& whole = in.whole;
  const std::string &good = in.good, &cut = in.cut, &log = in.log;
  for (const char* config : {"standard", "fast"}) {
    ToolRun r = run_tool(std::string(FAMC_RTL_RUN) + " --json --config " + config + " " + good, log);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json run = nlohmann::json::parse(r.out);
    r = run_tool(std::string(FAMC_CLI) + " cycles --json --per frame --config " + config + " " + good, log);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json est = nlohmann::json::parse(r.out);
    EXPECT_EQ(run.at("tool"), "famc_rtl_run");
    EXPECT_EQ(run.at("exit_status"), "ok");
    EXPECT_TRUE(run.at("error").is_null());
    EXPECT_EQ(run.at("status").at("code"), "ok");
    EXPECT_EQ(run.at("config"), est.at("config")) << config;
    EXPECT_EQ(run.at("cycles"), est.at("cycles")) << config;
    EXPECT_EQ(run.at("bins"), est.at("bins")) << config;
    EXPECT_EQ(run.at("stream").at("vertices"), est.at("stream").at("vertices"));
    EXPECT_EQ(run.at("stream").at("p_frames"), est.at("stream").at("p_frames"));
    EXPECT_EQ(run.at("stream").at("bytes"), whole.size());
    ASSERT_EQ(run.at("processes").size(), est.at("processes").size());
    for (size_t p = 0; p < run.at("processes").size(); ++p) {
      const nlohmann::json &a = run.at("processes")[p], &b = est.at("processes")[p];
      EXPECT_EQ(a.at("name"), b.at("name"));
      EXPECT_EQ(a.at("busy"), b.at("busy")) << config << " " << a.at("name");
    }
    ASSERT_EQ(run.at("fifos").size(), est.at("fifos").size());
    for (size_t f = 0; f < run.at("fifos").size(); ++f) {
      const nlohmann::json &a = run.at("fifos")[f], &b = est.at("fifos")[f];
      EXPECT_EQ(a.at("name"), b.at("name"));
      EXPECT_EQ(a.at("depth"), b.at("depth")) << config << " " << a.at("name");
      EXPECT_EQ(a.at("peak"), b.at("peak")) << config << " " << a.at("name");
      EXPECT_EQ(a.at("words"), b.at("words")) << config << " " << a.at("name");
    }
    // every phase and frame, each field (end_cycle, cycles, bins, busy, ...) as famc cycles has it
    EXPECT_EQ(run.at("phases"), est.at("phases")) << config;
    EXPECT_EQ(run.at("frames"), est.at("frames")) << config;
    EXPECT_EQ(run.at("stream").at("segments"), est.at("stream").at("segments")) << config;
    r = run_tool(std::string(FAMC_RTL_RUN) + " --config " + config + " " + good, log);
    EXPECT_NE(r.out.find("output md5 " + run.at("output_md5").get<std::string>()), std::string::npos) << r.out;
  }
  ToolRun r = run_tool(std::string(FAMC_RTL_RUN) + " --json " + cut, log);
  EXPECT_EQ(r.code, 3);
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("exit_status"), "decode_error");
  EXPECT_EQ(j.at("status").at("code"), "truncated");
  EXPECT_TRUE(j.at("output_md5").is_null());
  EXPECT_TRUE(j.at("phases").is_null());  // as famc cycles has no phases for a stream that does not decode
  EXPECT_NE(j.at("error").at("message").get<std::string>().find("did not decode"), std::string::npos) << j;
  r = run_tool(std::string(FAMC_RTL_RUN) + " --json --stall abc " + good, log);
  EXPECT_EQ(r.code, 2);
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("exit_status"), "bad_input");
  EXPECT_NE(j.at("error").at("message").get<std::string>().find("--stall abc"), std::string::npos) << j;
  r = run_tool(std::string(FAMC_RTL_RUN) + " --json --table " + good, log);
  EXPECT_EQ(r.code, 2);
}
