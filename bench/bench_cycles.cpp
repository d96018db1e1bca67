// bench_cycles: how much faster famc cycles' estimator (cmodel/cycles) is than the RTL simulation it
// is exact against (rtl_sim/, Verilated), and what it takes on the 42 000-vertex class the RTL's
// hardware profile refuses. Plain program, prints Markdown tables (bench/README.md).
//
//  1. The demo stream (the bundled chicken excerpt at Q 8, as scripts/demo encodes it) and the frozen
//     streams, in the standard and the fast configuration: the RTL's cycles and the estimate's (they
//     must be equal: the program fails otherwise), the RTL simulation's time (the faster of two runs),
//     the estimate's (the fastest of the runs in about a second; on every core, and on 1 thread) and
//     their ratios; beside them the
//     golden decoder's plain decode of the stream (no observer, 1 thread), for scale: the estimate
//     parses the stream with the golden decoder (its parse trace, without the output stage).
//  2. dance tiled 6 times (42 366 vertices), 48 frames, encoded at Q 8: the encode time, the
//     estimate's time, its cycles and what a decoder would need (the RTL refuses it: hw_num_vertices).
//
// Usage: bench_cycles [--skip-tiled]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cycles/arch_config.h"
#include "common/byte_source.h"
#include "codec/parallel_decode.h"
#include "cycles/cycle_model.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "famc_hls_output.h"
#include "famc_rtl_decoder.h"
#include "io/mesh_io.h"
#include "tiling.h"
#include "vectors/suite.h"

namespace {

using Clock = std::chrono::steady_clock;
using ull = unsigned long long;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Discards the decoded words (the cycles are what is measured).
class NullSink : public famc_hls::OutputSink {
 public:
  void on_token(const famc_hls::OutToken&) override {}
};

struct Stream {
  std::string name;
  std::vector<uint8_t> bytes;
};

// The fastest of `f`'s runs in about `budget` seconds (at least `min_runs`).
template <class F>
double fastest_seconds(F&& f, int min_runs, double budget) {
  double best = 1e300, spent = 0;
  for (int run = 0; run < min_runs || spent < budget; ++run) {
    const Clock::time_point t0 = Clock::now();
    f();
    const double t = seconds_since(t0);
    best = std::min(best, t);
    spent += t;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  bool skip_tiled = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--skip-tiled") == 0) {
      skip_tiled = true;
    } else {
      std::fprintf(stderr, "usage: bench_cycles [--skip-tiled]\n");
      return 2;
    }
  }
  std::vector<Stream> streams;
  if (std::strlen(FAMC_BENCH_EXCERPT_FRAMES) > 0) {
    famc::EncoderConfig cfg;
    cfg.quant_bits = 8;
    streams.push_back({"demo", famc::encode_animation(famc::read_animation(FAMC_BENCH_EXCERPT_FRAMES), cfg).stream});
  }
  for (const char* name : {"chicken6_q16_k8_seg1", "chicken9_q6_k4_seg4_g12", "chicken12_q10_k1_seg8_reorder"})
    streams.push_back({name, famc::vectors::read_file_bytes(std::string(FAMC_BENCH_FROZEN_DIR) + "/" + name + ".famc")});

  const std::unique_ptr<famc_rtl::Decoder> rtl = famc_rtl::make_decoder("famc");
  std::printf("## famc cycles against the RTL simulation (%s)\n\n", rtl->description());
  std::printf("estimate on %u threads (every core) and on 1 thread; golden decode: decode_stream without an observer, "
              "1 thread\n\n",
              famc::default_decode_threads());
  std::printf("| stream | configuration | cycles (RTL = estimate) | RTL simulation | estimate | ratio | estimate, 1 thread "
              "| ratio | golden decode | RTL / decode |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  bool exact = true;
  double worst_ratio = 1e300;
  for (const Stream& s : streams) {
    for (const char* config : {"standard", "fast"}) {
      famc::cycles::ArchConfig a;
      famc::cycles::preset(config, a);
      famc_rtl::RunOptions opt;
      opt.arch = a;
      NullSink sink;
      famc_rtl::Report r;
      const double rtl_s = fastest_seconds([&] { r = rtl->decode(s.bytes.data(), s.bytes.size(), sink, opt); }, 2, 0);
      famc::cycles::Estimate e, e1;
      const double est_s =
          fastest_seconds([&] { e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a); }, 3, 1.0);
      const double est1_s =
          fastest_seconds([&] { e1 = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a, 1); }, 3, 1.0);
      const double decode_s = fastest_seconds(
          [&] {
            famc::MemoryByteSource src(s.bytes.data(), s.bytes.size());
            famc::DecoderSink discard;
            famc::decode_stream(src, discard);
          },
          3, 1.0);
      if (e.cycles != r.cycles || e1.cycles != r.cycles) exact = false;
      worst_ratio = std::min(worst_ratio, rtl_s / est_s);
      std::printf("| %s | %s | %llu%s | %.3f s | %.1f ms | %.0fx | %.1f ms | %.0fx | %.1f ms | %.0fx |\n", s.name.c_str(),
                  config, (ull)r.cycles,
                  e.cycles == r.cycles && e1.cycles == r.cycles ? "" : " (an estimate differs!)", rtl_s, 1e3 * est_s,
                  rtl_s / est_s, 1e3 * est1_s, rtl_s / est1_s, 1e3 * decode_s, rtl_s / decode_s);
    }
  }
  std::printf("\nslowest ratio: the estimate is %.0fx faster than the RTL simulation\n", worst_ratio);

  if (!skip_tiled && std::strlen(FAMC_BENCH_DANCE_DIR) > 0) {
    const famc::AnimatedMesh dance = famc::read_animation(FAMC_BENCH_DANCE_DIR);
    const famc::AnimatedMesh big = famc::tiled(dance, 6, 48);
    famc::EncoderConfig cfg;
    cfg.quant_bits = 8;
    Clock::time_point t0 = Clock::now();
    const Stream s{"dance x6", famc::encode_animation(big, cfg).stream};
    const double enc_s = seconds_since(t0);
    std::printf("\n## The 42 000-vertex class: dance tiled 6 times, %u vertices, %zu frames, Q 8 (%zu bytes, encoded in "
                "%.1f s)\n\n",
                big.num_vertices, big.frames.size(), s.bytes.size(), enc_s);
    std::printf("| configuration | cycles | estimate | memory bits needed | above the profile |\n|---|---:|---:|---:|---|\n");
    for (const char* config : {"standard", "fast"}) {
      famc::cycles::ArchConfig a;
      famc::cycles::preset(config, a);
      t0 = Clock::now();
      const famc::cycles::Estimate e = famc::cycles::estimate(s.bytes.data(), s.bytes.size(), a);
      const double est_s = seconds_since(t0);
      std::string above;
      for (const std::string& x : e.needs.above_profile) above += (above.empty() ? "" : "; ") + x;
      std::printf("| %s | %llu | %.2f s | %llu | %s |\n", config, (ull)e.cycles, est_s, (ull)e.needs.memory_bits,
                  e.status.ok() ? above.c_str() : e.status.message);
    }
    famc_rtl::RunOptions opt;
    NullSink sink;
    const famc_rtl::Report r = rtl->decode(s.bytes.data(), s.bytes.size(), sink, opt);
    std::printf("\nthe RTL: %s (%s)\n", famc_hls::status_code_name(r.status.code), famc_hls::error_message(r.status.error));
  }
  if (!exact) {
    std::printf("\nFAILED: an estimate differs from the RTL's cycles\n");
    return 1;
  }
  return 0;
}
