// The plain C++ model of the famc HLS decoder against the golden C model. Compiled twice: with the
// SystemC datatypes (test_hls_model_scdt, the bit-accurate build) and with <cstdint> types
// (test_hls_model_stdint, -DFAMC_HLS_STDINT).
//
//  - ROMs equal the C model's tables;
//  - the frozen streams decode to their md5 and agree with the C model field by field and stage by
//    stage (every bin with the engine registers and context states, every row's levels, coefficients
//    and inverse DCT output, every vertex's prediction, residual and position);
//  - streams encoded on the fly from small synthetic meshes (corners of the syntax) likewise;
//  - FIFO depths 1 (minimal) and 4096 (deep) give the same output without deadlock;
//  - decoding allocates no heap memory (global operator new is counted);
//  - coder 2/3 only, the hardware profile's limits, and corrupt / truncated streams end with the C
//    model's error code within a bounded number of cycles;
//  - every conformance vector (vectors/manifest.json, when present): output md5 and bytes, and the
//    stage dumps bins, levels, coeffs, idct, pred, recon line by line;
//  - differential: the stress generator's streams with fresh seeds and random mutations of them and of
//    every conformance vector end with the C model's status and output;
//  - the synthesis top (DATAFLOW, processes run one after the other as in HLS C simulation);
//  - the stage and process names of spec/stages.def are the model's files and classes.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <random>

#include "common/cabac_tables.h"
#include "common/idct.h"
#include "common/stream_format.h"
#include "famc_hls_stage_dump.h"
#include "famc_hls_tables.h"
#include "hls_test_util.h"
#include "nlohmann/json.hpp"
#include "md5.h"
#include "test_seed.h"
#include "vectors/stress.h"
#include "vectors/verify.h"

