// Tests of the encoder's motion model: affine fit, motion segmentation, skinning weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include "enc/affine_fit.h"
#include "enc/segmentation.h"
#include "enc/skinning.h"

namespace famc {
namespace {

// Announces a test's random seed so a failure can be reproduced.
uint64_t announce_seed(uint64_t seed) {
  std::printf("[   SEED   ] %llu\n", static_cast<unsigned long long>(seed));
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  return seed;
}

double gaussian(std::mt19937_64& rng) { return std::normal_distribution<double>(0.0, 1.0)(rng); }

Eigen::Vector3d to_vector(const Point3& p) { return {p[0], p[1], p[2]}; }
Point3 to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

bool is_finite(const Affine& a) { return a.A.allFinite() && a.b.allFinite(); }

Affine random_affine(std::mt19937_64& rng) {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.A(r, c) = (r == c ? 1.0 : 0.0) + 0.5 * gaussian(rng);
    a.b(r) = 10.0 * gaussian(rng);
  }
  return a;
}

// ---------------------------------------------------------------------------------------------
// Affine fit

TEST(AffineFit, ParameterOrderIsRowMajorAWithTranslationLast) {
  Affine a;
  a.A << 1, 2, 3, 5, 6, 7, 9, 10, 11;
  a.b << 4, 8, 12;
  const std::array<double, 12> p = a.parameters();
  for (size_t i = 0; i < 12; ++i) EXPECT_EQ(p[i], static_cast<double>(i + 1));
  const Affine back = Affine::from_parameters(p);
  EXPECT_EQ(back.A, a.A);
  EXPECT_EQ(back.b, a.b);
}

TEST(AffineFit, RecoversRandomAffineFromNoiseFreeData) {
  std::mt19937_64 rng(announce_seed(20240611));
  for (int trial = 0; trial < 20; ++trial) {
    const Affine truth = random_affine(rng);
    std::vector<Point3> rest, target;
    std::vector<double> weights;
    // Far from the origin on purpose: the fit must not lose precision to the offset.
    const Eigen::Vector3d offset(100.0 * gaussian(rng), 100.0 * gaussian(rng), 100.0 * gaussian(rng));
    for (int v = 0; v < 40; ++v) {
      const Eigen::Vector3d x = offset + Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng));
      rest.push_back(to_point(x));
      target.push_back(to_point(truth.apply(x)));
      weights.push_back(0.1 + std::abs(gaussian(rng)));
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Affine plain = fit_affine(rest, target, {}, 0.0);
    EXPECT_LT((plain.A - truth.A).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((plain.b - truth.b).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + offset.norm()));
    const Affine weighted = fit_affine(rest, target, weights, 0.0);
    EXPECT_LT((weighted.A - truth.A).cwiseAbs().maxCoeff(), 1e-9);
    // The default ridge biases A by about ridge * |A - I|: far below any coding precision.
    const Affine ridged = fit_affine(rest, target);
    EXPECT_LT((ridged.A - truth.A).cwiseAbs().maxCoeff(), 20 * kDefaultAffineRidge);
  }
}

TEST(AffineFit, CoplanarClusterIsStableAndFitsItsPoints) {
  std::mt19937_64 rng(announce_seed(77));
  const Affine truth = random_affine(rng);
  const Eigen::Vector3d origin(3, -2, 5), u(1, 2, 0.5), w(-0.3, 0.4, 1.0);
  std::vector<Point3> rest, target;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Eigen::Vector3d x = origin + 0.2 * i * u + 0.3 * j * w;
      rest.push_back(to_point(x));
      target.push_back(to_point(truth.apply(x)));
    }
  }
  const Affine fit = fit_affine(rest, target);
  ASSERT_TRUE(is_finite(fit));
  // Exact up to the ridge bias, about ridge * |A - I| relative to the position magnitudes.
  const auto tolerance = [](const Point3& p) { return 20 * kDefaultAffineRidge * (1.0 + to_vector(p).norm()); };
  for (size_t v = 0; v < rest.size(); ++v) {
    EXPECT_LT((fit.apply(to_vector(rest[v])) - to_vector(target[v])).norm(), tolerance(target[v]));
  }
  // The direction the data leave free, the plane normal, is mapped like the identity.
  const Eigen::Vector3d n = u.cross(w).normalized();
  EXPECT_LT((fit.A * n - n).norm(), 1e-6);

  // Collinear points: also finite, and still exact on the data.
  std::vector<Point3> line_rest(rest.begin(), rest.begin() + 6), line_target(target.begin(), target.begin() + 6);
  const Affine line = fit_affine(line_rest, line_target);
  ASSERT_TRUE(is_finite(line));
  for (size_t v = 0; v < line_rest.size(); ++v) {
    EXPECT_LT((line.apply(to_vector(line_rest[v])) - to_vector(line_target[v])).norm(), tolerance(line_target[v]));
  }
}

