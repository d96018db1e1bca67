// Decoder robustness: every strict prefix of a valid segment ends in a clean "truncated" error, and
// random bytes decoded through every binarization end in a status, never a crash or a hang.
#include <gtest/gtest.h>

#include <random>

#include "common/bin_script.h"
#include "common/binarization.h"
#include "test_seed.h"

namespace famc {
namespace {

TEST(CabacRobustness, EveryTruncatedPrefixIsReportedAsTruncated) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  const auto script = test::make_bin_script(rng, 3000, 0.3);
  std::vector<uint8_t> data;
  {
    CabacWriter w(data);
    ContextModel ctx[test::kScriptContexts];
    for (auto& c : ctx) c = ContextModel::from_init(kEquiprobableInit);
    for (const auto& b : script) {
      if (b.kind == test::BinKind::regular) w.encode_decision(ctx[b.ctx], b.bin);
      else if (b.kind == test::BinKind::bypass) w.encode_bypass(b.bin);
      else w.encode_terminate(b.bin);
    }
  }
  for (size_t len = 0; len <= data.size(); ++len) {
    CabacDecoder dec(data.data(), len);
    ContextModel ctx[test::kScriptContexts];
    for (auto& c : ctx) c = ContextModel::from_init(kEquiprobableInit);
    for (const auto& b : script) {
      if (b.kind == test::BinKind::regular) dec.decode_decision(ctx[b.ctx]);
      else if (b.kind == test::BinKind::bypass) dec.decode_bypass();
      else dec.decode_terminate();
    }
    dec.finish_segment();
    if (len < data.size())
      ASSERT_EQ(dec.status().code, StatusCode::truncated) << "prefix of " << len << " bytes " << test::seed_note(seed);
    else
      ASSERT_TRUE(dec.ok()) << dec.status().message;
  }
}

TEST(CabacRobustness, RandomBytesThroughEveryBinarizationEndCleanly) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  size_t errors = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> data(rng() % 64);
    for (auto& b : data) b = static_cast<uint8_t>(rng());
    CabacDecoder dec(data.data(), data.size());
    ContextModel ctx[4] = {};
    uint32_t buf[64];
    for (int step = 0; step < 200 && dec.ok(); ++step) {
      switch (rng() % 7) {
        case 0: decode_fl(dec, {ctx, 2}, 32); break;
        case 1: decode_unary(dec, {ctx, 3}, 1000); break;
        case 2: decode_tu(dec, {ctx, 1}, 16); break;
        case 3: decode_egk(dec, static_cast<unsigned>(rng() % 32)); break;
        case 4: decode_uegk(dec, {ctx, 2}, {static_cast<unsigned>(rng() % 9), 16, true}); break;
        case 5: decode_bitplanes(dec, {ctx, 1}, buf, 64, 32); break;
        case 6: decode_symbol_runs(dec, {ctx, 1}, {ctx + 1, 1}, buf, 64, 6, 40); break;
      }
    }
    errors += !dec.ok();
  }
  // Most random inputs run out of data or break a rule; all of them got here without a crash.
  EXPECT_GT(errors, 1000u) << test::seed_note(seed);
}

}  // namespace
}  // namespace famc