// ---- heap allocation counter (the whole test binary) ------------------------------------------------
namespace {
std::atomic<bool> g_counting{false};
std::atomic<uint64_t> g_allocations{0};
void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void* counted_alloc_aligned(std::size_t n, std::align_val_t al) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  void* p = std::aligned_alloc(a, (n + a - 1) / a * a);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace
void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted_alloc(n); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return counted_alloc(n); } catch (...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_alloc_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_alloc_aligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#ifdef FAMC_HLS_STDINT
#define HLS_SUITE(name) HlsStdint##name
constexpr size_t kRobustnessStride = 1;  // every prefix and every bit
#else
#define HLS_SUITE(name) HlsScdt##name
constexpr size_t kRobustnessStride = 1;
#endif

using namespace famc_hls_test;
using famc_hls::Depths;

namespace {

const std::vector<FrozenStream>& frozen() {
  static const std::vector<FrozenStream> v = frozen_streams();
  return v;
}

struct Encoded {
  std::string name;
  std::vector<uint8_t> bytes;
};
const std::vector<Encoded>& synthetic() {
  static const std::vector<Encoded> v = [] {
    std::vector<Encoded> e;
    for (const SyntheticCase& c : synthetic_cases()) e.push_back({c.name, encode(c)});
    return e;
  }();
  return v;
}

// Decodes with both models and checks outputs and stages; prints the counters of the HLS run.
void check_against_cmodel(const std::string& name, const std::vector<uint8_t>& s, Depths depths = Depths::standard) {
  const Reference ref = decode_reference(s, true);
  ASSERT_TRUE(ref.status.ok()) << name << ": the C model rejects the stream: " << ref.status.message;
  const HlsRun run = decode_hls(s, depths, &ref.stages);
  EXPECT_FALSE(run.report.deadlock) << name;
  EXPECT_EQ(first_divergence(ref.out, run.out), "") << name;
  EXPECT_EQ(run.stage_divergence, "") << name;
  std::printf("[ hls      ] %-34s %-8s %9llu cycles, %8zu bins, %6zu rows, %7zu vertex frames agree; FIFO peaks "
              "%d %d %d %d %d\n",
              name.c_str(), famc_hls::depths_name(depths), static_cast<unsigned long long>(run.report.cycles),
              ref.stages.bins.size(), ref.stages.rows.size(), ref.stages.vertices.size(), run.report.fifo_in.peak,
              run.report.fifo_parse.peak, run.report.fifo_levels.peak, run.report.fifo_samples.peak,
              run.report.fifo_out.peak);
}

}  // namespace

TEST(HLS_SUITE(Tables), RomsEqualTheCModelTables) {
  for (int s = 0; s < 64; ++s) {
    for (int q = 0; q < 4; ++q) ASSERT_EQ(famc_hls::kRangeLps[s][q], famc::kRangeTabLps[s][q]) << s << " " << q;
    ASSERT_EQ(famc_hls::kTransLps[s], famc::kTransIdxLps[s]) << s;
    ASSERT_EQ(famc_hls::kTransMps[s], famc::kTransIdxMps[s]) << s;
  }
  for (int i = 0; i <= 64; ++i) ASSERT_EQ(famc_hls::kCos[i], famc::kCosRom[i]) << i;
  for (int L = 0; L <= 6; ++L)
    for (uint32_t k = 0; k < (1u << L); ++k)
      for (uint32_t n = 0; n < (1u << L); ++n)
        ASSERT_EQ(famc_hls::idct_basis(L, k, n), famc::idct_basis(L, k, n)) << L << " " << k << " " << n;
}

TEST(HLS_SUITE(Spec), EveryStageFileAndProcessClassOfStagesDefIsTheModels) {
  struct Row {
    std::string name, hls;
  };
  const std::vector<Row> stages = {
#define FAMC_STAGE(name, process, spec_section, cmodel, hls_file, rtl_module, dump) {#name, hls_file},
#include "spec/stages.def"
#undef FAMC_STAGE
  };
  const std::vector<Row> processes = {
#define FAMC_PROCESS(id, name, hls_class, rtl_module) {#name, #hls_class},
#include "spec/stages.def"
#undef FAMC_PROCESS
  };
  std::string sources;  // every header of the model
  for (const auto& f : std::filesystem::directory_iterator(FAMC_HLS_DIR))
    if (f.path().extension() == ".h") {
      const std::vector<uint8_t> text = read_file(f.path().string());
      sources.append(text.begin(), text.end());
    }
  for (const Row& s : stages)
    EXPECT_FALSE(read_file(std::string(FAMC_HLS_DIR) + "/" + s.hls).empty())
        << "stage " << s.name << ": hls/" << s.hls << " does not exist";
  size_t classes = 0;
  for (const Row& p : processes) {
    if (p.hls == "-") continue;
    EXPECT_NE(sources.find("class " + p.hls + " : public"), std::string::npos)
        << "process " << p.name << ": no process class " << p.hls << " in hls/";
    ++classes;
  }
  EXPECT_EQ(classes, 4u);
}

TEST(HLS_SUITE(Frozen), EveryFrozenStreamDecodesToItsMd5) {
  ASSERT_EQ(frozen().size(), 3u) << "tests/codec/frozen/md5.txt lists three streams";
  for (const FrozenStream& f : frozen()) {
    ASSERT_FALSE(f.bytes.empty()) << f.name;
    const HlsRun run = decode_hls(f.bytes);
    ASSERT_TRUE(run.report.ok()) << f.name << ": " << famc_hls::status_code_name(run.out.code) << " "
                                 << famc_hls::error_message(run.out.error);
    EXPECT_EQ(famc::test::md5_hex(run.out.position_bytes()), f.output_md5) << f.name;
  }
}

TEST(HLS_SUITE(Frozen), EveryStageAgreesWithTheCModel) {
  for (const FrozenStream& f : frozen()) check_against_cmodel(f.name, f.bytes);
}

TEST(HLS_SUITE(Synthetic), EveryStageAgreesWithTheCModel) {
  for (const Encoded& e : synthetic()) check_against_cmodel(e.name, e.bytes);
}

TEST(HLS_SUITE(Synthetic), AStreamAtTheHardwareProfileLimitsAgreesWithTheCModel) {
  // 128 x 128 = 16384 vertices (the hardware maximum), 32258 triangles, a vertex permutation, 8 clusters.
  SyntheticCase c{"v16384_k8_reorder", 128, 128, 3, {}};
  c.cfg.clusters = 8, c.cfg.segment_frames = 2, c.cfg.reorder_vertices = true, c.cfg.coder = famc::EntropyCoder::coder3;
  const std::vector<uint8_t> s = encode(c);
  uint32_t V, T, F;
  famc_hls::peek_header(s.data(), s.size(), V, T, F);
  ASSERT_EQ(V, famc_hls::kMaxVertices);
  check_against_cmodel(c.name, s);
}

TEST(HLS_SUITE(Fifos), MinimalAndDeepFifosDecodeTheSameWithoutDeadlock) {
  for (const Encoded& e : synthetic()) {
    check_against_cmodel(e.name, e.bytes, Depths::minimal);
    check_against_cmodel(e.name, e.bytes, Depths::deep);
  }
  check_against_cmodel(frozen()[0].name, frozen()[0].bytes, Depths::minimal);
}

TEST(HLS_SUITE(Memory), DecodingAllocatesNoHeapMemory) {
  famc_hls::Decoder& dec = shared_decoder();
  // the counter works
  g_allocations = 0;
  g_counting = true;
  delete new int(1);
  g_counting = false;
  ASSERT_EQ(g_allocations.load(), 1u);

  std::vector<std::pair<std::string, const std::vector<uint8_t>*>> streams;
  for (const FrozenStream& f : frozen()) streams.push_back({f.name, &f.bytes});
  for (const Encoded& e : synthetic()) streams.push_back({e.name, &e.bytes});
  for (const auto& s : streams) {
    for (Depths d : {Depths::standard, Depths::minimal}) {
      Decoded out;
      famc_hls::Collector sink(out);
      uint32_t V, T, F;
      famc_hls::peek_header(s.second->data(), s.second->size(), V, T, F);
      sink.preallocate(V, T, F);
      g_allocations = 0;
      g_counting = true;
      const famc_hls::DecodeReport r = dec.decode(s.second->data(), s.second->size(), sink, d);
      g_counting = false;
      EXPECT_TRUE(r.ok()) << s.first;
      EXPECT_EQ(g_allocations.load(), 0u) << s.first << ": heap allocations during decode";
    }
  }
  std::printf("[ result   ] %zu streams decoded twice (standard and minimal FIFOs): 0 heap allocations\n",
              streams.size());
}

TEST(HLS_SUITE(Header), OnlyCoder2AndCoder3AreDecoded) {
  std::vector<uint8_t> s = synthetic()[0].bytes;
  const HlsRun base = decode_hls(s);
  ASSERT_TRUE(base.report.ok());
  for (uint8_t coder : {2, 3}) {
    s[5] = coder;
    const HlsRun r = decode_hls(s);
    EXPECT_TRUE(r.report.ok()) << int(coder);
    EXPECT_EQ(first_divergence(base.out, r.out), "") << "coder " << int(coder) << " uses the same syntax";
  }
  for (uint8_t coder : {0, 1, 4, 255}) {
    s[5] = coder;
    const HlsRun r = decode_hls(s);
    EXPECT_EQ(r.out.code, famc_hls::to_word(famc::StatusCode::unsupported_version)) << int(coder);
    // nary and coder1 exist (the C model decodes them) but not in hardware; 4 and up do not exist.
    EXPECT_EQ(r.out.error, famc_hls::to_word(coder < 2 ? famc::ErrorId::hw_entropy_coder : famc::ErrorId::entropy_coder))
        << int(coder);
  }
}

TEST(HLS_SUITE(Header), StreamsAboveTheHardwareProfileAreRejected) {
  // A valid header (no sections follow): V and T inside the v1 profile, above this decoder's.
  famc::StreamHeader h;
  h.num_vertices = famc_hls::kMaxVertices + 1;
  h.num_triangles = 0;
  h.num_p_frames = 0;
  std::vector<uint8_t> s;
  famc::write_stream_header(h, s);
  HlsRun r = decode_hls(s);
  EXPECT_EQ(r.out.code, famc_hls::to_word(famc::StatusCode::hw_limit));
  EXPECT_EQ(r.out.error, famc_hls::to_word(famc::ErrorId::hw_num_vertices));
  h.num_vertices = famc_hls::kMaxVertices;
  h.num_triangles = famc_hls::kMaxTriangles + 1;
  s.clear();
  famc::write_stream_header(h, s);
  r = decode_hls(s);
  EXPECT_EQ(r.out.code, famc_hls::to_word(famc::StatusCode::hw_limit));
  EXPECT_EQ(r.out.error, famc_hls::to_word(famc::ErrorId::hw_num_triangles));
  // at the limits: accepted (then truncated: no sections)
  h.num_triangles = famc_hls::kMaxTriangles;
  s.clear();
  famc::write_stream_header(h, s);
  r = decode_hls(s);
  EXPECT_EQ(r.out.code, famc_hls::to_word(famc::StatusCode::truncated));
  // outside the v1 profile: the v1 code comes first
  h.num_vertices = (1u << 20) + 1;
  s.clear();
  famc::write_stream_header(h, s);
  r = decode_hls(s);
  EXPECT_EQ(r.out.code, famc_hls::to_word(famc::StatusCode::profile_violation));
}

namespace {

struct RobustnessTally {
  size_t cases = 0, rejected = 0;
  uint64_t max_cycles = 0;
};

void check_corrupted(const std::vector<uint8_t>& s, uint64_t budget, RobustnessTally& tally, const std::string& what) {
  const Reference ref = decode_reference(s, false);
  const HlsRun run = decode_hls(s, Depths::standard, nullptr, budget);
  ++tally.cases;
  ASSERT_FALSE(run.report.deadlock) << what;
  ASSERT_FALSE(run.report.watchdog) << what << ": no end word within " << budget << " cycles";
  if (run.report.cycles > tally.max_cycles) tally.max_cycles = run.report.cycles;
  const uint32_t want = expected_code(s, ref);
  if (want != ref.out.code) {
    EXPECT_EQ(run.out.code, want) << what;
  } else {
    ASSERT_EQ(first_divergence(ref.out, run.out), "") << what;
  }
  if (run.out.code != 0) ++tally.rejected;
}

// The cycle budget for damaged versions of a stream: ten times the intact decode, plus 100 cycles per
// vertex of the hardware profile (the loops that do not consume bins: clearing the permutation map,
// expanding the partition, the weight check) — far above any observed count (printed below).
uint64_t budget_for(uint64_t intact_cycles) { return 10 * intact_cycles + 100 * uint64_t{famc_hls::kMaxVertices}; }

}  // namespace

TEST(HLS_SUITE(Robustness), EveryTruncatedPrefixEndsWithTheCModelsError) {
  const std::vector<uint8_t> s = robustness_stream();
  const HlsRun intact = decode_hls(s);
  ASSERT_TRUE(intact.report.ok());
  const uint64_t budget = budget_for(intact.report.cycles);
  RobustnessTally tally;
  for (size_t len = 0; len < s.size(); len += kRobustnessStride) {
    const std::vector<uint8_t> prefix(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(len));
    check_corrupted(prefix, budget, tally, "prefix of " + std::to_string(len) + " bytes");
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.rejected, tally.cases);
  std::printf("[ result   ] %zu prefixes: all rejected with the C model's code, at most %llu cycles (intact %llu, "
              "budget %llu)\n",
              tally.cases, static_cast<unsigned long long>(tally.max_cycles),
              static_cast<unsigned long long>(intact.report.cycles), static_cast<unsigned long long>(budget));
}

TEST(HLS_SUITE(Robustness), EverySingleBitFlipEndsLikeTheCModel) {
  const std::vector<uint8_t> s = robustness_stream();
  const HlsRun intact = decode_hls(s);
  ASSERT_TRUE(intact.report.ok());
  const uint64_t budget = budget_for(intact.report.cycles);
  RobustnessTally tally;
  for (size_t bit = 0; bit < s.size() * 8; bit += kRobustnessStride) {
    std::vector<uint8_t> c = s;
    c[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    check_corrupted(c, budget, tally, "bit " + std::to_string(bit) + " flipped");
    if (HasFatalFailure()) return;
  }
  std::printf("[ result   ] %zu single-bit flips: %zu rejected, the rest decoded; every status and output as the "
              "C model's; at most %llu cycles (budget %llu)\n",
              tally.cases, tally.rejected, static_cast<unsigned long long>(tally.max_cycles),
              static_cast<unsigned long long>(budget));
}

TEST(HLS_SUITE(Robustness), RandomPayloadBehindAValidHeaderEndsLikeTheCModel) {
  const uint64_t seed = famc::test::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<uint8_t> s = robustness_stream();
  const HlsRun intact = decode_hls(s);
  const uint64_t budget = budget_for(intact.report.cycles);
  RobustnessTally tally;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> c(s.begin(), s.begin() + famc::kStreamHeaderBytes);
    const size_t extra = rng() % 3000;
    for (size_t i = 0; i < extra; ++i) c.push_back(static_cast<uint8_t>(rng()));
    if (trial % 2) {  // plausible section sizes, so that the CABAC parsers are reached
      const uint32_t n = static_cast<uint32_t>(rng() % 2000);
      for (size_t i = 0; i < 4 && famc::kStreamHeaderBytes + i < c.size(); ++i)
        c[famc::kStreamHeaderBytes + i] = static_cast<uint8_t>(n >> (8 * i));
    }
    check_corrupted(c, budget, tally, "trial " + std::to_string(trial) + " " + famc::test::seed_note(seed));
    if (HasFatalFailure()) return;
  }
  std::printf("[ result   ] %zu random payloads: %zu rejected, at most %llu cycles\n", tally.cases, tally.rejected,
              static_cast<unsigned long long>(tally.max_cycles));
}

TEST(HLS_SUITE(Robustness), ByteCorruptionInEverySectionEndsLikeTheCModel) {
  // Every byte of the small stream replaced by three values (reaches the semantic checks that single
  // bit flips rarely do).
  const std::vector<uint8_t> s = robustness_stream();
  const HlsRun intact = decode_hls(s);
  const uint64_t budget = budget_for(intact.report.cycles);
  RobustnessTally tally;
  for (size_t i = 0; i < s.size(); i += kRobustnessStride)
    for (uint8_t v : {uint8_t{0x00}, uint8_t{0xff}, static_cast<uint8_t>(s[i] + 0x35)}) {
      if (v == s[i]) continue;
      std::vector<uint8_t> c = s;
      c[i] = v;
      check_corrupted(c, budget, tally, "byte " + std::to_string(i) + " = " + std::to_string(v));
      if (HasFatalFailure()) return;
    }
  std::printf("[ result   ] %zu byte replacements: %zu rejected, at most %llu cycles\n", tally.cases, tally.rejected,
              static_cast<unsigned long long>(tally.max_cycles));
}

// Differential testing: streams the encoder never writes (the stress generator's legal extremes with
// fresh seeds) and damaged conformance vectors, decoded by both models; any disagreement in status or
// output stops the test at the first one, named field by field.
namespace {
std::vector<uint8_t> mutate(std::vector<uint8_t> s, std::mt19937_64& rng, std::string& what) {
  const size_t at = s.empty() ? 0 : rng() % s.size();
  switch (rng() % 5) {
    case 0:
      what = "truncate to " + std::to_string(at);
      s.resize(at);
      break;
    case 1:
      what = "xor byte " + std::to_string(at);
      if (!s.empty()) s[at] ^= static_cast<uint8_t>(1 + rng() % 255);
      break;
    case 2:
      what = "insert a byte at " + std::to_string(at);
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), static_cast<uint8_t>(rng()));
      break;
    case 3:
      what = "delete byte " + std::to_string(at);
      if (!s.empty()) s.erase(s.begin() + static_cast<std::ptrdiff_t>(at));
      break;
    default: {
      const size_t n = 1 + rng() % 16;
      what = "randomise " + std::to_string(n) + " bytes from " + std::to_string(at);
      for (size_t i = at; i < at + n && i < s.size(); ++i) s[i] = static_cast<uint8_t>(rng());
      break;
    }
  }
  return s;
}
}  // namespace