TEST(AffineFit, SingleVertexAndEmptySetGiveTranslationAndIdentity) {
  const std::vector<Point3> rest{{21.5, 0.25, -7.0}}, target{{23.0, 1.0, -6.5}};
  const Affine one = fit_affine(rest, target);
  ASSERT_TRUE(is_finite(one));
  EXPECT_EQ(one.A, Eigen::Matrix3d::Identity());
  EXPECT_LT((one.apply(to_vector(rest[0])) - to_vector(target[0])).norm(), 1e-12);

  // Several copies of one point: the same as a single vertex, despite rounding in the moments.
  const std::vector<Point3> copies(5, rest[0]), copy_targets(5, target[0]);
  const Affine same = fit_affine(copies, copy_targets);
  EXPECT_EQ(same.A, Eigen::Matrix3d::Identity());
  EXPECT_LT((same.apply(to_vector(rest[0])) - to_vector(target[0])).norm(), 1e-12);

  const Affine none = fit_affine({}, {});
  EXPECT_EQ(none.A, Eigen::Matrix3d::Identity());
  EXPECT_EQ(none.b, Eigen::Vector3d::Zero());
}

// ---------------------------------------------------------------------------------------------
// Synthetic articulated mesh: a height-field grid cut into vertical strips, each strip moving with
// its own smooth random rigid motion.

struct Articulated {
  FrameSequence frames;
  std::vector<Triangle> triangles;
  std::vector<uint32_t> part;
};

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis_angle) {
  const double angle = axis_angle.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
}

Articulated make_articulated(uint32_t parts, uint32_t frame_count, std::mt19937_64& rng) {
  constexpr uint32_t kColumns = 36, kRows = 24;
  Articulated m;
  std::vector<Point3> rest;
  for (uint32_t r = 0; r < kRows; ++r) {
    for (uint32_t c = 0; c < kColumns; ++c) {
      const double x = c, y = r;
      rest.push_back({x, y, 2.0 * std::sin(0.3 * x) * std::cos(0.2 * y)});
      m.part.push_back(c * parts / kColumns);
    }
  }
  for (uint32_t r = 0; r + 1 < kRows; ++r) {
    for (uint32_t c = 0; c + 1 < kColumns; ++c) {
      const uint32_t v = r * kColumns + c;
      m.triangles.push_back({v, v + 1, v + kColumns});
      m.triangles.push_back({v + 1, v + kColumns + 1, v + kColumns});
    }
  }
  std::vector<Eigen::Vector3d> spin(parts), shift(parts);
  for (uint32_t p = 0; p < parts; ++p) {
    spin[p] = Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng)).normalized() * 0.8;
    shift[p] = 6.0 * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng));
  }
  const Eigen::Vector3d centre(kColumns / 2.0, kRows / 2.0, 0);
  for (uint32_t f = 0; f < frame_count; ++f) {
    const double t = static_cast<double>(f) / (frame_count - 1);
    std::vector<Point3> frame(rest.size());
    for (size_t v = 0; v < rest.size(); ++v) {
      const uint32_t p = m.part[v];
      frame[v] = to_point(rotation(t * spin[p]) * (to_vector(rest[v]) - centre) + centre + t * shift[p]);
    }
    m.frames.push_back(std::move(frame));
  }
  return m;
}

