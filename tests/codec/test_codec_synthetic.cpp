// Encoder and golden decoder on synthetic animations: the decoder's output equals the encoder's
// reconstruction exactly over every parameter extreme, random access per segment, bad encoder input.
#include <gtest/gtest.h>

#include "codec_util.h"
#include "synthetic.h"
#include "test_seed.h"

namespace famc {
namespace {

void expect_round_trip(const AnimatedMesh& m, const EncoderConfig& c, const std::string& what) {
  const EncodeResult r = encode_animation(m, c);
  test::GridCollector g;
  const Status st = test::decode_grid(r.stream, g);
  ASSERT_TRUE(st.ok()) << what << ": " << status_code_name(st.code) << ": " << st.message;
  EXPECT_EQ(g.segments, r.header.num_segments()) << what;
  const std::string diff = test::first_difference(r.reconstruction, g.frames);
  EXPECT_TRUE(diff.empty()) << what << ": decoder vs encoder reconstruction: " << diff;
  EXPECT_EQ(g.frames[0], r.input_on_grid[0]) << what << ": the I mesh is lossless";
  ASSERT_EQ(g.triangles.size(), m.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t) ASSERT_EQ(g.triangles[t], m.triangles[t]) << what << ": triangle " << t;
}

TEST(CodecSynthetic, DecoderEqualsEncoderReconstructionAcrossParameters) {
  const AnimatedMesh m = test::synthetic_animation(12, 9, 23, test::test_seed());
  struct Case {
    int q, affine, grid;
    uint32_t k, seg, max_p;
    int f_shift, weight_bits;
    bool reorder;
  };
  const Case cases[] = {
      {8, 12, 16, 3, 8, 16, 2, 8, false},  {4, 4, 4, 1, 64, 0, 0, 1, true},   {16, 16, 16, 6, 1, 32, 5, 12, false},
      {12, 10, 12, 2, 5, 1, 3, 4, true},   {6, 8, 10, 4, 22, 8, 1, 8, false}, {10, 12, 16, 0, 16, 16, 2, 8, true},
  };
  for (const Case& c : cases) {
    EncoderConfig cfg;
    cfg.quant_bits = c.q, cfg.affine_bits = c.affine, cfg.grid_bits = c.grid, cfg.clusters = c.k;
    cfg.segment_frames = c.seg, cfg.max_p = c.max_p, cfg.f_shift = c.f_shift, cfg.weight_bits = c.weight_bits;
    cfg.reorder_vertices = c.reorder;
    expect_round_trip(m, cfg, "Q" + std::to_string(c.q) + " K" + std::to_string(c.k) + " seg" + std::to_string(c.seg));
  }
}

TEST(CodecSynthetic, TheFourConfigurationsDecodeToTheSamePositions) {
  // nary, coder1, coder2 and coder3 code the same levels: identical output, each decoded exactly.
  const AnimatedMesh m = test::synthetic_animation(11, 7, 30, test::test_seed());
  for (uint32_t seg : {8u, 29u}) {
    GridFrames first;
    for (EntropyCoder coder : {EntropyCoder::nary, EntropyCoder::coder1, EntropyCoder::coder2, EntropyCoder::coder3}) {
      EncoderConfig cfg;
      cfg.rate_distortion = false;  // RDOQ is coder3's alone: the fixed rules code the same levels in all four
      cfg.coder = coder;
      cfg.clusters = 3;
      cfg.segment_frames = seg;
      const std::string what = "coder " + std::to_string(static_cast<int>(coder)) + " seg " + std::to_string(seg);
      expect_round_trip(m, cfg, what);
      const EncodeResult r = encode_animation(m, cfg);
      EXPECT_EQ(r.header.entropy_coder, coder) << what;
      if (first.empty()) first = r.reconstruction;
      EXPECT_EQ(r.reconstruction, first) << what;
    }
  }
}

TEST(CodecSynthetic, SingleFrameSingleVertexAndStaticSequences) {
  EncoderConfig cfg;
  cfg.clusters = 1;
  AnimatedMesh one = test::synthetic_animation(4, 4, 1);
  expect_round_trip(one, cfg, "I mesh only");
  AnimatedMesh point;
  point.num_vertices = 1;
  point.frames = {{{0.5, 0.5, 0.5}}, {{0.6, 0.5, 0.4}}, {{0.7, 0.4, 0.3}}};
  expect_round_trip(point, cfg, "one vertex, no faces");
  AnimatedMesh still = test::synthetic_animation(5, 5, 1);
  still.frames.resize(10, still.frames[0]);
  cfg.clusters = 2;
  expect_round_trip(still, cfg, "static sequence");
}

TEST(CodecSynthetic, EncoderRejectsBadInputWithAMessage) {
  AnimatedMesh m = test::synthetic_animation(4, 4, 3);
  EncoderConfig cfg;
  cfg.quant_bits = 3;
  EXPECT_THROW(encode_animation(m, cfg), std::invalid_argument);
  cfg = {};
  cfg.segment_frames = 65;
  EXPECT_THROW(encode_animation(m, cfg), std::invalid_argument);
  cfg = {};
  AnimatedMesh nan = m;
  nan.frames[1][3][1] = std::nan("");
  try {
    encode_animation(nan, cfg);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  AnimatedMesh bad_face = m;
  bad_face.triangles[0][2] = 99;
  EXPECT_THROW(encode_animation(bad_face, cfg), std::invalid_argument);
  AnimatedMesh empty;
  EXPECT_THROW(encode_animation(empty, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace famc
