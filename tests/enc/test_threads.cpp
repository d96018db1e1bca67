// The encoder's output does not depend on its thread count (EncoderConfig::threads): the segments and
// the segmentation's split trials run in parallel, each on its own data, and are combined in order.
#include <gtest/gtest.h>

#include <string>

#include "enc/encoder.h"
#include "io/mesh_io.h"

namespace famc {
namespace {

std::string first_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (a[i] != b[i]) return "first difference at byte " + std::to_string(i);
  return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
}

// The bundled chicken excerpt (3030 vertices): 32 P frames in four segments, eight clusters.
TEST(Threads, TheStreamIsTheSameForAnyThreadCount) {
  const AnimatedMesh mesh = read_animation(FAMC_EXCERPT_FRAMES);
  EncoderConfig cfg;
  cfg.segment_frames = 8;
  cfg.clusters = 8;
  cfg.threads = 1;
  const EncodeResult one = encode_animation(mesh, cfg);
  for (uint32_t threads : {2u, 3u, 5u}) {
    cfg.threads = threads;
    const EncodeResult many = encode_animation(mesh, cfg);
    EXPECT_TRUE(many.stream == one.stream) << threads << " threads against 1: " << first_difference(many.stream, one.stream);
    EXPECT_TRUE(many.reconstruction == one.reconstruction) << threads << " threads";
  }
}

}  // namespace
}  // namespace famc