// Fraction of vertices whose label matches the ground truth under the best label permutation.
double agreement(const std::vector<uint32_t>& labels, const std::vector<uint32_t>& truth, uint32_t parts) {
  std::vector<uint32_t> perm(parts);
  std::iota(perm.begin(), perm.end(), 0u);
  size_t best = 0;
  do {
    size_t hits = 0;
    for (size_t v = 0; v < labels.size(); ++v) hits += labels[v] < parts && perm[labels[v]] == truth[v];
    best = std::max(best, hits);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return static_cast<double>(best) / static_cast<double>(labels.size());
}

void expect_first_appearance_order(const Segmentation& seg) {
  uint32_t next = 0;
  for (uint32_t k : seg.cluster_of_vertex) {
    ASSERT_LE(k, next);
    if (k == next) ++next;
  }
  EXPECT_EQ(next, seg.cluster_count);
}

// The 864-vertex mesh is segmented directly, and coarse to fine on patches of 5 vertices.
TEST(Segmentation, RecoversRigidPartsOfArticulatedMesh) {
  for (uint32_t direct : {SegmentationOptions{}.max_direct_vertices, 200u})
  for (uint32_t parts : {2u, 3u, 4u}) {
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      std::mt19937_64 rng(announce_seed(1000 * parts + seed));
      const Articulated m = make_articulated(parts, 20, rng);
      SegmentationOptions options;
      options.max_direct_vertices = direct;
      const Segmentation seg = segment_motion(m.frames, m.triangles, parts, options);
      SCOPED_TRACE("parts " + std::to_string(parts) + " seed " + std::to_string(seed) + " direct up to " +
                   std::to_string(direct) + " vertices");
      EXPECT_EQ(seg.cluster_count, parts);
      EXPECT_GE(agreement(seg.cluster_of_vertex, m.part, parts), 0.95);
      expect_first_appearance_order(seg);
      ASSERT_EQ(seg.affines.size(), seg.cluster_count);
      for (const auto& per_frame : seg.affines) ASSERT_EQ(per_frame.size(), m.frames.size());
      EXPECT_NEAR(seg.error, affine_prediction_error(m.frames, seg.cluster_of_vertex, seg.affines),
                  1e-9 * (1.0 + seg.error));
    }
  }
}

TEST(Segmentation, ClusterAdjacencyIsSymmetricAndFollowsMeshEdges) {
  std::mt19937_64 rng(announce_seed(99));
  const Articulated m = make_articulated(3, 10, rng);
  const Segmentation seg = segment_motion(m.frames, m.triangles, 6);
  ASSERT_EQ(seg.adjacency.size(), seg.cluster_count);
  for (uint32_t k = 0; k < seg.cluster_count; ++k) {
    EXPECT_TRUE(std::is_sorted(seg.adjacency[k].begin(), seg.adjacency[k].end()));
    for (uint32_t l : seg.adjacency[k]) {
      EXPECT_NE(l, k);
      EXPECT_TRUE(std::binary_search(seg.adjacency[l].begin(), seg.adjacency[l].end(), k));
    }
  }
  for (const Triangle& t : m.triangles) {
    for (size_t i = 0; i < 3; ++i) {
      const uint32_t a = seg.cluster_of_vertex[t[i]], b = seg.cluster_of_vertex[t[(i + 1) % 3]];
      if (a != b) {
        EXPECT_TRUE(std::binary_search(seg.adjacency[a].begin(), seg.adjacency[a].end(), b));
      }
    }
  }
}

