// Whole-codec throughput on real sequences (chicken, dance) at Q = 8 and 12, K = 16 clusters, the other
// EncoderConfig fields at their defaults.
//
//   BM_Decode/<seq>/Q<q>: decode_stream of the whole stream from memory (MemoryByteSource, no file I/O)
//     into a sink that only touches the output (xor of every decoded coordinate). The stream is encoded
//     once, outside the timed loop, and cached. Counters:
//       vframes  vertex-frames decoded per second: V * (F + 1) per iteration (the I mesh counted)
//       Mbins    CABAC bins per second, in millions: EncodeResult::stats.regular_bins + bypass_bins
//                (all sections: I mesh, skinning, segments) per iteration
//       bytes, bins_total, bpvf: stream size, bins per stream, stream bits per vertex-frame (constants)
//   BM_Encode/<seq>/Q<q>/threads:<n>: one encode_animation of the whole sequence with one thread, then
//     one with n threads (Iterations(1): it is slow); the reported time is the n-thread wall time
//     (UseManualTime), the counters give both runs' wall and CPU seconds (process CPU time) and their
//     ratio (speedup = 1-thread wall / n-thread wall), measured in the same process one after the other
//     so that a noisy shared machine still gives a comparable figure; the two streams must be equal.
//     The rate counters are over the n-thread wall time. The machine (lscpu model name) is in the
//     context printed above the results.
//
// The sequence folders come from compile definitions (bench/CMakeLists.txt unpacks them at configure
// time) and can be overridden on the command line with --chicken=DIR and --dance=DIR; a sequence whose
// folder is absent or empty is skipped with SkipWithError.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/byte_source.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "io/mesh_io.h"
#include "machine.h"
#include "touch_sink.h"

#ifndef FAMC_BENCH_CHICKEN_DIR
#define FAMC_BENCH_CHICKEN_DIR ""
#endif
#ifndef FAMC_BENCH_DANCE_DIR
#define FAMC_BENCH_DANCE_DIR ""
#endif

