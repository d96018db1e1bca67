// Binarizations: bin strings checked against the definitions of H.264 clause 9.3.2 written out by
// hand, encoder-to-decoder round trips over exhaustive small values and random large ones (every
// parameter at its extremes), and cost functions that match the writer and leave contexts alone.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>

#include "common/binarization.h"
#include "test_seed.h"

namespace famc {
namespace {

// A BinEncoder that records the bin string: '0'/'1' for regular bins, 'b'/'B' for bypass 0/1.
class BinRecorder final : public BinEncoder {
 public:
  void encode_decision(ContextModel& ctx, int bin) override {
    update_context(ctx, bin);
    s += bin ? '1' : '0';
  }
  void encode_bypass(int bin) override { s += bin ? 'B' : 'b'; }
  void encode_terminate(int bin) override { s += bin ? 'T' : 't'; }
  std::string s;
};

template <class F>
std::string bins_of(F&& encode) {
  BinRecorder r;
  encode(r);
  return r.s;
}

TEST(Binarization, BinStringsFollowTheDefinitions) {
  ContextModel c[2];
  BinContexts one{c, 1}, two{c, 2}, byp = BinContexts::bypass();
  // FL, LSB first: 6 = 110b in 4 bins -> 0,1,1,0
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_fl(e, one, 6, 4); }), "0110");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_fl(e, byp, 6, 4); }), "bBBb");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_unary(e, one, 3); }), "1110");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_unary(e, one, 0); }), "0");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_tu(e, one, 2, 3); }), "110");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_tu(e, one, 3, 3); }), "111");
  // EG0: 0 -> 0; 1 -> 10 0; 3 -> 11 0 00; 6 -> 11 0 11  (prefix ones, zero, k+prefix-length suffix)
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 0, 0); }), "b");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 1, 0); }), "Bbb");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 3, 0); }), "BBbbb");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 6, 0); }), "BBbBB");
  // EG3: 7 -> 0 111; 8 -> 10 0000; 9 -> 10 0001
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 7, 3); }), "bBBB");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 8, 3); }), "Bbbbbb");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_egk(e, 9, 3); }), "BbbbbB");
  // UEG0 with uCoff 14 (as coeff_abs_level_minus1 in H.264): 15 -> 14 ones, then EG0(1) = 100
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_uegk(e, one, {0, 14, false}, 15); }),
            std::string(14, '1') + "Bbb");
  // Signed UEG3 uCoff 9 (as mvd in H.264): -2 -> 110, sign 1
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_uegk(e, two, {3, 9, true}, -2); }), "110B");
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_uegk(e, two, {3, 9, true}, 0); }), "0");
  // Bit planes MSB to LSB: values {5, 2} in 3 planes -> plane2: 1 0, plane1: 0 1, plane0: 1 0
  const uint32_t v[2] = {5, 2};
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_bitplanes(e, one, v, 2, 3); }), "100110");
  // (symbol, run): 3 3 3 1 in FL(2) + UEG0(run-1): 3 -> "11", run 3 -> UEG0(2) "110"; 1 -> "10", run 1 -> "0"
  const uint32_t p[4] = {3, 3, 3, 1};
  EXPECT_EQ(bins_of([&](BinEncoder& e) { encode_symbol_runs(e, one, one, p, 4, 2); }), "11" "110" "10" "0");
}

TEST(Binarization, TwoPrefixContextsSplitFirstBinFromTheRest) {
  ContextModel c[2] = {ContextModel::from_init(64), ContextModel::from_init(64)};
  BinRecorder r;
  encode_uegk(r, BinContexts{c, 2}, {1, 16, false}, 5);  // 5 ones + 0: bin 0 on c[0], bins 1..5 on c[1]
  // c[0]: one MPS from state 0 -> state 1. c[1]: four MPS (0 -> 4), then the LPS 0 -> transIdxLPS[4] = 2.
  EXPECT_EQ(c[0], (ContextModel{1, 1}));
  EXPECT_EQ(c[1], (ContextModel{2, 1}));
}

// Encodes `values` with `enc_fn`, decodes with `dec_fn` and checks every value and the final status.
template <class Enc, class Dec>
void round_trip(const std::vector<int64_t>& values, Enc&& enc_fn, Dec&& dec_fn, const std::string& what) {
  ContextModel ectx[4], dctx[4];
  for (int i = 0; i < 4; ++i) ectx[i] = dctx[i] = ContextModel::from_init(static_cast<uint8_t>(40 + 20 * i));
  std::vector<uint8_t> data;
  {
    CabacWriter w(data);
    for (int64_t v : values) enc_fn(w, ectx, v);
    w.encode_terminate(1);
  }
  CabacDecoder dec(data.data(), data.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const int64_t got = dec_fn(dec, dctx);
    ASSERT_EQ(got, values[i]) << what << ": value " << i;
    ASSERT_TRUE(dec.ok()) << what << ": " << dec.status().message;
  }
  ASSERT_EQ(dec.decode_terminate(), 1) << what;
  dec.finish_segment();
  ASSERT_TRUE(dec.ok()) << what;
  for (int i = 0; i < 4; ++i) ASSERT_EQ(ectx[i], dctx[i]) << what << ": context " << i;
}