TEST(HLS_SUITE(Differential), FreshStressStreamsAndTheirMutationsEndLikeTheCModel) {
  const uint64_t seed = famc::test::test_seed();
  std::mt19937_64 rng(seed);
  RobustnessTally valid, damaged;
  for (famc::vectors::StressSpec spec : famc::vectors::stress_suite()) {
    spec.seed = rng();
    spec.entropy_coder = static_cast<uint8_t>(2 + rng() % 2);
    const std::vector<uint8_t> s = famc::vectors::generate_stress_vector(spec).stream;
    const std::string what = spec.name + " with seed " + std::to_string(spec.seed) + " " + famc::test::seed_note(seed);
    const HlsRun intact = decode_hls(s);
    const uint64_t budget = budget_for(intact.report.cycles);
    check_corrupted(s, budget, valid, what);
    if (HasFatalFailure()) return;
    for (int m = 0; m < 40; ++m) {
      std::string how;
      const std::vector<uint8_t> c = mutate(s, rng, how);
      check_corrupted(c, budget, damaged, what + ", " + how);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_EQ(valid.rejected, 0u) << "a stress stream the C model or the HLS model rejects";
  std::printf("[ result   ] %zu fresh stress streams and %zu mutations (%zu rejected): 0 disagreements, at most %llu "
              "cycles\n",
              valid.cases, damaged.cases, damaged.rejected, static_cast<unsigned long long>(damaged.max_cycles));
}

TEST(HLS_SUITE(Differential), MutatedConformanceVectorsEndLikeTheCModel) {
  const std::string dir = FAMC_VECTORS_DIR;
  const nlohmann::json m = famc::test::suite_manifest();
  const uint64_t seed = famc::test::test_seed();
  std::mt19937_64 rng(seed);
  RobustnessTally tally;
  size_t streams = 0;
  for (const auto& v : m["vectors"]) {
    const std::string name = v["name"].get<std::string>();
    const std::vector<uint8_t> s = read_file(dir + "/" + name + "/stream.famc");
    ASSERT_FALSE(s.empty()) << name;
    ++streams;
    const HlsRun intact = decode_hls(s);
    const uint64_t budget = budget_for(intact.report.cycles);
    for (int i = 0; i < 40; ++i) {
      std::string how;
      const std::vector<uint8_t> c = mutate(s, rng, how);
      check_corrupted(c, budget, tally, name + ", " + how + " " + famc::test::seed_note(seed));
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(streams, 20u);
  std::printf("[ result   ] %zu mutations of %zu vectors (%zu rejected): 0 disagreements, at most %llu cycles\n",
              tally.cases, streams, tally.rejected, static_cast<unsigned long long>(tally.max_cycles));
}

TEST(HLS_SUITE(Robustness), AHugeDeclaredStreamThatEndsEarlyCostsWhatItHolds) {
  // 41 bytes declaring V = 2815, T = 11 and 262656 P frames, cut in the I mesh (an input of
  // fuzz_hls_differential): the testbench's collector grows with the words that arrive, so the stream
  // costs what it holds, not the (F + 1) x V positions (4.4 GB) its header declares.
  const std::vector<uint8_t> s = {0x46, 0x41, 0x4d, 0x43, 0x01, 0x03, 0x04, 0x03, 0x02, 0x04, 0x00, 0x00, 0xff, 0x0a, 0x00, 0x00, 0x00, 0x0b, 0x00, 0x00, 0x00, 0x02, 0x04, 0x00, 0x00, 0x0a, 0x00, 0x00, 0x00, 0x0b, 0x00, 0x00, 0x00, 0xfb, 0x3d, 0x0c, 0x41, 0x67, 0x56, 0x7d, 0x09};
  uint32_t V, T, F;
  famc_hls::peek_header(s.data(), s.size(), V, T, F);
  ASSERT_EQ(F, 262656u);
  RobustnessTally tally;
  check_corrupted(s, budget_for(0), tally, "41-byte stream");
  const HlsRun run = decode_hls(s);
  EXPECT_EQ(run.out.code, static_cast<uint32_t>(famc::StatusCode::truncated));
  EXPECT_LE(run.out.pos.capacity() * sizeof(uint16_t) + run.out.tri.capacity() * 12 + run.out.perm.capacity() * 4,
            size_t{1} << 20) << "output buffers sized from the header, not from the words received";
}

TEST(HLS_SUITE(Top), TheSynthesisTopDecodesInHlsCSimulationOrder) {
  // famc_hls_decode_top runs its four processes one after the other (HLS C simulation of a DATAFLOW
  // region), so its FIFOs must hold a whole stream: the small synthetic streams fit in 8192 words.
  static famc_hls::Stream<famc_hls::InByte, 8192> in;
  static famc_hls::Stream<famc_hls::OutToken, 16384> out;
  for (size_t i : {size_t{0}, size_t{3}, size_t{5}}) {
    const Encoded& e = synthetic()[i];
    const Reference ref = decode_reference(e.bytes, false);
    in.reset();
    out.reset();
    for (uint8_t b : e.bytes) in.write({b, false});
    in.write({0, true});
    famc_hls::StatusOut status;
    famc_hls::famc_hls_decode_top<8192, 8192, 8192>(in, out, status);
    Decoded d;
    famc_hls::Collector sink(d);
    ASSERT_LT(out.size(), 16384) << e.name << ": output FIFO overflowed";
    while (!out.empty()) sink.on_token(out.read());
    d.code = static_cast<uint32_t>(status.code);
    EXPECT_EQ(first_divergence(ref.out, d), "") << e.name;
    EXPECT_EQ(d.code, 0u) << e.name;
  }
}

TEST(HLS_SUITE(Vectors), EveryVectorReproducesItsOutputAndStageDumps) {
  const std::string dir = FAMC_VECTORS_DIR;
  const nlohmann::json m = famc::test::suite_manifest();
  size_t vectors = 0, stage_files = 0;
  for (const auto& v : m.at("vectors")) {
    const std::string name = v.at("name");
    const std::string vdir = dir + "/" + name + "/";
    const std::vector<uint8_t> stream = read_file(vdir + "stream.famc");
    ASSERT_FALSE(stream.empty()) << name;
    famc_hls::StageDumper dumper;
    Decoded out;
    famc_hls::Collector sink(out);
    famc_hls::Decoder& dec = shared_decoder();
    dec.set_probe(&dumper);
    const famc_hls::DecodeReport r = dec.decode(stream.data(), stream.size(), sink);
    dec.set_probe(nullptr);
    const int coder = v.at("header").at("entropy_coder");
    if (coder != 2 && coder != 3) {  // decoded by the C model only
      EXPECT_EQ(static_cast<unsigned>(r.status.code), famc_hls::to_word(famc::StatusCode::unsupported_version)) << name;
      continue;
    }
    ASSERT_TRUE(r.ok()) << name << ": " << famc_hls::status_code_name(r.status.code) << " ("
                        << famc_hls::error_message(r.status.error) << ")";
    const std::vector<uint8_t> bytes = out.position_bytes();
    EXPECT_EQ(famc::test::md5_hex(bytes), v.at("output_md5").get<std::string>()) << name;
    EXPECT_TRUE(bytes == read_file(vdir + "output.bin")) << name << ": output.bin differs";
    for (int st = 0; st < famc_hls::kNumDumpStages; ++st) {
      const auto stage = static_cast<famc_hls::DumpStage>(st);
      const std::string file = std::string(famc_hls::dump_stage_name(stage)) + ".txt";
      const std::vector<uint8_t> golden = read_file(vdir + file);
      ASSERT_FALSE(golden.empty()) << name << ": " << file << " missing";
      EXPECT_EQ(famc_hls::first_line_difference(dumper.text(stage), std::string(golden.begin(), golden.end())), "")
          << name << "/" << file;
      ++stage_files;
    }
    ++vectors;
  }
  std::printf("[ result   ] %zu vectors: output md5 and %zu stage dumps identical to the golden files\n", vectors,
              stage_files);
}

TEST(HLS_SUITE(Vectors), EveryErrorVectorEndsWithItsErrorAndMessage) {
  const std::string dir = FAMC_VECTORS_DIR;
  const nlohmann::json m = famc::test::suite_manifest();
  size_t n = 0, adjusted = 0;
  uint64_t max_cycles = 0;
  for (const auto& v : m.at("error_vectors")) {
    const std::string name = v.at("name");
    const std::vector<uint8_t> stream = read_file(dir + "/" + v.at("folder").get<std::string>() + "/stream.famc");
    const Reference ref = decode_reference(stream, false);
    const HlsRun run = decode_hls(stream, Depths::standard, nullptr, budget_for(50000));
    ASSERT_FALSE(run.report.deadlock || run.report.watchdog) << name;
    const uint32_t want = expected_code(stream, ref);
    EXPECT_EQ(std::string(famc_hls::status_code_name(run.out.code)),
              want == ref.out.code ? v.at("expected_error").get<std::string>() : famc_hls::status_code_name(want))
        << name;
    if (want == ref.out.code) {
      EXPECT_EQ(std::string(famc_hls::error_message(run.out.error)), v.at("check").get<std::string>()) << name;
    } else {
      ++adjusted;
    }
    if (run.report.cycles > max_cycles) max_cycles = run.report.cycles;
    ++n;
  }
  std::printf("[ result   ] %zu error vectors: each ends with its expected error code and message (%zu above this "
              "decoder's limits: hw_limit / unsupported_version), at most %llu cycles\n",
              n, adjusted, static_cast<unsigned long long>(max_cycles));
}

// The model's status as an error.txt (famc_hls::error_txt: the code, the message and "check ID position
// unknown") passes `famc verify` on every error vector the model does not refuse by its own limits:
// verify holds it to the code and the first failing check's id (docs/conformance.md). Control: the
// same line naming another vector's check fails.
TEST(HLS_SUITE(Vectors), EveryErrorVectorsErrorTxtPassesVerify) {
  const std::string dir = FAMC_VECTORS_DIR;
  // a folder of this test suite's own: both variants (HlsStdint, HlsScdt) run at once under ctest -j
  const std::filesystem::path cand =
      std::filesystem::path(testing::TempDir()) /
      (std::string("famc_hls_error_txt_") + testing::UnitTest::GetInstance()->current_test_info()->test_suite_name());
  const nlohmann::json m = famc::test::suite_manifest();
  size_t passed = 0, controls = 0;
  std::string other_id;  // the previous vector's check, when it differs
  for (const auto& v : m.at("error_vectors")) {
    const std::string golden = dir + "/" + v.at("folder").get<std::string>();
    const std::vector<uint8_t> stream = read_file(golden + "/stream.famc");
    const HlsRun run = decode_hls(stream, Depths::standard, nullptr, budget_for(50000));
    const Reference ref = decode_reference(stream, false);
    if (expected_code(stream, ref) != ref.out.code) continue;  // refused by this decoder's limits (the test above)
    std::filesystem::remove_all(cand);
    std::filesystem::create_directories(cand);
    auto verdict = [&](const std::string& text) {
      std::FILE* f = std::fopen((cand / "error.txt").c_str(), "wb");
      std::fwrite(text.data(), 1, text.size(), f);
      std::fclose(f);
      return famc::vectors::verify_vector(golden, cand.string());
    };
    const std::string txt = famc_hls::error_txt(run.out);
    const famc::vectors::VerifyResult r = verdict(txt);
    EXPECT_TRUE(r.match()) << v.at("name") << ": " << txt << (r.first_divergence() ? r.first_divergence()->divergence : "");
    passed += r.match();
    const std::string id = v.at("check_id");
    if (!other_id.empty() && other_id != id) {
      const std::string wrong = txt.substr(0, txt.find("check ")) + "check " + other_id + " position unknown\n";
      const famc::vectors::VerifyResult w = verdict(wrong);
      EXPECT_FALSE(w.match()) << v.at("name") << ": " << wrong;
      if (w.first_divergence()) {
        EXPECT_NE(w.first_divergence()->divergence.find("not the first failing check"), std::string::npos)
            << w.first_divergence()->divergence;
      }
      ++controls;
    }
    other_id = id;
  }
  std::filesystem::remove_all(cand);
  EXPECT_GT(passed, 150u);
  std::printf("[ result   ] %zu error vectors: the model's error.txt passes famc verify (code and check id); %zu "
              "with another vector's check id fail\n", passed, controls);
}
