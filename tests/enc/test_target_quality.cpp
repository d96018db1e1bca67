// Target-quality encoding (enc/target_quality.h): the stream found meets its error target within
// 2 % below it, and the error it reports is the decoded stream's.
#include <gtest/gtest.h>

#include "codec/codec.h"
#include "common/byte_source.h"
#include "enc/target_quality.h"
#include "io/metrics.h"
#include "synthetic.h"
#include "test_seed.h"

namespace famc {
namespace {

TEST(TargetQuality, MeetsKgAndRmseTargetsWithinTwoPercent) {
  const uint64_t seed = test::test_seed();
  const AnimatedMesh m = test::synthetic_animation(16, 12, 40, seed);
  EncoderConfig cfg;
  cfg.segment_frames = 16;
  struct Case {
    QualityMetric metric;
    double value;
    bool grid_units;
    const char* what;
  };
  for (const Case& c : {Case{QualityMetric::kg_percent, 0.5, false, "KG 0.5 %"},
                        Case{QualityMetric::kg_percent, 0.05, false, "KG 0.05 %"},
                        Case{QualityMetric::rmse, 3.0, true, "RMSE 3 grid steps"}}) {
    const TargetResult r = encode_to_target(m, cfg, {c.metric, c.value, c.grid_units});
    EXPECT_TRUE(r.met) << c.what << ": reached " << r.reached << " " << test::seed_note(seed);
    EXPECT_LE(r.reached, c.value) << c.what;
    EXPECT_GE(r.reached, 0.98 * c.value) << c.what << " at q " << r.quality << " after " << r.encodes << " encodes";

    // The error reported is the one of the stream as the golden decoder decodes it.
    DecodedAnimation d;
    MemoryByteSource src(r.encoded.stream.data(), r.encoded.stream.size());
    ASSERT_TRUE(decode_animation(src, d).ok()) << c.what;
    const double decoded = c.metric == QualityMetric::kg_percent
                               ? kg_error_percent(m, d.mesh)
                               : rmse(grid_units_mesh(r.encoded.input_on_grid), grid_units_mesh(d.grid));
    EXPECT_DOUBLE_EQ(decoded, r.reached) << c.what;
  }
}

TEST(TargetQuality, BelowTheGridFloorReturnsTheMostAccurateStream) {
  const AnimatedMesh m = test::synthetic_animation(8, 6, 12, test::test_seed());
  EncoderConfig cfg;
  cfg.grid_bits = 6;  // a coarse grid: its rounding alone exceeds the target
  const TargetResult r = encode_to_target(m, cfg, {QualityMetric::kg_percent, 1e-4, false});
  EXPECT_FALSE(r.met);
  EXPECT_GT(r.reached, 1e-4);
  EXPECT_LE(r.encodes, 12u);
}

}  // namespace
}  // namespace famc