TEST(Segmentation, HandlesMoreClustersThanDistinctMotionsAndTinyMeshes) {
  // A single triangle asked for 5 clusters: at most 3 clusters, all finite.
  const FrameSequence frames{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
  const Segmentation seg = segment_motion(frames, {{0, 1, 2}}, 5);
  EXPECT_GE(seg.cluster_count, 1u);
  EXPECT_LE(seg.cluster_count, 3u);
  for (const auto& per_frame : seg.affines) {
    for (const Affine& a : per_frame) EXPECT_TRUE(is_finite(a));
  }
  EXPECT_LT(seg.error, 1e-20);

  // A static mesh (every trajectory constant) and one cluster per vertex requested.
  std::mt19937_64 rng(announce_seed(5));
  const Articulated m = make_articulated(2, 2, rng);
  const FrameSequence still(3, m.frames[0]);
  const Segmentation flat = segment_motion(still, m.triangles, 64);
  EXPECT_GE(flat.cluster_count, 1u);
  EXPECT_LT(flat.error, 1e-16);
}

// ---------------------------------------------------------------------------------------------
// Skinning

TEST(Skinning, QuantisedWeightsSumExactlyToOneUnit) {
  std::mt19937_64 rng(announce_seed(4242));
  for (uint32_t bits : {1u, 4u, 8u, 12u, 16u}) {
    for (int trial = 0; trial < 500; ++trial) {
      const size_t n = 1 + rng() % 9;
      std::vector<double> w(n);
      for (double& x : w) x = (rng() % 4 == 0) ? 0.0 : std::abs(gaussian(rng));
      if (std::accumulate(w.begin(), w.end(), 0.0) == 0) w[0] = 1;
      const std::vector<uint32_t> q = quantise_weights(w, bits);
      ASSERT_EQ(q.size(), n);
      EXPECT_EQ(std::accumulate(q.begin(), q.end(), uint64_t{0}), uint64_t{1} << bits);
      const double sum = std::accumulate(w.begin(), w.end(), 0.0);
      for (size_t i = 0; i < n; ++i) {
        // Largest-remainder rounding is within one unit of the exact scaled weight.
        EXPECT_LT(std::abs(q[i] - w[i] / sum * (1u << bits)), 1.0 + 1e-9);
        if (w[i] == 0) {
          EXPECT_EQ(q[i], 0u);
        }
      }
    }
  }
  EXPECT_EQ(quantise_weights({1.0 / 3, 1.0 / 3, 1.0 / 3}, 8), (std::vector<uint32_t>{86, 85, 85}));
}

TEST(Skinning, SmoothBlendIsPredictedBetterThanHardAssignment) {
  // Two parts joined by a blend zone: the vertices there follow a mix of both rigid motions, which
  // no single cluster affine predicts but skinning does.
  std::mt19937_64 rng(announce_seed(31337));
  Articulated m = make_articulated(2, 12, rng);
  const Articulated left = make_articulated(1, 12, rng);  // a second motion for the same grid
  for (size_t f = 0; f < m.frames.size(); ++f) {
    for (size_t v = 0; v < m.frames[f].size(); ++v) {
      const double x = m.frames[0][v][0];
      const double s = std::clamp((x - 16.0) / 4.0, 0.0, 1.0);  // 0 left, 1 right of the zone
      for (size_t c = 0; c < 3; ++c) {
        m.frames[f][v][c] = (1 - s) * left.frames[f][v][c] + s * m.frames[f][v][c];
      }
    }
  }
  const Segmentation seg = segment_motion(m.frames, m.triangles, 2);
  const std::vector<VertexSkinning> skin = compute_skinning_weights(m.frames, m.triangles, seg);
  ASSERT_EQ(skin.size(), m.frames[0].size());
  for (size_t v = 0; v < skin.size(); ++v) {
    ASSERT_EQ(skin[v].clusters[0], seg.cluster_of_vertex[v]);
    ASSERT_EQ(skin[v].weights.size(), skin[v].clusters.size());
    EXPECT_NEAR(std::accumulate(skin[v].weights.begin(), skin[v].weights.end(), 0.0), 1.0, 1e-12);
    for (double w : skin[v].weights) EXPECT_GE(w, 0.0);
  }
  constexpr uint32_t kBits = 8;
  const std::vector<SkinnedVertex> q = quantise_skinning(skin, kBits);
  const double hard = affine_prediction_error(m.frames, seg.cluster_of_vertex, seg.affines);
  const double skinned = skinned_prediction_error(m.frames, seg.affines, q, kBits);
  std::printf("blend: hard error %.6g, skinned error %.6g\n", hard, skinned);
  EXPECT_LT(skinned, 0.8 * hard);
}

// Checks the invariants of quantised skinning: exact unit sum, eta = 0 <=> delta weights.
void expect_valid_quantised(const std::vector<SkinnedVertex>& q, const std::vector<uint32_t>& cluster_of_vertex,
                            uint32_t bits, uint32_t max_neighbours) {
  ASSERT_EQ(q.size(), cluster_of_vertex.size());
  for (size_t v = 0; v < q.size(); ++v) {
    ASSERT_FALSE(q[v].weights.empty());
    EXPECT_EQ(q[v].weights[0].cluster, cluster_of_vertex[v]);
    uint64_t sum = 0;
    for (const QuantisedWeight& w : q[v].weights) sum += w.weight;
    EXPECT_EQ(sum, uint64_t{1} << bits) << "vertex " << v;
    EXPECT_LE(q[v].weights.size(), max_neighbours + 1u);
    const bool delta = q[v].weights.size() == 1;
    EXPECT_EQ(q[v].eta, !delta) << "vertex " << v;
  }
}

// ---------------------------------------------------------------------------------------------
// Real data: the chicken crossing sequence.

// A minimal OBJ reader ('v x y z' and 'f a b c' lines, 1-based indices, possibly 'a/b/c').
bool read_obj(const std::string& path, std::vector<Point3>& vertices, std::vector<Triangle>* triangles) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Point3 p{};
      s >> p[0] >> p[1] >> p[2];
      vertices.push_back(p);
    } else if (tag == "f" && triangles != nullptr) {
      Triangle t{};
      for (uint32_t& i : t) {
        std::string corner;
        s >> corner;
        i = static_cast<uint32_t>(std::stoul(corner.substr(0, corner.find('/')))) - 1;
      }
      triangles->push_back(t);
    }
  }
  return true;
}

