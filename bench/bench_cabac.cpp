// CABAC engine throughput: decoder Mbins/s on a regular-bin-heavy and a bypass-heavy stream, and
// encoder Mbins/s (writer and rate estimator). Counters report Mbins/s as "bins" per second.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "common/cabac_decoder.h"
#include "common/cabac_encoder.h"

namespace famc {
namespace {

constexpr int kContexts = 16;
constexpr size_t kBins = 1 << 20;

struct Stream {
  std::vector<uint8_t> kinds;  // 0 regular, 1 bypass
  std::vector<uint8_t> ctx;
  std::vector<uint8_t> bins;
  std::vector<uint8_t> coded;
};

// A mix like the FAMC residual syntax: regular bins from skewed contexts, and a share of bypass bins.
Stream make_stream(double bypass_share) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  Stream s;
  s.kinds.resize(kBins);
  s.ctx.resize(kBins);
  s.bins.resize(kBins);
  for (size_t i = 0; i < kBins; ++i) {
    s.kinds[i] = u(rng) < bypass_share;
    s.ctx[i] = static_cast<uint8_t>(rng() % kContexts);
    const double p1 = 0.03 + 0.06 * s.ctx[i];
    s.bins[i] = s.kinds[i] ? (rng() & 1) : u(rng) < p1;
  }
  CabacWriter w(s.coded);
  ContextModel ctx[kContexts] = {};
  for (size_t i = 0; i < kBins; ++i) {
    if (s.kinds[i]) w.encode_bypass(s.bins[i]);
    else w.encode_decision(ctx[s.ctx[i]], s.bins[i]);
  }
  w.encode_terminate(1);
  return s;
}

void set_rate(benchmark::State& state) {
  state.counters["Mbins"] = benchmark::Counter(
      static_cast<double>(kBins) * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

void BM_Decode(benchmark::State& state, double bypass_share) {
  const Stream s = make_stream(bypass_share);
  for (auto _ : state) {
    MemoryByteSource src(s.coded.data(), s.coded.size());
    CabacDecoder dec(src);
    ContextModel ctx[kContexts] = {};
    unsigned acc = 0;
    for (size_t i = 0; i < kBins; ++i)
      acc += s.kinds[i] ? dec.decode_bypass() : dec.decode_decision(ctx[s.ctx[i]]);
    acc += dec.decode_terminate();
    benchmark::DoNotOptimize(acc);
    if (!dec.ok()) state.SkipWithError("decode failed");
  }
  set_rate(state);
}

template <class Backend>
void BM_Encode(benchmark::State& state, double bypass_share) {
  const Stream s = make_stream(bypass_share);
  std::vector<uint8_t> out;
  out.reserve(s.coded.size() + 16);
  for (auto _ : state) {
    out.clear();
    Backend enc = [&] {
      if constexpr (std::is_same_v<Backend, CabacWriter>) return CabacWriter(out);
      else return CabacRateEstimator();
    }();
    ContextModel ctx[kContexts] = {};
    for (size_t i = 0; i < kBins; ++i) {
      if (s.kinds[i]) enc.encode_bypass(s.bins[i]);
      else enc.encode_decision(ctx[s.ctx[i]], s.bins[i]);
    }
    enc.encode_terminate(1);
    benchmark::DoNotOptimize(out.data());
  }
  set_rate(state);
}
void BM_EncodeWriter(benchmark::State& state, double bypass_share) { BM_Encode<CabacWriter>(state, bypass_share); }
void BM_EncodeEstimator(benchmark::State& state, double bypass_share) {
  BM_Encode<CabacRateEstimator>(state, bypass_share);
}

BENCHMARK_CAPTURE(BM_Decode, regular_heavy, 0.05)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Decode, bypass_heavy, 0.8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodeWriter, writer_regular_heavy, 0.05)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodeWriter, writer_bypass_heavy, 0.8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EncodeEstimator, estimator_regular_heavy, 0.05)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace famc

BENCHMARK_MAIN();
