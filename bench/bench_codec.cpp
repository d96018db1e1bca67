// Whole-codec throughput on real sequences (chicken, dance) at Q = 8 and 12, K = 16 clusters, the other
// EncoderConfig fields at their defaults.
//
//   decode/<seq>_Q<q>/threads:T: the whole stream decoded from memory (MemoryByteSource, no file I/O)
//     into a sink that only touches the output (xor of every decoded coordinate): with decode_stream
//     (T = 1, the baseline) and with decode_stream_parallel on T = 2 threads (and on every core when
//     there are more), interleaved in one process; the ratio to T = 1 is printed at the end
//     (bench/ratio_report.h). Wall time and the process's CPU time; the rates are per wall second.
//     The stream is encoded once, outside the timed loop, and cached. Counters:
//       vframes  vertex-frames decoded per second: V * (F + 1) per iteration (the I mesh counted)
//       Mbins    CABAC bins per second, in millions: EncodeResult::stats.regular_bins + bypass_bins
//                (all sections: I mesh, skinning, segments) per iteration
//       bytes, bins_total, bpvf: stream size, bins per stream, stream bits per vertex-frame (constants)
//   BM_Encode/<seq>/Q<q>/threads:<n>: one encode_animation of the whole sequence with one thread, then
//     one with n threads (Iterations(1), Repetitions(1): it is slow); the reported time is the n-thread
//     wall time (UseManualTime), the counters give both runs' wall and CPU seconds (process CPU time)
//     and their ratio (speedup = 1-thread wall / n-thread wall), measured in the same process one after
//     the other so that a noisy shared machine still gives a comparable figure; the two streams must be
//     equal. The rate counters are over the n-thread wall time. The machine (lscpu model name) is in
//     the context printed above the results (famc_machine).
//
// The sequences: bench/shared_sequences.h (--chicken=DIR, --dance=DIR); a sequence whose folder is
// absent or empty is skipped with SkipWithError.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "codec/parallel_decode.h"
#include "common/byte_source.h"
#include "dec/decoder.h"
#include "enc/encoder.h"
#include "machine.h"
#include "ratio_report.h"
#include "shared_sequences.h"
#include "touch_sink.h"

namespace famc {
namespace {

using bench::EncodedSequence;
using bench::TouchSink;

void set_counters(benchmark::State& state, const EncodedSequence& e) {
  const double it = static_cast<double>(state.iterations());
  const double vf = double(e.vertices) * e.frames;
  const double bins = double(e.stats.regular_bins + e.stats.bypass_bins);
  state.counters["vframes"] = benchmark::Counter(vf * it, benchmark::Counter::kIsRate);
  state.counters["Mbins"] = benchmark::Counter(bins * it / 1e6, benchmark::Counter::kIsRate);
  state.counters["bytes"] = benchmark::Counter(double(e.stream.size()));
  state.counters["bins_total"] = benchmark::Counter(bins);
  state.counters["bpvf"] = benchmark::Counter(8.0 * double(e.stream.size()) / vf);
}

// threads 1: decode_stream on this thread; more: decode_stream_parallel (the CPU time is the process's).
void BM_Decode(benchmark::State& state, const std::string& seq, int q, unsigned threads) {
  std::string why;
  const EncodedSequence* e = bench::encoded_sequence(seq, q, why);
  if (!e) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  for (auto _ : state) {
    MemoryByteSource src(e->stream.data(), e->stream.size());
    TouchSink sink;
    const Status st = threads == 1 ? decode_stream(src, sink) : decode_stream_parallel(src, sink, threads);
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
  const AnimatedMesh* m = bench::sequence_mesh(seq, why);
  if (!m) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  const uint32_t threads = static_cast<uint32_t>(state.range(0));
  const EncoderConfig cfg = bench::sequence_config(q);
  EncodedSequence e;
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
  using namespace famc;
  const std::vector<char*> args = bench::take_sequence_flags(argc, argv);
  // One thread (the baseline), two, and every core when there are more.
  std::vector<unsigned> thread_counts = {1, 2};
  if (default_decode_threads() > 2) thread_counts.push_back(default_decode_threads());
  for (const char* seq : {"chicken", "dance"})
    for (int q : {8, 12})
      for (unsigned threads : thread_counts) {
        const std::string name = "decode/" + std::string(seq) + "_Q" + std::to_string(q) + "/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), BM_Decode, std::string(seq), q, threads)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(0.5)
            ->MeasureProcessCPUTime()
            ->UseRealTime();
      }
  for (const char* seq : {"chicken", "dance"})
    for (int q : {8, 12}) {
      const std::string suffix = std::string(seq) + "/Q" + std::to_string(q);
      benchmark::RegisterBenchmark(("BM_Encode/" + suffix).c_str(), BM_Encode, std::string(seq), q)
          ->ArgName("threads")
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime()
          ->Iterations(1)
          ->Repetitions(1);
    }
  benchmark::AddCustomContext("famc_machine", bench::machine_description());
  return bench::run_with_ratios(args, "threads:1");
}
