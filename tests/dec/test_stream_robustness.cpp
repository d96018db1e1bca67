// The golden decoder on broken streams: every truncated prefix is rejected cleanly, every single-bit
// flip ends in a clean error or a decode, random bytes behind a valid header end cleanly. Run under
// ASan/UBSan by scripts/test (label robustness), where any out-of-bounds access fails the test.
#include <gtest/gtest.h>

#include <random>

#include "codec_util.h"
#include "synthetic.h"
#include "test_seed.h"

namespace famc {
namespace {

std::vector<uint8_t> small_stream(EntropyCoder coder = EntropyCoder::coder3) {
  EncoderConfig cfg;
  cfg.coder = coder;
  cfg.clusters = 3;
  cfg.segment_frames = 4;  // 13 P frames: three full segments and a short one
  cfg.quant_bits = 8;
  cfg.reorder_vertices = true;
  return encode_animation(test::synthetic_animation(7, 5, 14), cfg).stream;
}

TEST(StreamRobustness, EveryTruncatedPrefixIsRejected) {
  const std::vector<uint8_t> stream = small_stream();
  test::GridCollector whole;
  ASSERT_TRUE(test::decode_grid(stream, whole).ok());
  for (size_t len = 0; len < stream.size(); ++len) {
    const std::vector<uint8_t> prefix(stream.begin(), stream.begin() + static_cast<std::ptrdiff_t>(len));
    test::GridCollector g;
    const Status st = test::decode_grid(prefix, g);
    ASSERT_FALSE(st.ok()) << "a prefix of " << len << " of " << stream.size() << " bytes decoded";
    ASSERT_NE(st.message, nullptr);
  }
}

TEST(StreamRobustness, NaryAndCoder1PrefixesAndBitFlipsEndCleanly) {
  for (EntropyCoder coder : {EntropyCoder::nary, EntropyCoder::coder1}) {
    const std::vector<uint8_t> stream = small_stream(coder);
    test::GridCollector whole;
    ASSERT_TRUE(test::decode_grid(stream, whole).ok()) << int(coder);
    for (size_t len = 0; len < stream.size(); ++len) {
      const std::vector<uint8_t> prefix(stream.begin(), stream.begin() + static_cast<std::ptrdiff_t>(len));
      test::GridCollector g;
      ASSERT_FALSE(test::decode_grid(prefix, g).ok()) << "coder " << int(coder) << ", prefix of " << len << " bytes";
    }
    for (size_t bit = 0; bit < stream.size() * 8; bit += 3) {
      std::vector<uint8_t> s = stream;
      s[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
      test::GridCollector g;
      test::decode_grid(s, g);  // any status; under ASan no invalid access
    }
  }
}

TEST(StreamRobustness, TrailingBytesAreRejected) {
  std::vector<uint8_t> stream = small_stream();
  stream.push_back(0);
  test::GridCollector g;
  EXPECT_EQ(test::decode_grid(stream, g).code, StatusCode::corrupt);
}

TEST(StreamRobustness, EverySingleBitFlipEndsCleanly) {
  const std::vector<uint8_t> stream = small_stream();
  size_t rejected = 0;
  for (size_t bit = 0; bit < stream.size() * 8; ++bit) {
    std::vector<uint8_t> s = stream;
    s[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    test::GridCollector g;
    rejected += !test::decode_grid(s, g).ok();
  }
  std::printf("[ result   ] %zu of %zu single-bit flips rejected, the rest decoded\n", rejected, stream.size() * 8);
  // Flips in the float mapping of the header change no decoding; most others break a rule.
  EXPECT_GT(rejected, stream.size() * 8 / 2);
}

TEST(StreamRobustness, RandomPayloadBehindAValidHeaderEndsCleanly) {
  const uint64_t seed = test::test_seed();
  std::mt19937_64 rng(seed);
  const std::vector<uint8_t> stream = small_stream();
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> s(stream.begin(), stream.begin() + kStreamHeaderBytes);
    const size_t extra = rng() % 3000;
    for (size_t i = 0; i < extra; ++i) s.push_back(static_cast<uint8_t>(rng()));
    if (trial % 2) {  // plausible section sizes, so that the CABAC parsers are reached
      const uint32_t n = static_cast<uint32_t>(rng() % 2000);
      for (int i = 0; i < 4 && kStreamHeaderBytes + i < s.size(); ++i) s[kStreamHeaderBytes + i] = static_cast<uint8_t>(n >> (8 * i));
    }
    test::GridCollector g;
    EXPECT_FALSE(test::decode_grid(s, g).ok()) << "trial " << trial << " " << test::seed_note(seed);
  }
}

}  // namespace
}  // namespace famc