namespace famc {
namespace {

constexpr uint32_t kClusters = 16;

std::map<std::string, std::string>& folders() {
  static std::map<std::string, std::string> f = {{"chicken", FAMC_BENCH_CHICKEN_DIR},
                                                 {"dance", FAMC_BENCH_DANCE_DIR}};
  return f;
}

// The mesh of a sequence, read once (nullptr when its folder is absent).
const AnimatedMesh* mesh_of(const std::string& seq, std::string& why) {
  static std::map<std::string, std::unique_ptr<AnimatedMesh>> cache;
  static std::map<std::string, std::string> reasons;
  auto it = cache.find(seq);
  if (it != cache.end()) {
    if (!it->second) why = reasons[seq];
    return it->second.get();
  }
  const std::string& dir = folders()[seq];
  std::unique_ptr<AnimatedMesh> m;
  std::error_code ec;
  if (!dir.empty() && std::filesystem::is_directory(dir, ec)) {
    try {
      m = std::make_unique<AnimatedMesh>(read_animation(dir));
    } catch (const std::exception& e) {
      why = std::string("cannot read '") + dir + "': " + e.what();
    }
  } else {
    why = "data for '" + seq + "' absent (folder '" + dir + "')";
  }
  if (!m) reasons[seq] = why;
  return (cache[seq] = std::move(m)).get();
}

EncoderConfig config_for(int q) {
  EncoderConfig c;
  c.quant_bits = q;
  c.clusters = kClusters;
  return c;
}

struct Encoded {
  std::vector<uint8_t> stream;
  EncodeStats stats;
  uint32_t vertices = 0, frames = 0;  // frames including the I mesh
};

// The stream of (seq, q), encoded once and cached (the reconstruction is dropped).
const Encoded* encoded_of(const std::string& seq, int q, std::string& why) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<Encoded>> cache;
  auto key = std::make_pair(seq, q);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second.get();
  const AnimatedMesh* m = mesh_of(seq, why);
  if (!m) return nullptr;
  auto e = std::make_unique<Encoded>();
  EncodeResult r = encode_animation(*m, config_for(q));
  e->stream = std::move(r.stream);
  e->stats = r.stats;
  e->vertices = m->num_vertices;
  e->frames = static_cast<uint32_t>(m->frames.size());
  return (cache[key] = std::move(e)).get();
}

using bench::TouchSink;

void set_counters(benchmark::State& state, const Encoded& e) {
  const double it = static_cast<double>(state.iterations());
  const double vf = double(e.vertices) * e.frames;
  const double bins = double(e.stats.regular_bins + e.stats.bypass_bins);
  state.counters["vframes"] = benchmark::Counter(vf * it, benchmark::Counter::kIsRate);
  state.counters["Mbins"] = benchmark::Counter(bins * it / 1e6, benchmark::Counter::kIsRate);
  state.counters["bytes"] = benchmark::Counter(double(e.stream.size()));
  state.counters["bins_total"] = benchmark::Counter(bins);
  state.counters["bpvf"] = benchmark::Counter(8.0 * double(e.stream.size()) / vf);
}

void BM_Decode(benchmark::State& state, const std::string& seq, int q) {
  std::string why;
  const Encoded* e = encoded_of(seq, q, why);
  if (!e) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  for (auto _ : state) {
    MemoryByteSource src(e->stream.data(), e->stream.size());
    TouchSink sink;
    const Status st = decode_stream(src, sink);
    benchmark::DoNotOptimize(sink.acc);
    if (!st.ok()) {
      state.SkipWithError(st.message);
      break;
    }
  }
  set_counters(state, *e);
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// One encode with `threads` threads: its wall and process CPU seconds.
EncodeResult timed_encode(const AnimatedMesh& m, EncoderConfig cfg, uint32_t threads, double& wall, double& cpu) {
  cfg.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  EncodeResult r = encode_animation(m, cfg);
  cpu = process_cpu_seconds() - c0;
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void BM_Encode(benchmark::State& state, const std::string& seq, int q) {
  std::string why;
  const AnimatedMesh* m = mesh_of(seq, why);
  if (!m) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  const uint32_t threads = static_cast<uint32_t>(state.range(0));
  const EncoderConfig cfg = config_for(q);
  Encoded e;
  double wall1 = 0, cpu1 = 0, walln = 0, cpun = 0;
  for (auto _ : state) {
    const EncodeResult one = timed_encode(*m, cfg, 1, wall1, cpu1);
    EncodeResult r = timed_encode(*m, cfg, threads, walln, cpun);
    benchmark::DoNotOptimize(r.stream.data());
    state.SetIterationTime(walln);
    if (r.stream != one.stream) {
      state.SkipWithError("the stream depends on the thread count");
      break;
    }
    e.stream = std::move(r.stream);
    e.stats = r.stats;
  }
  e.vertices = m->num_vertices;
  e.frames = static_cast<uint32_t>(m->frames.size());
  set_counters(state, e);
  state.counters["wall_1t_s"] = wall1;
  state.counters["cpu_1t_s"] = cpu1;
  state.counters["wall_s"] = walln;
  state.counters["cpu_s"] = cpun;
  state.counters["speedup"] = walln > 0 ? wall1 / walln : 0;
  state.counters["K"] = e.stats.clusters;
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  // Our own flags first (--chicken=DIR, --dance=DIR); the rest goes to Google Benchmark.
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    bool ours = false;
    for (auto& [name, dir] : famc::folders()) {
      const std::string flag = "--" + name + "=";
      if (i > 0 && std::strncmp(argv[i], flag.c_str(), flag.size()) == 0) {
        dir = argv[i] + flag.size();
        ours = true;
      }
    }
    if (!ours) rest.push_back(argv[i]);
  }
  int rest_argc = static_cast<int>(rest.size());
  rest.push_back(nullptr);

  for (const char* seq : {"chicken", "dance"})
    for (int q : {8, 12}) {
      const std::string suffix = std::string(seq) + "/Q" + std::to_string(q);
      benchmark::RegisterBenchmark(("BM_Decode/" + suffix).c_str(), famc::BM_Decode, std::string(seq), q)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(2.0);
    }
  for (const char* seq : {"chicken", "dance"})
    for (int q : {8, 12}) {
      const std::string suffix = std::string(seq) + "/Q" + std::to_string(q);
      benchmark::RegisterBenchmark(("BM_Encode/" + suffix).c_str(), famc::BM_Encode, std::string(seq), q)
          ->ArgName("threads")
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime()
          ->Iterations(1);
    }

  benchmark::AddCustomContext("famc_machine", famc::bench::machine_description());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
