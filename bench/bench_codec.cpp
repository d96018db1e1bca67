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
//   BM_Encode/<seq>/Q<q>: one encode_animation of the whole sequence (Iterations(1): it is slow),
//     with the same counters over encode time.
//
// The sequences: bench/shared_sequences.h (--chicken=DIR, --dance=DIR); a sequence whose folder is
// absent or empty is skipped with SkipWithError.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "common/byte_source.h"
#include "dec/decoder.h"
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

void BM_Decode(benchmark::State& state, const std::string& seq, int q) {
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
    const Status st = decode_stream(src, sink);
    benchmark::DoNotOptimize(sink.acc);
    if (!st.ok()) {
      state.SkipWithError(st.message);
      break;
    }
  }
  set_counters(state, *e);
}

void BM_Encode(benchmark::State& state, const std::string& seq, int q) {
  std::string why;
  const AnimatedMesh* m = bench::sequence_mesh(seq, why);
  if (!m) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  const EncoderConfig cfg = bench::sequence_config(q);
  EncodedSequence e;
  for (auto _ : state) {
    EncodeResult r = encode_animation(*m, cfg);
    benchmark::DoNotOptimize(r.stream.data());
    state.PauseTiming();
    e.stream = std::move(r.stream);
    e.stats = r.stats;
    state.ResumeTiming();
  }
  e.vertices = m->num_vertices;
  e.frames = static_cast<uint32_t>(m->frames.size());
  set_counters(state, e);
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  // Our own flags first (--chicken=DIR, --dance=DIR); the rest goes to Google Benchmark.
  std::vector<char*> rest = famc::bench::take_sequence_flags(argc, argv);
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
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }

  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
