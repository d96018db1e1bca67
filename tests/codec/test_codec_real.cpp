// The codec on the real sequences of ../shared/data: the golden decoder's output equals the
// encoder's reconstruction exactly; the error falls as Q grows; skinning with K > 1 beats K = 1 at
// matched error. Each test skips when its sequence is absent.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "codec/codec.h"
#include "codec_util.h"
#include "io/mesh_io.h"
#include "io/metrics.h"

namespace famc {
namespace {

const std::map<std::string, std::string>& sequence_folders() {
  static const std::map<std::string, std::string> m = {
      {"chicken", FAMC_CHICKEN_FRAMES}, {"cow", FAMC_COW_FRAMES},           {"dance", FAMC_DANCE_FRAMES},
      {"horse-gallop", FAMC_GALLOP_FRAMES}, {"horse-collapse", FAMC_COLLAPSE_FRAMES}};
  return m;
}

// Reads a sequence once per process (the tests share them).
const AnimatedMesh* sequence(const std::string& name) {
  static std::map<std::string, AnimatedMesh> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return &it->second;
  const std::string& dir = sequence_folders().at(name);
  if (dir.empty()) return nullptr;
  return &cache.emplace(name, read_animation(dir)).first->second;
}

struct Point {
  double bpvf, rmse, kg;
};

Point measure(const AnimatedMesh& m, const EncodeResult& r) {
  const AnimatedMesh d = grid_frames_to_mesh(r.header, r.reconstruction, m.triangles);
  const uint32_t F = static_cast<uint32_t>(m.frames.size() - 1);
  // Rate of the P frames: the segments' bytes (motion and residuals with their section headers).
  return {bits_per_vertex_per_frame(8 * r.stats.segment_bytes, m.num_vertices, F), rmse(m, d), kg_error_percent(m, d)};
}

class RealSequence : public ::testing::TestWithParam<std::string> {};

TEST_P(RealSequence, DecoderOutputEqualsEncoderReconstructionAtQ8AndQ12) {
  const AnimatedMesh* m = sequence(GetParam());
  if (!m) GTEST_SKIP() << GetParam() << " is not in ../shared/data";
  for (int q : {8, 12}) {
    EncoderConfig cfg;
    cfg.quant_bits = q;
    cfg.clusters = 16;
    const auto t0 = std::chrono::steady_clock::now();
    const EncodeResult r = encode_animation(*m, cfg);
    const double enc_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    test::GridCollector g;
    const auto t1 = std::chrono::steady_clock::now();
    const Status st = test::decode_grid(r.stream, g);
    const double dec_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    ASSERT_TRUE(st.ok()) << st.message;
    const std::string diff = test::first_difference(r.reconstruction, g.frames);
    ASSERT_TRUE(diff.empty()) << GetParam() << " Q" << q << ": " << diff;
    const Point p = measure(*m, r);
    std::printf("[ result   ] %s Q%d K%u: %.3f bpvf (P frames), %.3f bpvf (whole stream), KG %.4f %%, RMSE %.4g, "
                "encode %.2f s, decode %.3f s\n",
                GetParam().c_str(), q, r.stats.clusters, p.bpvf,
                bits_per_vertex_per_frame(8 * r.stream.size(), m->num_vertices, static_cast<uint32_t>(m->frames.size())),
                p.kg, p.rmse, enc_s, dec_s);
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, RealSequence,
                         ::testing::Values("chicken", "cow", "dance", "horse-gallop", "horse-collapse"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(RealSequenceRate, ErrorFallsAsQuantisationBitsGrow) {
  for (const char* name : {"cow", "horse-gallop"}) {
    const AnimatedMesh* m = sequence(name);
    if (!m) GTEST_SKIP() << name << " is not in ../shared/data";
    double last = INFINITY;
    for (int q : {4, 8, 12}) {
      EncoderConfig cfg;
      cfg.rate_distortion = false;  // the fixed rules: a property of the format, not of the RD search
      cfg.quant_bits = q;
      cfg.clusters = 8;
      const Point p = measure(*m, encode_animation(*m, cfg));
      std::printf("[ result   ] %s Q%d: RMSE %.5g, %.3f bpvf\n", name, q, p.rmse, p.bpvf);
      EXPECT_LT(p.rmse, last) << name << " Q" << q;
      last = p.rmse;
    }
  }
}

TEST(RealSequenceRate, RateBasedPredictorSelectionSavesBitsAtIdenticalReconstruction) {
  // coder3 (paper sec. 6) against coder2 (SAD rule): the same levels, so the same output, fewer bits.
  for (const char* name : {"chicken", "horse-gallop"}) {
    const AnimatedMesh* full = sequence(name);
    if (!full) GTEST_SKIP() << name << " is not in ../shared/data";
    AnimatedMesh m = *full;
    if (m.frames.size() > 65) m.frames.resize(65);
    EncoderConfig cfg;
    cfg.rate_distortion = false;  // the same levels for both (RDOQ is coder3's alone)
    cfg.clusters = 16;
    cfg.coder = EntropyCoder::coder2;
    const EncodeResult c2 = encode_animation(m, cfg);
    cfg.coder = EntropyCoder::coder3;
    const EncodeResult c3 = encode_animation(m, cfg);
    EXPECT_EQ(c2.reconstruction, c3.reconstruction) << name;
    test::GridCollector g;
    ASSERT_TRUE(test::decode_grid(c3.stream, g).ok());
    EXPECT_TRUE(test::first_difference(c3.reconstruction, g.frames).empty()) << name;
    std::printf("[ result   ] %s, 64 P frames, Q8 K16: coder2 %lu segment bytes, coder3 %lu (%.2f %% fewer)\n", name,
                (unsigned long)c2.stats.segment_bytes, (unsigned long)c3.stats.segment_bytes,
                100.0 * (1.0 - double(c3.stats.segment_bytes) / double(c2.stats.segment_bytes)));
    EXPECT_LT(c3.stats.segment_bytes, c2.stats.segment_bytes) << name;
  }
}

// Rate at a given RMSE on a curve of (bpvf, rmse) points, by linear interpolation of log(bpvf)
// against log(rmse); NaN outside the curve.
double rate_at(const std::vector<Point>& curve, double rmse_target) {
  for (size_t i = 0; i + 1 < curve.size(); ++i) {
    const Point &a = curve[i], &b = curve[i + 1];
    const double lo = std::min(a.rmse, b.rmse), hi = std::max(a.rmse, b.rmse);
    if (rmse_target < lo || rmse_target > hi) continue;
    const double t = (std::log(rmse_target) - std::log(a.rmse)) / (std::log(b.rmse) - std::log(a.rmse));
    return std::exp(std::log(a.bpvf) + t * (std::log(b.bpvf) - std::log(a.bpvf)));
  }
  return NAN;
}

TEST(RealSequenceRate, SkinningWithSeveralClustersBeatsOneClusterAtMatchedError) {
  // chicken: the first 129 frames (two full segments), to keep the suite fast; horse-gallop: whole.
  for (const char* name : {"chicken", "horse-gallop"}) {
    const AnimatedMesh* full = sequence(name);
    if (!full) GTEST_SKIP() << name << " is not in ../shared/data";
    AnimatedMesh m = *full;
    if (m.frames.size() > 129) m.frames.resize(129);
    // At one Q the K = 1 error is far larger (its step follows its larger residuals), so its curve
    // extends to finer Q to overlap the K = 16 curve.
    std::vector<Point> one, many;
    for (int q : {6, 8, 10, 12, 14, 16}) {
      EncoderConfig cfg;
      // the fixed rules (one step rule for both K): the rate-distortion search at Q 14 .. 16 takes
      // minutes here, and tests/enc checks its choices
      cfg.rate_distortion = false;
      cfg.quant_bits = q;
      cfg.clusters = 1;
      one.push_back(measure(m, encode_animation(m, cfg)));
      if (q > 12) continue;
      cfg.clusters = 16;
      many.push_back(measure(m, encode_animation(m, cfg)));
    }
    int compared = 0;
    for (const Point& p : many) {
      const double r1 = rate_at(one, p.rmse);
      if (std::isnan(r1)) continue;
      std::printf("[ result   ] %s at RMSE %.4g: K=16 %.3f bpvf, K=1 %.3f bpvf (%.1f %% fewer bits)\n", name, p.rmse,
                  p.bpvf, r1, 100 * (1 - p.bpvf / r1));
      EXPECT_LT(p.bpvf, r1) << name << " at RMSE " << p.rmse;
      ++compared;
    }
    EXPECT_GE(compared, 2) << name << ": the two curves overlap in too few points to compare";
  }
}

}  // namespace
}  // namespace famc