TEST(Binarization, RoundTripsExhaustiveSmallAndRandomLarge) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  const std::string note = test::seed_note(seed);
  auto random_u = [&](unsigned bits) {
    return bits == 0 ? 0 : static_cast<int64_t>(rng() >> (64 - bits));
  };

  for (unsigned nbits : {1u, 2u, 5u, 16u, 31u, 32u}) {
    std::vector<int64_t> v;
    for (int64_t x = 0; x < 64 && x < (int64_t{1} << nbits); ++x) v.push_back(x);
    for (int i = 0; i < 200; ++i) v.push_back(random_u(nbits));
    v.push_back((int64_t{1} << nbits) - 1);
    for (unsigned nctx : {0u, 1u, 4u}) {
      round_trip(
          v, [&](BinEncoder& e, ContextModel* c, int64_t x) { encode_fl(e, {c, nctx}, static_cast<uint32_t>(x), nbits); },
          [&](CabacDecoder& d, ContextModel* c) { return int64_t{decode_fl(d, {c, nctx}, nbits)}; },
          "FL nbits=" + std::to_string(nbits) + " nctx=" + std::to_string(nctx) + " " + note);
    }
  }
  {
    std::vector<int64_t> v;
    for (int64_t x = 0; x <= 300; ++x) v.push_back(x);
    round_trip(
        v, [&](BinEncoder& e, ContextModel* c, int64_t x) { encode_unary(e, {c, 3}, static_cast<uint32_t>(x)); },
        [&](CabacDecoder& d, ContextModel* c) { return int64_t{decode_unary(d, {c, 3}, 300)}; }, "U " + note);
    for (uint32_t cmax : {1u, 2u, 16u, 300u}) {
      std::vector<int64_t> t;
      for (int64_t x = 0; x <= cmax; ++x) t.push_back(x);
      round_trip(
          t, [&](BinEncoder& e, ContextModel* c, int64_t x) { encode_tu(e, {c, 2}, static_cast<uint32_t>(x), cmax); },
          [&](CabacDecoder& d, ContextModel* c) { return int64_t{decode_tu(d, {c, 2}, cmax)}; },
          "TU cMax=" + std::to_string(cmax) + " " + note);
    }
  }
  for (unsigned k : {0u, 1u, 3u, 8u, 16u, 31u}) {
    std::vector<int64_t> v;
    for (int64_t x = 0; x < 600; ++x) v.push_back(x);
    for (int i = 0; i < 300; ++i) v.push_back(random_u(1 + static_cast<unsigned>(rng() % 31)));
    v.push_back(int64_t{UINT32_MAX} - (int64_t{1} << k));  // the largest value EGk can carry in 32 bits
    round_trip(
        v, [&](BinEncoder& e, ContextModel*, int64_t x) { encode_egk(e, static_cast<uint32_t>(x), k); },
        [&](CabacDecoder& d, ContextModel*) { return int64_t{decode_egk(d, k)}; },
        "EGk k=" + std::to_string(k) + " " + note);
  }
  for (unsigned k : {0u, 1u, 4u, 8u}) {
    for (unsigned ucoff : {1u, 14u, 16u, 64u}) {
      for (unsigned nctx : {1u, 2u}) {
        for (bool is_signed : {false, true}) {
          const UegkParams p{k, ucoff, is_signed};
          std::vector<int64_t> v;
          for (int64_t x = 0; x < 200; ++x) v.push_back(is_signed && (x & 1) ? -x : x);
          for (int i = 0; i < 200; ++i) {
            int64_t x = random_u(1 + static_cast<unsigned>(rng() % 30));
            v.push_back(is_signed && (rng() & 1) ? -x : x);
          }
          v.push_back((int64_t{1} << 31) - 1);
          if (is_signed) v.push_back(-((int64_t{1} << 31) - 1));
          round_trip(
              v, [&](BinEncoder& e, ContextModel* c, int64_t x) { encode_uegk(e, {c, nctx}, p, x); },
              [&](CabacDecoder& d, ContextModel* c) { return decode_uegk(d, {c, nctx}, p); },
              "UEGk k=" + std::to_string(k) + " uCoff=" + std::to_string(ucoff) + " nctx=" +
                  std::to_string(nctx) + " signed=" + std::to_string(is_signed) + " " + note);
        }
      }
    }
  }
}