struct Sequence {
  FrameSequence frames;
  std::vector<Triangle> triangles;
};

// The first `count` frames of the chicken (1.obj is the rest pose), or nothing when absent.
const Sequence* chicken(uint32_t count) {
  static std::vector<std::pair<uint32_t, Sequence>> cache;
  for (const auto& [n, s] : cache) {
    if (n == count) return &s;
  }
  const std::string dir = FAMC_CHICKEN_DIR;
  if (dir.empty()) return nullptr;
  Sequence seq;
  for (uint32_t f = 1; f <= count; ++f) {
    std::vector<Point3> frame;
    if (!read_obj(dir + "/chickenCrossing/" + std::to_string(f) + ".obj", frame, f == 1 ? &seq.triangles : nullptr)) {
      return nullptr;
    }
    seq.frames.push_back(std::move(frame));
  }
  cache.emplace_back(count, std::move(seq));
  return &cache.back().second;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Chicken : public ::testing::Test {
 protected:
  void SetUp() override {
    seq_ = chicken(65);
    if (seq_ == nullptr) GTEST_SKIP() << "chicken sequence not available";
    ASSERT_EQ(seq_->frames[0].size(), 3030u);
    ASSERT_EQ(seq_->triangles.size(), 5664u);
  }
  const Sequence* seq_ = nullptr;
};

TEST_F(Chicken, SixteenClustersPredictThreeTimesBetterThanOneAndSkinningBetterStill) {
  const Segmentation one = segment_motion(seq_->frames, seq_->triangles, 1);
  auto start = std::chrono::steady_clock::now();
  const Segmentation seg = segment_motion(seq_->frames, seq_->triangles, 16);
  const double segmentation_time = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const std::vector<VertexSkinning> skin = compute_skinning_weights(seq_->frames, seq_->triangles, seg);
  constexpr uint32_t kBits = 8;
  const std::vector<SkinnedVertex> q = quantise_skinning(skin, kBits);
  const double skinning_time = seconds_since(start);
  const double skinned = skinned_prediction_error(seq_->frames, seg.affines, q, kBits);
  const size_t eta_count = static_cast<size_t>(std::count_if(q.begin(), q.end(), [](const SkinnedVertex& s) { return s.eta; }));
  std::printf("chicken 65 frames: K=1 error %.6g; K=16 -> K'=%u error %.6g (%.2fx lower, %u iterations, %.3f s); "
              "skinned error %.6g (%.2fx lower than hard, %zu eta=1 vertices, %.3f s)\n",
              one.error, seg.cluster_count, seg.error, one.error / seg.error, seg.iterations, segmentation_time,
              skinned, seg.error / skinned, eta_count, skinning_time);
  EXPECT_EQ(one.cluster_count, 1u);
  EXPECT_GE(seg.cluster_count, 12u);
  EXPECT_LE(seg.cluster_count, 16u);
  EXPECT_GE(one.error, 3.0 * seg.error);
  EXPECT_LT(skinned, seg.error);
  expect_first_appearance_order(seg);
  expect_valid_quantised(q, seg.cluster_of_vertex, kBits, SkinningOptions{}.max_neighbours);
}

TEST_F(Chicken, OutputIsDeterministic) {
  const Segmentation a = segment_motion(seq_->frames, seq_->triangles, 16);
  const Segmentation b = segment_motion(seq_->frames, seq_->triangles, 16);
  EXPECT_EQ(a.cluster_of_vertex, b.cluster_of_vertex);
  EXPECT_EQ(a.adjacency, b.adjacency);
  EXPECT_EQ(a.error, b.error);
  ASSERT_EQ(a.affines.size(), b.affines.size());
  for (size_t k = 0; k < a.affines.size(); ++k) {
    for (size_t f = 0; f < a.affines[k].size(); ++f) {
      EXPECT_EQ(a.affines[k][f].parameters(), b.affines[k][f].parameters());
    }
  }
  const auto qa = quantise_skinning(compute_skinning_weights(seq_->frames, seq_->triangles, a), 8);
  const auto qb = quantise_skinning(compute_skinning_weights(seq_->frames, seq_->triangles, b), 8);
  ASSERT_EQ(qa.size(), qb.size());
  for (size_t v = 0; v < qa.size(); ++v) {
    EXPECT_EQ(qa[v].eta, qb[v].eta);
    ASSERT_EQ(qa[v].weights.size(), qb[v].weights.size());
    for (size_t i = 0; i < qa[v].weights.size(); ++i) {
      EXPECT_EQ(qa[v].weights[i].cluster, qb[v].weights[i].cluster);
      EXPECT_EQ(qa[v].weights[i].weight, qb[v].weights[i].weight);
    }
  }
}

TEST_F(Chicken, QuantisedWeightsAreExactAndNeighbourCountIsLimited) {
  const Segmentation seg = segment_motion(seq_->frames, seq_->triangles, 24);
  for (uint32_t max_neighbours : {1u, 2u, 8u}) {
    SkinningOptions options;
    options.max_neighbours = max_neighbours;
    const std::vector<VertexSkinning> skin = compute_skinning_weights(seq_->frames, seq_->triangles, seg, options);
    for (uint32_t bits : {4u, 8u, 10u}) {
      SCOPED_TRACE("max_neighbours " + std::to_string(max_neighbours) + " bits " + std::to_string(bits));
      expect_valid_quantised(quantise_skinning(skin, bits), seg.cluster_of_vertex, bits, max_neighbours);
    }
  }
}

TEST_F(Chicken, ChoosesAClusterCount) {
  const auto start = std::chrono::steady_clock::now();
  const ClusterCountChoice choice = choose_cluster_count(seq_->frames, seq_->triangles);
  std::printf("chicken 65 frames: chose K'=%u in %.3f s; trials:", choice.segmentation.cluster_count, seconds_since(start));
  for (const auto& [k, e] : choice.trials) std::printf(" K=%u:%.4g", k, e);
  std::printf("\n");
  ASSERT_GE(choice.trials.size(), 2u);
  EXPECT_GT(choice.segmentation.cluster_count, 1u);
  EXPECT_LE(choice.segmentation.cluster_count, 64u);
  // Every accepted step improved by at least min_relative_gain; the chosen count is the last one.
  const double keep = 1.0 - ClusterCountOptions{}.min_relative_gain;
  const size_t accepted = choice.trials.size() - (choice.trials.back().second < keep * choice.trials[choice.trials.size() - 2].second ? 1 : 2);
  for (size_t i = 1; i <= accepted; ++i) EXPECT_LT(choice.trials[i].second, keep * choice.trials[i - 1].second);
  EXPECT_EQ(choice.segmentation.error, choice.trials[accepted].second);
  // The chosen segmentation is exactly what segment_motion gives for that count.
  const Segmentation direct = segment_motion(seq_->frames, seq_->triangles, choice.trials[accepted].first);
  EXPECT_EQ(direct.cluster_of_vertex, choice.segmentation.cluster_of_vertex);
  EXPECT_EQ(direct.error, choice.segmentation.error);
}

}  // namespace
}  // namespace famc
