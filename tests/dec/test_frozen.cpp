// Frozen streams of bitstream version 1 (tests/codec/frozen): each decodes to the md5 recorded when it
// was frozen, so any change of the bitstream or of the decoding process is visible. When the
// bitstream changes on purpose, regenerate them in the same commit:
//   build/tests/famc/test_frozen --gtest_also_run_disabled_tests --gtest_filter='*Regenerate*'
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "codec_util.h"
#include "io/mesh_io.h"
#include "md5.h"
#include "test_corpus.h"

namespace famc {
namespace {

struct FrozenCase {
  const char* name;
  uint32_t frames;  // of the bundled chicken excerpt
  EncoderConfig cfg;
};

std::vector<FrozenCase> frozen_cases() {
  std::vector<FrozenCase> v;
  EncoderConfig fixed_rules;  // the encoder that froze them: no rate-distortion decisions
  fixed_rules.rate_distortion = false;
  EncoderConfig a = fixed_rules;  // two full segments of 4 frames, coarse grid
  a.quant_bits = 6, a.clusters = 4, a.segment_frames = 4, a.grid_bits = 12;
  v.push_back({"chicken9_q6_k4_seg4_g12", 9, a});
  EncoderConfig b = fixed_rules;  // one cluster, a short last segment (3 frames in a DCT of 4), vertex permutation
  b.quant_bits = 10, b.clusters = 1, b.segment_frames = 8, b.reorder_vertices = true;
  v.push_back({"chicken12_q10_k1_seg8_reorder", 12, b});
  EncoderConfig c = fixed_rules;  // one frame per segment (DCT length 1), finest quantisation, f - 1 unquantised
  c.quant_bits = 16, c.affine_bits = 16, c.clusters = 8, c.segment_frames = 1, c.f_shift = 0, c.max_p = 32;
  v.push_back({"chicken6_q16_k8_seg1", 6, c});
  return v;
}

std::string path_of(const std::string& name) { return std::string(FAMC_FROZEN_DIR) + "/" + name + ".famc"; }

TEST(Frozen, EveryFrozenStreamDecodesToItsMd5) {
  const std::vector<test::NamedStream> frozen = test::frozen_streams();
  for (const test::NamedStream& f : frozen) {
    ASSERT_FALSE(f.bytes.empty()) << f.name;
    EXPECT_EQ(test::md5_hex(f.bytes), f.stream_md5) << f.name << ": the frozen file itself changed";
    test::GridCollector g;
    const Status st = test::decode_grid(f.bytes, g);
    ASSERT_TRUE(st.ok()) << f.name << ": " << st.message;
    EXPECT_EQ(test::md5_hex(test::output_bytes(g.coded)), f.output_md5) << f.name;
  }
  EXPECT_EQ(frozen.size(), frozen_cases().size());
}

TEST(Frozen, Md5MatchesTheRfcTestSuite) {
  auto md5 = [](const std::string& s) { return test::md5_hex(reinterpret_cast<const uint8_t*>(s.data()), s.size()); };
  EXPECT_EQ(md5(""), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(md5("abc"), "900150983cd24fb0d6963f7d28e17f72");
  EXPECT_EQ(md5("message digest"), "f96b697d7cb7938d525a2f31aaf161d0");
  EXPECT_EQ(md5("12345678901234567890123456789012345678901234567890123456789012345678901234567890"),
            "57edf4a22be3c955ac49da2e2107b67a");
}

TEST(Frozen, DISABLED_Regenerate) {
  AnimatedMesh excerpt = read_animation(FAMC_EXCERPT_FRAMES);
  std::ofstream list(std::string(FAMC_FROZEN_DIR) + "/md5.txt");
  for (const FrozenCase& c : frozen_cases()) {
    AnimatedMesh m = excerpt;
    m.frames.resize(c.frames);
    const EncodeResult r = encode_animation(m, c.cfg);
    std::ofstream(path_of(c.name), std::ios::binary)
        .write(reinterpret_cast<const char*>(r.stream.data()), static_cast<std::streamsize>(r.stream.size()));
    test::GridCollector g;
    ASSERT_TRUE(test::decode_grid(r.stream, g).ok());
    ASSERT_TRUE(test::first_difference(r.reconstruction, g.frames).empty());
    list << c.name << " " << test::md5_hex(test::output_bytes(g.coded)) << " " << test::md5_hex(r.stream) << "\n";
  }
}

}  // namespace
}  // namespace famc
