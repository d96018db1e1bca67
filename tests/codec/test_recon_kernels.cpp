// The fast reconstruction kernels (dec/recon_kernel.h) against the reference kernels, checkasm-like:
// every fast variant this machine runs (baseline, AVX2, AVX-512) on seeded random inputs, mostly at
// the profile's bounds, with a diff of the first differing output on failure; and every valid and
// error vector of the suite and every frozen stream (versions 1 and 2) decoded with the fast and with
// the reference selection: the same status and, segment by segment, the same positions (first
// differing frame, vertex and axis named).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/byte_source.h"
#include "common/quantisation.h"
#include "dec/decoder.h"
#include "dec/recon_kernel.h"
#include "test_corpus.h"
#include "test_seed.h"

namespace famc {
namespace {

using Rng = std::mt19937_64;

int64_t uniform(Rng& rng, int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }

// A value in [-bound, bound]: a bound, a small value or anything between, each a third of the time.
int64_t bounded(Rng& rng, int64_t bound) {
  switch (uniform(rng, 0, 2)) {
    case 0: return uniform(rng, 0, 1) ? bound : -bound;
    case 1: return std::clamp<int64_t>(uniform(rng, -16, 16), -bound, bound);
    default: return uniform(rng, -bound, bound);
  }
}

std::vector<const ReconKernels*> variants() {
  std::vector<const ReconKernels*> v = recon_kernels_fast_variants();
  std::cout << "[ kernels  ]";
  for (const ReconKernels* k : v) std::cout << " " << k->name;
  std::cout << "\n";
  return v;
}

TEST(ReconKernels, InverseDctEqualsTheReferenceOnRandomRows) {
  const uint64_t seed = test::test_seed(20261225);
  const ReconKernels& c = recon_kernels_c();
  for (const ReconKernels* fast : variants()) {
    Rng rng(seed);
    for (int trial = 0; trial < 3000; ++trial) {
      const int log2n = static_cast<int>(uniform(rng, 0, profile::kMaxLog2DctLength));
      const uint32_t len = 1u << log2n;
      const IdctBasis basis(log2n);
      const int density = static_cast<int>(uniform(rng, 0, 4));  // 0: all zero ... 4: all non-zero
      // A third of the rows on multiples of 2^13 (plus -1, 0 or 1): their sums meet the rounding's ties.
      const bool ties = uniform(rng, 0, 2) == 0;
      int32_t coeffs[profile::kMaxDctLength];
      for (uint32_t k = 0; k < len; ++k)
        coeffs[k] = uniform(rng, 0, 3) >= density ? 0
                    : ties ? static_cast<int32_t>(uniform(rng, -8, 8) * 8192 + uniform(rng, -1, 1))
                           : static_cast<int32_t>(bounded(rng, profile::kMaxAbsCoefficient));
      const uint32_t outputs = static_cast<uint32_t>(uniform(rng, 1, len));
      const int64_t limit = uniform(rng, 0, 1) ? kMaxAbsResidualQ8 : uniform(rng, 0, int64_t{1} << 40);
      int64_t want[profile::kMaxDctLength], got[profile::kMaxDctLength];
      c.inverse_dct(basis, coeffs, outputs, limit, want);
      fast->inverse_dct(basis, coeffs, outputs, limit, got);
      for (uint32_t n = 0; n < outputs; ++n)
        ASSERT_EQ(got[n], want[n]) << fast->name << " trial " << trial << ": N " << len << ", limit " << limit
                                   << ", output " << n << " of " << outputs << " " << test::seed_note(seed);
    }
  }
}

// A random segment's motions (within what the decoder can produce: |D| <= 2^26, |b| <= 2^30), one
// vertex's skin and residuals, reconstructed by both kernels.
TEST(ReconKernels, ReconstructionEqualsTheReferenceOnRandomVertices) {
  const uint64_t seed = test::test_seed(20261225);
  const ReconKernels& c = recon_kernels_c();
  for (const ReconKernels* fast : variants()) {
    Rng rng(seed);
    ClusterTracks tracks;  // reused across trials, as the decoder reuses it across segments
    for (int trial = 0; trial < 600; ++trial) {
      const uint32_t K = static_cast<uint32_t>(uniform(rng, 1, profile::kMaxClusters));
      const uint32_t n = static_cast<uint32_t>(uniform(rng, 1, profile::kMaxSegmentFrames));
      const int G = static_cast<int>(uniform(rng, profile::kMinGridBits, profile::kMaxGridBits));
      const int Qw = static_cast<int>(uniform(rng, profile::kMinWeightBits, profile::kMaxWeightBits));
      std::vector<std::array<int32_t, 3>> centres(K);
      for (auto& ce : centres)
        for (int32_t& x : ce) x = static_cast<int32_t>(uniform(rng, 0, (int64_t{1} << G) - 1));
      // Tiny trials: positions, centres and motions of a few units and residuals near multiples of
      // 2^7 (half a grid step), so that the weighted sum and the final rounding meet their ties
      // together, where a wrong rounding shows; the others anywhere up to the bounds.
      const bool tiny = uniform(rng, 0, 1);
      auto value = [&](int64_t bound) { return tiny ? uniform(rng, -2, 2) : uniform(rng, 0, 3) ? bounded(rng, bound) >> 8 : bounded(rng, bound); };
      if (tiny)
        for (auto& ce : centres)
          for (int32_t& x : ce) x = static_cast<int32_t>(uniform(rng, 0, 3));
      std::vector<ClusterAffine> affine(size_t{n} * K);
      for (size_t i = 0; i < affine.size(); ++i) {
        ClusterMotion m;
        for (int64_t& d : m.d) d = value(kMaxAbsD);
        for (int64_t& b : m.b) b = value(kMaxAbsB);
        affine[i] = cluster_affine(m, centres[i % K].data());
      }
      VertexSkin skin;
      skin.cluster[0] = static_cast<uint32_t>(uniform(rng, 0, K - 1));
      skin.weight[0] = 1u << Qw;
      if (uniform(rng, 0, 1)) {  // eta = 1: up to 8 neighbours, weights summing to at most 2^Qw
        const uint32_t neighbours = static_cast<uint32_t>(uniform(rng, 0, profile::kMaxClusterNeighbours));
        for (uint32_t j = 0; j < neighbours; ++j, ++skin.count) {
          skin.cluster[skin.count] = static_cast<uint32_t>(uniform(rng, 0, K - 1));
          skin.weight[skin.count] = static_cast<uint32_t>(uniform(rng, 0, 2) ? uniform(rng, 0, skin.weight[0])
                                                                             : uniform(rng, 0, 1) * skin.weight[0]);
          skin.weight[0] -= skin.weight[skin.count];
        }
      }
      int32_t x0[3];
      for (int32_t& x : x0) x = static_cast<int32_t>(tiny ? uniform(rng, 0, 3) : uniform(rng, 0, (int64_t{1} << G) - 1));
      int64_t residual[3][profile::kMaxDctLength];
      for (auto& row : residual)
        for (uint32_t t = 0; t < n; ++t)
          row[t] = tiny ? uniform(rng, -4, 4) * 128 + uniform(rng, -1, 1) : bounded(rng, kMaxAbsResidualQ8);
      const size_t stride = static_cast<size_t>(uniform(rng, 1, 3));
      std::vector<std::array<uint16_t, 3>> want(size_t{n} * stride, {0, 0, 0}), got(want.size(), {1, 1, 1});
      VertexRecon r{x0, &skin, affine.data(), &tracks, K, n, Qw, G, residual, want.data(), stride};
      c.prepare(affine.data(), K, n, tracks);
      c.reconstruct_vertex(r);
      fast->prepare(affine.data(), K, n, tracks);
      r.out = got.data();
      fast->reconstruct_vertex(r);
      for (uint32_t t = 0; t < n; ++t)
        for (int a = 0; a < 3; ++a)
          ASSERT_EQ(got[t * stride][a], want[t * stride][a])
              << fast->name << " trial " << trial << ": K " << K << ", n " << n << ", G " << G << ", Qw " << Qw
              << ", clusters " << skin.count << ", frame " << t << ", axis " << a << " " << test::seed_note(seed);
    }
  }
}

// Everything a decode delivers, to compare two decodes field by field.
struct Delivered final : DecoderSink {
  std::vector<SegmentOutput> segments;
  void on_segment(const SegmentOutput& s) override { segments.push_back(s); }
};

Status decode_with(ReconKernelChoice choice, const std::vector<uint8_t>& bytes, Delivered& out) {
  select_recon_kernels(choice);
  MemoryByteSource src(bytes.data(), bytes.size());
  const Status st = decode_stream(src, out);
  select_recon_kernels(ReconKernelChoice::fast);
  return st;
}

// The first difference of two decodes, or "".
std::string difference(const Delivered& c, const Delivered& fast, uint32_t V) {
  if (c.segments.size() != fast.segments.size())
    return std::to_string(c.segments.size()) + " segments (c) against " + std::to_string(fast.segments.size());
  for (size_t s = 0; s < c.segments.size(); ++s) {
    const SegmentOutput &a = c.segments[s], &b = fast.segments[s];
    if (a.index != b.index || a.first_frame != b.first_frame || a.num_frames != b.num_frames ||
        a.log2_dct_length != b.log2_dct_length || a.positions.size() != b.positions.size())
      return "segment " + std::to_string(s) + ": header fields or sizes differ";
    for (size_t i = 0; i < a.positions.size(); ++i)
      for (int x = 0; x < 3; ++x)
        if (a.positions[i][x] != b.positions[i][x]) {
          std::ostringstream o;
          o << "segment " << s << ", frame " << a.first_frame + i / V << ", coded vertex " << i % V << ", axis " << x
            << ": c " << a.positions[i][x] << ", fast " << b.positions[i][x];
          return o.str();
        }
  }
  return "";
}

void expect_same_decodes(const std::vector<test::NamedStream>& streams, size_t& segments) {
  for (const test::NamedStream& s : streams) {
    Delivered c, fast;
    const Status sc = decode_with(ReconKernelChoice::c, s.bytes, c);
    const Status sf = decode_with(ReconKernelChoice::fast, s.bytes, fast);
    EXPECT_EQ(sc.error, sf.error) << s.name << ": c " << sc.message << ", fast " << sf.message;
    MemoryByteSource src(s.bytes.data(), s.bytes.size());
    StreamHeader h;
    const uint32_t V = decode_stream_header(src, h).ok() ? h.num_vertices : 1;
    EXPECT_EQ(difference(c, fast, V), "") << s.name;
    segments += c.segments.size();
  }
}

TEST(ReconKernels, EveryVectorAndFrozenStreamDecodesAsWithTheReferenceKernels) {
  size_t segments = 0;
  expect_same_decodes(test::vector_streams(), segments);
  expect_same_decodes(test::error_vector_streams(), segments);
  expect_same_decodes(test::frozen_streams(), segments);
  std::vector<test::NamedStream> v2;
  for (const auto& e : std::filesystem::directory_iterator(FAMC_FROZEN_V2_DIR))
    if (e.path().extension() == ".famc") v2.push_back({e.path().filename().string(), test::read_file(e.path().string()), {}, {}});
  ASSERT_FALSE(v2.empty());
  expect_same_decodes(v2, segments);
  EXPECT_GT(segments, 100u);  // the corpus is decoded, not skipped
}

}  // namespace
}  // namespace famc
