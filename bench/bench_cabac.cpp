// CABAC engine throughput. Each decoder figure is measured for the golden decoder's engine ("fast",
// common/cabac_decoder.h) and for the reference engine ("ref", common/cabac_decoder_ref.h, reading a
// byte source one byte at a time) in the same process, interleaved, and their ratio is printed at the
// end (bench/ratio_report.h). Counters: Mbins = millions of bins per CPU second.
//
//   decode/regular_heavy/*, decode/bypass_heavy/*: 2^20 synthetic bins from 16 skewed contexts with
//     5 % or 80 % bypass bins;
//   replay/<seq>_Q<q>/*: the bins of a shared sequence's stream (encoded as in bench_codec), replayed:
//     every section's bytes with its recorded bin kinds and contexts, so that the engine alone sees
//     the real mix of contexts, probabilities and bypass bins (the syntax decoding around it is not
//     run). Skipped when the sequence is absent (--chicken=DIR, --dance=DIR).
//   encode/*: the writer and the rate estimator (no baseline).
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "common/cabac_decoder.h"
#include "common/cabac_decoder_ref.h"
#include "common/cabac_encoder.h"
#include "dec/decoder.h"
#include "ratio_report.h"
#include "shared_sequences.h"

namespace famc {
namespace {

constexpr int kContexts = 16;
constexpr size_t kBins = 1 << 20;

// The two engines on a segment's bytes.
struct FastEngine {
  FastEngine(const uint8_t* data, size_t size) : dec(data, size) {}
  CabacDecoder dec;
};
struct RefEngine {
  RefEngine(const uint8_t* data, size_t size) : src(data, size), dec(src) {}
  MemoryByteSource src;
  CabacDecoderRef dec;
};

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

void set_rate(benchmark::State& state, double bins) {
  state.counters["Mbins"] =
      benchmark::Counter(bins * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

template <class Engine>
void BM_Decode(benchmark::State& state, double bypass_share) {
  const Stream s = make_stream(bypass_share);
  for (auto _ : state) {
    Engine e(s.coded.data(), s.coded.size());
    ContextModel ctx[kContexts] = {};
    unsigned acc = 0;
    for (size_t i = 0; i < kBins; ++i)
      acc += s.kinds[i] ? e.dec.decode_bypass() : e.dec.decode_decision(ctx[s.ctx[i]]);
    acc += e.dec.decode_terminate();
    benchmark::DoNotOptimize(acc);
    if (!e.dec.ok()) state.SkipWithError("decode failed");
  }
  set_rate(state, kBins);
}

// --- Real bins ---------------------------------------------------------------------------------------

// The bins of a stream as the golden decoder decodes them: per CABAC section its bytes and its bins,
// each packed as ctx (global numbering, bits 0..8) | kind (bits 9..10) | value (bit 11).
struct RecordedBins {
  struct Section {
    uint64_t offset;
    uint32_t bytes;
    size_t first_bin = 0, num_bins = 0;
  };
  std::vector<Section> sections;
  std::vector<uint16_t> bins;
};

class BinRecorder final : public DecoderObserver {
 public:
  explicit BinRecorder(RecordedBins& r) : r_(r) {}
  void on_section(const SectionEvent& e) override {
    if (e.section != SectionKind::header) r_.sections.push_back({e.byte_offset, e.bytes, r_.bins.size()});
  }
  void on_bin(const BinEvent& b) override {
    const uint32_t ctx = b.kind == BinKind::regular ? static_cast<uint32_t>(b.ctx) : 511u;
    r_.bins.push_back(static_cast<uint16_t>(ctx | static_cast<uint32_t>(b.kind) << 9 | uint32_t{b.bin} << 11));
  }

 private:
  RecordedBins& r_;
};

// Decodes every section's bins with Engine; returns the number of bins that differ from the record.
template <class Engine>
size_t replay(const RecordedBins& r, const std::vector<uint8_t>& stream) {
  ContextModel ctx[kNumTracedContexts];
  size_t differ = 0;
  for (const RecordedBins::Section& s : r.sections) {
    for (ContextModel& c : ctx) c = ContextModel::from_init(kEquiprobableInit);  // every context, every section
    Engine e(stream.data() + s.offset, s.bytes);
    for (size_t i = s.first_bin; i < s.first_bin + s.num_bins; ++i) {
      const uint32_t b = r.bins[i];
      const uint32_t kind = b >> 9 & 3;
      const int bin = kind == 0 ? e.dec.decode_decision(ctx[b & 511]) : kind == 1 ? e.dec.decode_bypass()
                                                                                    : e.dec.decode_terminate();
      differ += static_cast<uint32_t>(bin) != (b >> 11);
    }
  }
  return differ;
}

const RecordedBins* recorded_bins(const std::string& seq, int q, const bench::EncodedSequence*& encoded, std::string& why) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<RecordedBins>> cache;
  encoded = bench::encoded_sequence(seq, q, why);
  if (!encoded) return nullptr;
  auto& r = cache[{seq, q}];
  if (!r) {
    r = std::make_unique<RecordedBins>();
    BinRecorder recorder(*r);
    MemoryByteSource src(encoded->stream.data(), encoded->stream.size());
    DecoderSink sink;
    const Status st = decode_stream(src, sink, &recorder);
    if (!st.ok()) why = st.message;
    for (size_t i = 0; i < r->sections.size(); ++i)
      r->sections[i].num_bins = (i + 1 < r->sections.size() ? r->sections[i + 1].first_bin : r->bins.size()) -
                                r->sections[i].first_bin;
  }
  return why.empty() ? r.get() : nullptr;
}

template <class Engine>
void BM_Replay(benchmark::State& state, const std::string& seq, int q) {
  std::string why;
  const bench::EncodedSequence* encoded = nullptr;
  const RecordedBins* r = recorded_bins(seq, q, encoded, why);
  if (r && replay<Engine>(*r, encoded->stream) != 0) why = "the replayed bins differ from the recorded ones";
  if (!why.empty()) {
    state.SkipWithError(why.c_str());
    for (auto _ : state) {}
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(replay<Engine>(*r, encoded->stream));
  set_rate(state, static_cast<double>(r->bins.size()));
  state.counters["bins_total"] = static_cast<double>(r->bins.size());
}

// --- Encoder -----------------------------------------------------------------------------------------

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
  set_rate(state, kBins);
}

}  // namespace
}  // namespace famc

int main(int argc, char** argv) {
  using namespace famc;
  const std::vector<char*> args = bench::take_sequence_flags(argc, argv);
  for (auto [name, share] : {std::pair<const char*, double>{"regular_heavy", 0.05}, {"bypass_heavy", 0.8}}) {
    const std::string group = std::string("decode/") + name;
    benchmark::RegisterBenchmark((group + "/ref").c_str(), BM_Decode<RefEngine>, share)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((group + "/fast").c_str(), BM_Decode<FastEngine>, share)->Unit(benchmark::kMillisecond);
  }
  for (auto [seq, q] : {std::pair<const char*, int>{"chicken", 8}, {"dance", 12}}) {
    const std::string group = std::string("replay/") + seq + "_Q" + std::to_string(q);
    benchmark::RegisterBenchmark((group + "/ref").c_str(), BM_Replay<RefEngine>, std::string(seq), q)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((group + "/fast").c_str(), BM_Replay<FastEngine>, std::string(seq), q)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("encode/writer_regular_heavy", BM_Encode<CabacWriter>, 0.05)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("encode/writer_bypass_heavy", BM_Encode<CabacWriter>, 0.8)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("encode/estimator_regular_heavy", BM_Encode<CabacRateEstimator>, 0.05)
      ->Unit(benchmark::kMillisecond);
  return bench::run_with_ratios(args, "ref");
}