TEST(Binarization, BitPlanesAndSymbolRunsRoundTrip) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  for (unsigned nplanes : {1u, 3u, 12u, 32u}) {
    for (size_t n : {size_t{1}, size_t{7}, size_t{1000}}) {
      std::vector<uint32_t> vals(n);
      for (auto& x : vals) x = nplanes == 32 ? static_cast<uint32_t>(rng()) : static_cast<uint32_t>(rng() % (1ull << nplanes));
      vals[0] = nplanes == 32 ? UINT32_MAX : (1u << nplanes) - 1;
      std::vector<uint8_t> data;
      ContextModel ec = ContextModel::from_init(64), dc = ec;
      {
        CabacWriter w(data);
        encode_bitplanes(w, BinContexts::one(ec), vals.data(), n, nplanes);
        w.encode_terminate(1);
      }
      CabacDecoder dec(data.data(), data.size());
      std::vector<uint32_t> got(n);
      decode_bitplanes(dec, BinContexts::one(dc), got.data(), n, nplanes);
      EXPECT_EQ(dec.decode_terminate(), 1);
      ASSERT_TRUE(dec.ok());
      ASSERT_EQ(got, vals) << "nplanes " << nplanes << " n " << n << " " << test::seed_note(seed);
    }
  }
  for (unsigned bits : {1u, 4u, 6u}) {
    for (size_t n : {size_t{1}, size_t{2}, size_t{5000}}) {
      std::vector<uint32_t> sym(n);
      uint32_t cur = 0;
      for (auto& s : sym) {
        if (rng() % 20 == 0) cur = static_cast<uint32_t>(rng() % (1u << bits));
        s = cur;
      }
      std::vector<uint8_t> data;
      ContextModel ec[2] = {ContextModel::from_init(64), ContextModel::from_init(64)};
      ContextModel dc[2] = {ec[0], ec[1]};
      {
        CabacWriter w(data);
        encode_symbol_runs(w, {&ec[0], 1}, {&ec[1], 1}, sym.data(), n, bits);
        w.encode_terminate(1);
      }
      CabacDecoder dec(data.data(), data.size());
      std::vector<uint32_t> got(n);
      decode_symbol_runs(dec, {&dc[0], 1}, {&dc[1], 1}, got.data(), n, bits, (1u << bits) - 1);
      EXPECT_EQ(dec.decode_terminate(), 1);
      ASSERT_TRUE(dec.ok()) << dec.status().message;
      ASSERT_EQ(got, sym) << "bits " << bits << " n " << n << " " << test::seed_note(seed);
    }
  }
}

TEST(Binarization, SymbolRunDecoderRejectsRunsPastTheEndAndLargeSymbols) {
  const uint32_t sym[6] = {2, 2, 2, 2, 2, 2};
  std::vector<uint8_t> data;
  ContextModel ec[2] = {ContextModel::from_init(64), ContextModel::from_init(64)};
  {
    CabacWriter w(data);
    encode_symbol_runs(w, {&ec[0], 1}, {&ec[1], 1}, sym, 6, 2);
    w.encode_terminate(1);
  }
  for (auto [n, max_symbol] : {std::pair<size_t, uint32_t>{4, 3}, {6, 1}}) {
    ContextModel dc[2] = {ContextModel::from_init(64), ContextModel::from_init(64)};
    CabacDecoder dec(data.data(), data.size());
    uint32_t got[6];
    decode_symbol_runs(dec, {&dc[0], 1}, {&dc[1], 1}, got, n, 2, max_symbol);
    EXPECT_EQ(dec.status().code, StatusCode::corrupt) << "n " << n;
  }
}

TEST(Binarization, CostEqualsTheEstimatorOnTheSameContextsAndLeavesThemUnchanged) {
  ContextModel c[2] = {ContextModel::from_init(90), ContextModel::from_init(30)};
  const ContextModel before[2] = {c[0], c[1]};
  const UegkParams p{2, 16, true};
  for (int64_t v : {0, 1, -5, 15, 16, 17, -100000}) {
    const uint64_t cost = cost_uegk({c, 2}, p, v);
    ContextModel copy[2] = {c[0], c[1]};
    CabacRateEstimator est;
    encode_uegk(est, {copy, 2}, p, v);
    EXPECT_EQ(cost, est.cost()) << v;
    EXPECT_EQ(c[0], before[0]);
    EXPECT_EQ(c[1], before[1]);
  }
  // Bypass bins cost exactly one bit: EG0(6) has 5 bins.
  EXPECT_EQ(cost_egk(6, 0), 5u << kCostFracBits);
  EXPECT_EQ(cost_fl(BinContexts::bypass(), 9, 7), 7u << kCostFracBits);
  // A regular bin in state 0 costs one bit either way.
  ContextModel eq = ContextModel::from_init(64);
  EXPECT_EQ(cost_fl(BinContexts::one(eq), 1, 1), 1u << kCostFracBits);
}

}  // namespace
}  // namespace famc
