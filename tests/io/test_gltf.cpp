// glTF input (io/gltf_reader.h, through read_animation). Morph targets: a tiny glTF written here
// (JSON with a base64 buffer: 3 vertices, 2 morph targets, 3 keyframes) against positions derived by
// hand, for every interpolation, sparse targets and keyframe or fps sampling; one test per kind of
// bad input; and the three.js horse (Horse.glb from ../shared/data, skipped when absent) against an
// independent reading of its binary chunk. Skins: a tiny skinned model written here (a two-joint
// chain under an armature, two JOINTS/WEIGHTS sets, slerp and step channels, animations split per
// channel or a second clip) against positions derived by hand; bad skinned inputs; and the real
// RiggedFigure (data/rigged-figure) against an independent evaluation with Eigen, and a rigidity
// property.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "io/gltf_reader.h"
#include "io/mesh_io.h"
#include "test_corpus.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

class TempDir {
 public:
  TempDir() {
    std::random_device entropy;
    path_ = fs::temp_directory_path() / ("famc_test_gltf_" + std::to_string(entropy()) + std::to_string(entropy()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string base64(const std::vector<uint8_t>& data) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const uint32_t b0 = data[i], b1 = i + 1 < data.size() ? data[i + 1] : 0, b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < data.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

// Builds a glTF buffer piece by piece and records a buffer view for each piece.
struct BufferBuilder {
  std::vector<uint8_t> bytes;
  nlohmann::json views = nlohmann::json::array();

  int add_floats(const std::vector<float>& values) {
    const std::size_t offset = bytes.size();
    bytes.resize(offset + 4 * values.size());
    std::memcpy(bytes.data() + offset, values.data(), 4 * values.size());
    return add_view(offset);
  }
  template <typename T>
  int add_ints(const std::vector<T>& values) {
    const std::size_t offset = bytes.size();
    bytes.resize(offset + sizeof(T) * values.size());
    std::memcpy(bytes.data() + offset, values.data(), sizeof(T) * values.size());
    return add_view(offset);
  }
  int add_view(std::size_t offset) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size() - offset}});
    while (bytes.size() % 4 != 0) bytes.push_back(0);  // keep every view 4-byte aligned
    return static_cast<int>(views.size()) - 1;
  }
};

// The tiny animation: base v0 (0,0,0), v1 (1,0,0), v2 (0,1,0); target 0 moves v0 by (0,0,1) and v2 by
// (1,0,0); target 1 moves v0 by (0,2,0) and v1 by (0,0,-1). Keyframes at t = 0, 1, 2 s with weights
// (0,0), (1,0), (0.5,1).
struct TinyOptions {
  std::string interpolation = "LINEAR";
  std::vector<float> output = {0, 0, 1, 0, 0.5f, 1};  // the sampler output (CUBICSPLINE: 3 per target per key)
  std::vector<float> times = {0, 1, 2};
  bool sparse_target1 = false;  // target 1 as a sparse accessor without a buffer view
  bool with_targets = true;
  bool with_animation = true;
  uint16_t last_index = 2;
};

nlohmann::json tiny_gltf_json(const TinyOptions& o) {
  BufferBuilder b;
  nlohmann::json accessors = nlohmann::json::array();
  auto vec3 = [&](int view, int count) {
    accessors.push_back({{"bufferView", view}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}});
    return static_cast<int>(accessors.size()) - 1;
  };
  const int pos = vec3(b.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}), 3);
  accessors[pos]["min"] = nlohmann::json::array({0, 0, 0});
  accessors[pos]["max"] = nlohmann::json::array({1, 1, 0});
  const int t0 = vec3(b.add_floats({0, 0, 1, 0, 0, 0, 1, 0, 0}), 3);
  int t1;
  if (o.sparse_target1) {
    const int idx_view = b.add_ints<uint16_t>({0, 1});
    const int val_view = b.add_floats({0, 2, 0, 0, 0, -1});
    accessors.push_back({{"componentType", 5126},
                         {"count", 3},
                         {"type", "VEC3"},
                         {"sparse", nlohmann::json::object(
                                        {{"count", 2},
                                         {"indices", {{"bufferView", idx_view}, {"componentType", 5123}}},
                                         {"values", nlohmann::json::object({{"bufferView", val_view}})}})}});
    t1 = static_cast<int>(accessors.size()) - 1;
  } else {
    t1 = vec3(b.add_floats({0, 2, 0, 0, 0, -1, 0, 0, 0}), 3);
  }
  accessors.push_back({{"bufferView", b.add_ints<uint16_t>({0, 1, o.last_index})},
                       {"componentType", 5123},
                       {"count", 3},
                       {"type", "SCALAR"}});
  const int indices = static_cast<int>(accessors.size()) - 1;
  accessors.push_back({{"bufferView", b.add_floats(o.times)},
                       {"componentType", 5126},
                       {"count", o.times.size()},
                       {"type", "SCALAR"},
                       {"min", nlohmann::json::array({o.times.front()})},
                       {"max", nlohmann::json::array({o.times.back()})}});
  const int input = static_cast<int>(accessors.size()) - 1;
  accessors.push_back(
      {{"bufferView", b.add_floats(o.output)}, {"componentType", 5126}, {"count", o.output.size()}, {"type", "SCALAR"}});
  const int output = static_cast<int>(accessors.size()) - 1;

  using nlohmann::json;
  json primitive = {{"attributes", {{"POSITION", pos}}}, {"indices", indices}, {"mode", 4}};
  if (o.with_targets)
    primitive["targets"] = json::array({json::object({{"POSITION", t0}}), json::object({{"POSITION", t1}})});
  json gltf = json::object();
  gltf["asset"] = json::object({{"version", "2.0"}});
  gltf["scene"] = 0;
  gltf["scenes"] = json::array({json::object({{"nodes", json::array({0})}})});
  gltf["nodes"] = json::array({json::object({{"mesh", 0}})});
  gltf["meshes"] = json::array({json::object({{"primitives", json::array({primitive})}})});
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = b.views;
  gltf["buffers"] = json::array({json::object(
      {{"byteLength", b.bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(b.bytes)}})});
  if (o.with_animation) {
    json sampler = {{"input", input}, {"output", output}, {"interpolation", o.interpolation}};
    json target = {{"node", 0}, {"path", "weights"}};
    json channel = {{"sampler", 0}, {"target", target}};
    gltf["animations"] = json::array(
        {json::object({{"samplers", json::array({sampler})}, {"channels", json::array({channel})}})});
  }
  return gltf;
}

std::string write_tiny(const TempDir& dir, const TinyOptions& o, const std::string& name = "tiny.gltf") {
  const std::string path = dir.file(name);
  std::ofstream(path) << tiny_gltf_json(o).dump(1);
  return path;
}

using Frame = std::vector<Position>;

// Base + w0 * target 0 + w1 * target 1, by hand.
Frame tiny_frame(double w0, double w1) {
  return {{0, 2 * w1, w0}, {1, 0, -w1}, {w0, 1, 0}};
}

void expect_frames(const AnimatedMesh& mesh, const std::vector<Frame>& expected) {
  ASSERT_EQ(mesh.frames.size(), expected.size());
  for (std::size_t f = 0; f < expected.size(); ++f)
    for (std::size_t v = 0; v < 3; ++v)
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(mesh.frames[f][v][c], expected[f][v][c], 1e-12) << "frame " << f << " vertex " << v << " axis " << c;
}

ReadOptions fps(double f) {
  ReadOptions o;
  o.fps = f;
  return o;
}

#define SKIP_WITHOUT_GLTF() \
  if (!gltf_input_supported()) GTEST_SKIP() << "famc built without tinygltf (libtinygltf-dev)"

TEST(Gltf, Extensions) {
  EXPECT_TRUE(is_gltf_path("a/b/Horse.glb"));
  EXPECT_TRUE(is_gltf_path("x.GLTF"));
  EXPECT_FALSE(is_gltf_path("x.obj"));
  EXPECT_FALSE(is_gltf_path("dir.glb/frames"));
}

TEST(Gltf, TinyAtKeyframes) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  const AnimatedMesh mesh = read_animation(write_tiny(dir, {}));
  EXPECT_EQ(mesh.num_vertices, 3u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  // Frame 1: (0,0,1), (1,0,0), (1,1,0); frame 2: (0,2,0.5), (1,0,-1), (0.5,1,0).
  expect_frames(mesh, {tiny_frame(0, 0), tiny_frame(1, 0), tiny_frame(0.5, 1)});
  EXPECT_EQ(mesh.frames[1][2], (Position{1, 1, 0}));
  EXPECT_EQ(mesh.frames[2][0], (Position{0, 2, 0.5}));
}

TEST(Gltf, TinyLinearAtFps) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  // t = 0, 0.5, 1, 1.5, 2: at 1.5 the weights are halfway between (1,0) and (0.5,1).
  const AnimatedMesh mesh = read_animation(write_tiny(dir, {}), "", fps(2.0));
  expect_frames(mesh, {tiny_frame(0, 0), tiny_frame(0.5, 0), tiny_frame(1, 0), tiny_frame(0.75, 0.5),
                       tiny_frame(0.5, 1)});
  // 3 fps: t = 0, 1/3, ..., 2 (7 frames; the last sample lands on the last keyframe).
  const AnimatedMesh mesh3 = read_gltf_animation(write_tiny(dir, {}), 3.0);
  ASSERT_EQ(mesh3.frames.size(), 7u);
  expect_frames(AnimatedMesh{3, {}, {mesh3.frames[1], mesh3.frames[6]}}, {tiny_frame(1.0 / 3, 0), tiny_frame(0.5, 1)});
  // 0.8 fps: t = 0, 1.25 (the next sample, 2.5, is past the end).
  const AnimatedMesh slow = read_gltf_animation(write_tiny(dir, {}), 0.8);
  expect_frames(slow, {tiny_frame(0, 0), tiny_frame(0.875, 0.25)});
}

TEST(Gltf, TinyStep) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  TinyOptions o;
  o.interpolation = "STEP";
  expect_frames(read_animation(write_tiny(dir, o), "", fps(2.0)),
                {tiny_frame(0, 0), tiny_frame(0, 0), tiny_frame(1, 0), tiny_frame(1, 0), tiny_frame(0.5, 1)});
}

TEST(Gltf, TinyCubicSpline) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  TinyOptions o;
  o.interpolation = "CUBICSPLINE";
  // Per key: in-tangents (2 targets), values, out-tangents. Key 0 leaves target 0 with slope 2,
  // key 1 enters target 0 with slope -4; everything else has zero slope.
  o.output = {0, 0, 0, 0, 2, 0,    //
              -4, 0, 1, 0, 0, 0,   //
              0, 0, 0.5f, 1, 0, 0};
  // At t = 0.5 (s = 0.5, interval 1): h00 = h01 = 0.5, h10 = 0.125, h11 = -0.125, so
  // w0 = 0.5*0 + 0.125*2 + 0.5*1 + (-0.125)*(-4) = 1.25, w1 = 0. At t = 1.5: w0 = 0.75, w1 = 0.5.
  expect_frames(read_animation(write_tiny(dir, o), "", fps(2.0)),
                {tiny_frame(0, 0), tiny_frame(1.25, 0), tiny_frame(1, 0), tiny_frame(0.75, 0.5), tiny_frame(0.5, 1)});
  // At the keyframes, the values alone.
  expect_frames(read_animation(write_tiny(dir, o)), {tiny_frame(0, 0), tiny_frame(1, 0), tiny_frame(0.5, 1)});
}

TEST(Gltf, SparseTarget) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  TinyOptions o;
  o.sparse_target1 = true;
  expect_frames(read_animation(write_tiny(dir, o)), {tiny_frame(0, 0), tiny_frame(1, 0), tiny_frame(0.5, 1)});
}

TEST(Gltf, TimesNeedNotStartAtZero) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  TinyOptions o;
  o.times = {10, 11, 12};
  expect_frames(read_animation(write_tiny(dir, o), "", fps(2.0)), {tiny_frame(0, 0), tiny_frame(0.5, 0), tiny_frame(1, 0),
                                                              tiny_frame(0.75, 0.5), tiny_frame(0.5, 1)});
}

// Runs fn, which must throw InputError naming `path` and containing `what`.
template <typename Fn>
void expect_input_error(Fn fn, const std::string& path, const std::string& what) {
  try {
    fn();
    ADD_FAILURE() << "no InputError; expected one containing '" << what << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Gltf, BadInputs) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  auto bad = [&](TinyOptions o, const std::string& what, const std::string& name) {
    const std::string path = write_tiny(dir, o, name);
    expect_input_error([&] { read_animation(path); }, path, what);
  };
  TinyOptions o;
  o.with_targets = false;
  bad(o, "no mesh primitive has morph targets or a skin", "no_targets.gltf");
  o = {};
  o.with_animation = false;
  bad(o, "no animation channel drives the morph weights", "no_animation.gltf");
  o = {};
  o.interpolation = "BEZIER";
  bad(o, "unknown interpolation \"BEZIER\"", "interp.gltf");
  o = {};
  o.output = {0, 0, 1, 0, 0.5f};
  bad(o, "5 output values for 3 keyframes and 2 morph targets (expected 6)", "weights.gltf");
  o = {};
  o.interpolation = "CUBICSPLINE";  // 6 values, but CUBICSPLINE needs 18
  bad(o, "(expected 18)", "cubic_count.gltf");
  o = {};
  o.last_index = 3;
  bad(o, "index 3 names no vertex", "index.gltf");
  o = {};
  o.times = {0, 1, 1};
  bad(o, "keyframe times do not increase strictly", "times.gltf");

  const std::string garbage = dir.file("garbage.glb");
  std::ofstream(garbage) << "glTF not really";
  expect_input_error([&] { read_animation(garbage); }, garbage, "not a readable glTF 2.0 binary");
  const std::string json_garbage = dir.file("garbage.gltf");
  std::ofstream(json_garbage) << "{ not json";
  expect_input_error([&] { read_animation(json_garbage); }, json_garbage, "not a readable glTF 2.0 JSON");

  const std::string good = write_tiny(dir, {}, "good.gltf");
  expect_input_error([&] { read_animation(good, "frames.pc2"); }, good, "cannot be combined with a glTF file");
  EXPECT_THROW(read_gltf_animation(good, -1.0), std::invalid_argument);
  EXPECT_THROW(read_gltf_animation(good, std::nan("")), std::invalid_argument);
  expect_input_error([&] { read_gltf_animation(good, 1e7); }, good, "more than");
}

TEST(Gltf, FpsOnlyForGltf) {
  TempDir dir;
  const std::string obj = dir.file("one.obj");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expect_input_error([&] { read_animation(obj, "", fps(30.0)); }, obj, "applies only to glTF input");
  EXPECT_EQ(read_animation(obj).frames.size(), 1u);
}

uint32_t le32(const std::string& s, std::size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Skinned meshes

// A skinned model built here: an armature node at (0, 0, 5) holding joint 0, which holds joint 1 at
// (0, 1, 0); the mesh node (translated by (100, 0, 0), which glTF says to ignore) shows 4 vertices:
// v0 (0,0,0) and v1 (0,1,0) and v3 (0,2,0) on joints 0, 1, 1; v2 (1,1,0) half on each, its second
// joint in a JOINTS_1 / WEIGHTS_1 set. The inverse bind matrices undo the bind pose: T(0,0,-5) and
// T(0,-1,-5). The animation moves joint 0 by (t, 0, 0) (keys at 0, 0.5, 1) and turns joint 1 about
// z by 180 degrees * t (keys at 0 and 1: the quaternions (0,0,0,1) and (0,0,1,0), both exact).
struct SkinOptions {
  std::string translation_interpolation = "LINEAR";
  bool split_animations = false;  // one animation per channel, as COLLADA exporters write them
  bool extra_clip = false;        // a second animation driving joint 0 again: another clip
  bool animated_matrix = false;   // joint 1 given by a matrix, and still animated
  bool second_parent = false;     // the armature also lists joint 1 as its child
  bool with_animation = true;
  uint16_t v3_joint = 1;
};

nlohmann::json skinned_gltf_json(const SkinOptions& o) {
  using nlohmann::json;
  BufferBuilder b;
  json accessors = json::array();
  auto accessor = [&](int view, int component, int count, const char* type) {
    accessors.push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return static_cast<int>(accessors.size()) - 1;
  };
  const int pos = accessor(b.add_floats({0, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}), 5126, 4, "VEC3");
  accessors[pos]["min"] = json::array({0, 0, 0});
  accessors[pos]["max"] = json::array({1, 2, 0});
  const int indices = accessor(b.add_ints<uint16_t>({0, 1, 2, 1, 3, 2}), 5123, 6, "SCALAR");
  const int joints0 = accessor(b.add_ints<uint16_t>({0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, o.v3_joint, 0, 0, 0}), 5123, 4, "VEC4");
  const int weights0 = accessor(b.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0, 0, 0, 1, 0, 0, 0}), 5126, 4, "VEC4");
  const int joints1 = accessor(b.add_ints<uint16_t>({0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}), 5123, 4, "VEC4");
  const int weights1 = accessor(b.add_floats({0, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0, 0, 0}), 5126, 4, "VEC4");
  const int ibm = accessor(b.add_floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1,  //
                                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, -5, 1}),
                           5126, 2, "MAT4");
  const int t_times = accessor(b.add_floats({0, 0.5f, 1}), 5126, 3, "SCALAR");
  accessors[t_times]["min"] = json::array({0});
  accessors[t_times]["max"] = json::array({1});
  const int t_values = accessor(b.add_floats({0, 0, 0, 0.5f, 0, 0, 1, 0, 0}), 5126, 3, "VEC3");
  const int r_times = accessor(b.add_floats({0, 1}), 5126, 2, "SCALAR");
  accessors[r_times]["min"] = json::array({0});
  accessors[r_times]["max"] = json::array({1});
  const int r_values = accessor(b.add_floats({0, 0, 0, 1, 0, 0, 1, 0}), 5126, 2, "VEC4");
  const int clip_values = accessor(b.add_floats({0, 0, 0, 0, 0, 7, 0, 0, 0}), 5126, 3, "VEC3");

  json gltf = json::object();
  gltf["asset"] = {{"version", "2.0"}};
  gltf["scene"] = 0;
  gltf["scenes"] = json::array({json{{"nodes", json::array({0, 3})}}});
  json armature = {{"translation", json::array({0, 0, 5})}, {"children", json::array({1})}};
  if (o.second_parent) armature["children"].push_back(2);
  json joint1 = {{"translation", json::array({0, 1, 0})}};
  if (o.animated_matrix) joint1 = {{"matrix", json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1})}};
  gltf["nodes"] = json::array({armature, json{{"children", json::array({2})}}, joint1,
                               json{{"mesh", 0}, {"skin", 0}, {"translation", json::array({100, 0, 0})}}});
  gltf["skins"] = json::array({json{{"joints", json::array({1, 2})}, {"inverseBindMatrices", ibm}}});
  gltf["meshes"] = json::array({json{
      {"primitives", json::array({json{{"attributes",
                                        {{"POSITION", pos}, {"JOINTS_0", joints0}, {"WEIGHTS_0", weights0},
                                         {"JOINTS_1", joints1}, {"WEIGHTS_1", weights1}}},
                                       {"indices", indices},
                                       {"mode", 4}}})}}});
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = b.views;
  gltf["buffers"] = json::array(
      {json{{"byteLength", b.bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(b.bytes)}}});
  if (o.with_animation) {
    const json translation_sampler = {{"input", t_times}, {"output", t_values}, {"interpolation", o.translation_interpolation}};
    const json rotation_sampler = {{"input", r_times}, {"output", r_values}, {"interpolation", "LINEAR"}};
    const json translation_channel = {{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}};
    json animations = json::array();
    if (o.split_animations) {
      animations.push_back({{"samplers", json::array({translation_sampler})}, {"channels", json::array({translation_channel})}});
      animations.push_back({{"samplers", json::array({rotation_sampler})},
                            {"channels", json::array({json{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}});
    } else {
      animations.push_back({{"samplers", json::array({translation_sampler, rotation_sampler})},
                            {"channels", json::array({translation_channel,
                                                      json{{"sampler", 1}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}});
    }
    if (o.extra_clip)
      animations.push_back({{"samplers", json::array({json{{"input", t_times}, {"output", clip_values}, {"interpolation", "LINEAR"}}})},
                            {"channels", json::array({translation_channel})}});
    gltf["animations"] = animations;
  }
  return gltf;
}

std::string write_skinned(const TempDir& dir, const SkinOptions& o, const std::string& name = "skinned.gltf") {
  const std::string path = dir.file(name);
  std::ofstream(path) << skinned_gltf_json(o).dump(1);
  return path;
}

// The skinned positions at time t, derived by hand from the model above: joint 0's matrix is
// T(t, 0, 0), joint 1's T(t, 1, 0) Rz(a) T(0, -1, 0) with a = pi t (the armature's offset cancels
// against the inverse bind matrices).
Frame skinned_frame(double t, double a) {
  return {{t, 0, 0}, {t, 1, 0}, {(1 + 2 * t + std::cos(a)) / 2, (2 + std::sin(a)) / 2, 0}, {t - std::sin(a), 1 + std::cos(a), 0}};
}

void expect_skinned_frames(const AnimatedMesh& mesh, const std::vector<double>& times) {
  ASSERT_EQ(mesh.frames.size(), times.size());
  for (std::size_t f = 0; f < times.size(); ++f) {
    const Frame want = skinned_frame(times[f], std::acos(-1.0) * times[f]);
    for (std::size_t v = 0; v < 4; ++v)
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(mesh.frames[f][v][c], want[v][c], 1e-12) << "t " << times[f] << " vertex " << v << " axis " << c;
  }
}

TEST(GltfSkin, TinySkinnedModelAtKeyframesAndFps) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  const std::string path = write_skinned(dir, {});
  // Keyframes: the union of the channels' times.
  const AnimatedMesh keys = read_animation(path);
  EXPECT_EQ(keys.num_vertices, 4u);
  EXPECT_EQ(keys.triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
  expect_skinned_frames(keys, {0, 0.5, 1});
  // 4 fps: t = 0.25 turns joint 1 by 45 degrees by slerp (a normalised linear blend of the two
  // quaternions would give 36.87 degrees).
  expect_skinned_frames(read_animation(path, "", fps(4)), {0, 0.25, 0.5, 0.75, 1});
  // Channels in one animation each are one clip, read together.
  SkinOptions split;
  split.split_animations = true;
  expect_skinned_frames(read_animation(write_skinned(dir, split, "split.gltf"), "", fps(4)), {0, 0.25, 0.5, 0.75, 1});
}

TEST(GltfSkin, StepInterpolationHoldsTheKeyframeBefore) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  SkinOptions o;
  o.translation_interpolation = "STEP";
  const AnimatedMesh mesh = read_animation(write_skinned(dir, o), "", fps(4));
  ASSERT_EQ(mesh.frames.size(), 5u);
  // At t = 0.75 the translation is the key at 0.5: v0 = (0.5, 0, 0), v1 = (0.5, 1, 0).
  EXPECT_NEAR(mesh.frames[3][0][0], 0.5, 1e-12);
  EXPECT_NEAR(mesh.frames[3][1][0], 0.5, 1e-12);
  EXPECT_NEAR(mesh.frames[3][1][1], 1.0, 1e-12);
  EXPECT_NEAR(mesh.frames[1][0][0], 0.0, 1e-12);
}

TEST(GltfSkin, AnotherClipIsLeftOutAndSaidSo) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  SkinOptions o;
  o.extra_clip = true;
  ReadOptions r = fps(4);
  std::vector<std::string> warnings;
  r.warn = [&](const std::string& w) { warnings.push_back(w); };
  expect_skinned_frames(read_animation(write_skinned(dir, o), "", r), {0, 0.25, 0.5, 0.75, 1});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 more animations move the skeleton"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("only animation 0 is read"), std::string::npos) << warnings[0];
}

TEST(GltfSkin, BadSkinnedInputs) {
  SKIP_WITHOUT_GLTF();
  TempDir dir;
  auto bad = [&](SkinOptions o, const std::string& what, const std::string& name) {
    const std::string path = write_skinned(dir, o, name);
    expect_input_error([&] { read_animation(path); }, path, what);
  };
  SkinOptions o;
  o.v3_joint = 5;
  bad(o, "vertex 3 names joint 5 of a skin of 2 joints", "joint.gltf");
  o = {};
  o.animated_matrix = true;
  bad(o, "an animation drives the rotation of node 2, which has a matrix", "matrix.gltf");
  o = {};
  o.second_parent = true;
  bad(o, "node 2 has two parents", "parents.gltf");
  o = {};
  o.with_animation = false;
  bad(o, "no animation moves the joints of the skin", "still.gltf");
}

// ---------------------------------------------------------------------------------------------
// RiggedFigure: a real skinned model (data/rigged-figure), against an independent evaluation here:
// the GLB read by hand, the transforms and the slerp with Eigen.

#ifndef FAMC_RIGGED_FIGURE
#define FAMC_RIGGED_FIGURE ""
#endif

struct Glb {
  nlohmann::json j;
  std::string bin;
  explicit Glb(const std::string& path) {
    const std::string data = test::read_text(path);
    const uint32_t json_len = le32(data, 12);
    j = nlohmann::json::parse(data.substr(20, json_len));
    bin = data.substr(20 + json_len + 8);
  }
  // Accessor `a` as doubles: float, or unsigned byte / short (not normalized), any byte stride.
  std::vector<double> read(int a) const {
    const auto& acc = j["accessors"][a];
    const auto& view = j["bufferViews"][acc["bufferView"].get<int>()];
    static const std::map<std::string, int> kComponents = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
    const int n = kComponents.at(acc["type"]);
    const int ct = acc["componentType"];
    const std::size_t size = ct == 5126 ? 4 : ct == 5123 ? 2 : 1;
    const std::size_t stride = view.value("byteStride", n * size);
    const std::size_t base = view.value("byteOffset", std::size_t{0}) + acc.value("byteOffset", std::size_t{0});
    std::vector<double> out;
    for (std::size_t e = 0; e < acc["count"].get<std::size_t>(); ++e)
      for (int c = 0; c < n; ++c) {
        const char* p = bin.data() + base + e * stride + static_cast<std::size_t>(c) * size;
        if (ct == 5126) {
          float f;
          std::memcpy(&f, p, 4);
          out.push_back(f);
        } else if (ct == 5123) {
          uint16_t u;
          std::memcpy(&u, p, 2);
          out.push_back(u);
        } else {
          out.push_back(static_cast<uint8_t>(*p));
        }
      }
    return out;
  }
};

// The positions of the skinned mesh at time t, by the glTF rules, written independently of the
// reader: Eigen transforms, Eigen's slerp, recursion over the children lists.
std::vector<Eigen::Vector3d> reference_pose(const Glb& g, double t) {
  const auto& nodes = g.j["nodes"];
  const std::size_t count = nodes.size();
  std::vector<Eigen::Vector3d> translation(count, Eigen::Vector3d::Zero()), scale(count, Eigen::Vector3d::Ones());
  std::vector<Eigen::Quaterniond> rotation(count, Eigen::Quaterniond::Identity());
  for (std::size_t n = 0; n < count; ++n) {
    const auto& node = nodes[n];
    auto vec3 = [&](const char* key) {
      return Eigen::Vector3d(node[key][0].get<double>(), node[key][1].get<double>(), node[key][2].get<double>());
    };
    if (node.contains("translation")) translation[n] = vec3("translation");
    if (node.contains("scale")) scale[n] = vec3("scale");
    if (node.contains("rotation"))
      rotation[n] = Eigen::Quaterniond(node["rotation"][3].get<double>(), node["rotation"][0].get<double>(),
                                       node["rotation"][1].get<double>(), node["rotation"][2].get<double>());
  }
  for (const auto& anim : g.j["animations"])
    for (const auto& ch : anim["channels"]) {
      const auto& sampler = anim["samplers"][ch["sampler"].get<int>()];
      EXPECT_EQ(sampler["interpolation"], "LINEAR");
      const std::vector<double> times = g.read(sampler["input"].get<int>()), values = g.read(sampler["output"].get<int>());
      std::size_t k = 0;
      while (k + 2 < times.size() && times[k + 1] <= t) ++k;
      const double s = std::clamp((t - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0);
      const std::size_t node = ch["target"]["node"];
      const std::string path = ch["target"]["path"];
      if (path == "rotation") {
        const Eigen::Quaterniond a(values[4 * k + 3], values[4 * k], values[4 * k + 1], values[4 * k + 2]);
        const Eigen::Quaterniond b(values[4 * k + 7], values[4 * k + 4], values[4 * k + 5], values[4 * k + 6]);
        rotation[node] = a.normalized().slerp(s, b.normalized());
      } else {
        const Eigen::Vector3d a(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
        const Eigen::Vector3d b(values[3 * k + 3], values[3 * k + 4], values[3 * k + 5]);
        (path == "translation" ? translation : scale)[node] = a + s * (b - a);
      }
    }
  std::vector<Eigen::Matrix4d> global(count);
  std::function<void(std::size_t, const Eigen::Matrix4d&)> visit = [&](std::size_t n, const Eigen::Matrix4d& parent) {
    Eigen::Matrix4d local;
    if (nodes[n].contains("matrix")) {
      for (int i = 0; i < 16; ++i) local(i % 4, i / 4) = nodes[n]["matrix"][i].get<double>();
    } else {
      local = (Eigen::Translation3d(translation[n]) * rotation[n].normalized() * Eigen::Scaling(scale[n])).matrix();
    }
    global[n] = parent * local;
    for (const auto& c : nodes[n].value("children", nlohmann::json::array())) visit(c.get<std::size_t>(), global[n]);
  };
  for (const auto& root : g.j["scenes"][0]["nodes"]) visit(root.get<std::size_t>(), Eigen::Matrix4d::Identity());
  const auto& skin = g.j["skins"][0];
  const std::vector<double> ibm = g.read(skin["inverseBindMatrices"].get<int>());
  std::vector<Eigen::Matrix4d> joint;
  for (std::size_t i = 0; i < skin["joints"].size(); ++i) {
    Eigen::Matrix4d m;
    for (int e = 0; e < 16; ++e) m(e % 4, e / 4) = ibm[16 * i + static_cast<std::size_t>(e)];
    joint.push_back(global[skin["joints"][i].get<std::size_t>()] * m);
  }
  const auto& attributes = g.j["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<double> pos = g.read(attributes["POSITION"].get<int>()),
                            joints = g.read(attributes["JOINTS_0"].get<int>()),
                            weights = g.read(attributes["WEIGHTS_0"].get<int>());
  std::vector<Eigen::Vector3d> out;
  for (std::size_t v = 0; v < pos.size() / 3; ++v) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (std::size_t i = 0; i < 4; ++i)
      sum += weights[4 * v + i] * (joint[static_cast<std::size_t>(joints[4 * v + i])] *
                                   Eigen::Vector4d(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0));
    out.push_back(sum.head<3>());
  }
  return out;
}

TEST(GltfSkin, RiggedFigureAgainstAnIndependentEvaluation) {
  SKIP_WITHOUT_GLTF();
  const std::string path = FAMC_RIGGED_FIGURE;
  ASSERT_TRUE(fs::exists(path)) << path;
  const Glb g(path);
  ASSERT_EQ(g.j["skins"][0]["joints"].size(), 19u);
  for (const double rate : {0.0, 30.0, 7.0}) {
    std::vector<std::string> warnings;
    ReadOptions o = fps(rate);
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    const AnimatedMesh mesh = read_animation(path, "", o);
    EXPECT_EQ(mesh.num_vertices, 370u);
    EXPECT_EQ(mesh.triangles.size(), 256u);
    // Every channel has keys at 0 and 1.25 s: 2 keyframe frames, floor(1.25 * fps) + 1 sampled ones.
    ASSERT_EQ(mesh.frames.size(), rate == 0 ? 2u : static_cast<std::size_t>(1.25 * rate) + 1) << rate;
    for (std::size_t f = 0; f < mesh.frames.size(); ++f) {
      const double t = rate == 0 ? 1.25 * static_cast<double>(f) : static_cast<double>(f) / rate;
      const std::vector<Eigen::Vector3d> want = reference_pose(g, t);
      for (std::size_t v = 0; v < 370; ++v)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(mesh.frames[f][v][static_cast<std::size_t>(c)], want[v][c], 1e-9)
              << "fps " << rate << " frame " << f << " vertex " << v;
    }
    // The normals and the material are dropped, each said once.
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("attributes NORMAL dropped"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("material 0 dropped"), std::string::npos) << warnings[1];
  }
}

// A property that needs no reference: the vertices bound to a single joint move rigidly, so their
// distances to each other stay as in the first frame (the joints' scales are 1 within 1e-6).
TEST(GltfSkin, RiggedFigureMovesSingleJointPartsRigidly) {
  SKIP_WITHOUT_GLTF();
  const std::string path = FAMC_RIGGED_FIGURE;
  ASSERT_TRUE(fs::exists(path)) << path;
  const Glb g(path);
  const auto& attributes = g.j["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<double> joints = g.read(attributes["JOINTS_0"].get<int>()),
                            weights = g.read(attributes["WEIGHTS_0"].get<int>());
  std::map<int, std::vector<std::size_t>> parts;  // joint -> vertices bound to it alone
  for (std::size_t v = 0; v < joints.size() / 4; ++v)
    if (weights[4 * v] == 1.0) parts[static_cast<int>(joints[4 * v])].push_back(v);
  ASSERT_GE(parts.size(), 4u);  // (4 joints have vertices of their own: 36 in all)
  const AnimatedMesh mesh = read_animation(path, "", fps(24));
  bool moved = false;
  for (const auto& [joint, vs] : parts)
    for (std::size_t f = 1; f < mesh.frames.size(); ++f)
      for (std::size_t i = 1; i < vs.size(); ++i) {
        auto dist = [&](std::size_t frame) {
          const Position& a = mesh.frames[frame][vs[0]];
          const Position& b = mesh.frames[frame][vs[i]];
          return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        };
        EXPECT_NEAR(dist(f), dist(0), 1e-5 * (1 + dist(0))) << "joint " << joint << " frame " << f;
        moved |= mesh.frames[f][vs[i]] != mesh.frames[0][vs[i]];
      }
  EXPECT_TRUE(moved);
}

// ---------------------------------------------------------------------------------------------
// The three.js horse

#ifndef FAMC_HORSE_GLB
#define FAMC_HORSE_GLB ""
#endif

// An independent reading of Horse.glb: the GLB chunks by hand, the JSON with nlohmann, floats
// tightly packed (as this file has them).
struct HorseRef {
  std::vector<float> base;                  // 3V
  std::vector<std::vector<float>> targets;  // T x 3V
  std::vector<float> times;
  std::vector<float> weights;  // keys x T
  std::size_t triangles = 0;
};

HorseRef read_horse_by_hand(const std::string& path) {
  const std::string data = test::read_text(path);
  if (data.size() < 20 || data.compare(0, 4, "glTF") != 0) throw std::runtime_error("not a GLB");
  const uint32_t json_len = le32(data, 12);
  const nlohmann::json j = nlohmann::json::parse(data.substr(20, json_len));
  const std::size_t bin = 20 + json_len + 8;  // past the BIN chunk's header
  auto floats = [&](int accessor) {
    const auto& a = j["accessors"][accessor];
    const auto& view = j["bufferViews"][a["bufferView"].get<int>()];
    const std::size_t n = a["count"].get<std::size_t>() * (a["type"] == "VEC3" ? 3 : 1);
    const std::size_t packed = a["type"] == "VEC3" ? 12 : 4;
    if (a["componentType"] != 5126 || view.value("byteStride", packed) != packed)
      throw std::runtime_error("unexpected layout");
    std::vector<float> out(n);
    std::memcpy(out.data(), data.data() + bin + view.value("byteOffset", 0) + a.value("byteOffset", 0), 4 * n);
    return out;
  };
  HorseRef ref;
  const auto& prim = j["meshes"][0]["primitives"][0];
  ref.base = floats(prim["attributes"]["POSITION"].get<int>());
  for (const auto& t : prim["targets"]) ref.targets.push_back(floats(t["POSITION"].get<int>()));
  const auto& sampler = j["animations"][0]["samplers"][0];
  ref.times = floats(sampler["input"].get<int>());
  ref.weights = floats(sampler["output"].get<int>());
  ref.triangles = j["accessors"][prim["indices"].get<int>()]["count"].get<std::size_t>() / 3;
  return ref;
}

TEST(Gltf, ThreeJsHorse) {
  SKIP_WITHOUT_GLTF();
  const std::string path = FAMC_HORSE_GLB;
  if (path.empty() || !fs::exists(path)) GTEST_SKIP() << "Horse.glb absent (../shared/data/threejs-horse-morph)";
  const HorseRef ref = read_horse_by_hand(path);
  ASSERT_EQ(ref.base.size(), 3u * 796);
  ASSERT_EQ(ref.targets.size(), 15u);
  ASSERT_EQ(ref.times.size(), 16u);

  const AnimatedMesh mesh = read_animation(path);
  EXPECT_EQ(mesh.num_vertices, 796u);
  EXPECT_EQ(mesh.triangles.size(), 984u);
  EXPECT_EQ(mesh.triangles.size(), ref.triangles);
  ASSERT_EQ(mesh.frames.size(), 16u);  // one frame per keyframe, t = 0 .. 1.5 s
  const std::size_t T = ref.targets.size();
  for (std::size_t f = 0; f < mesh.frames.size(); ++f) {
    ASSERT_EQ(mesh.frames[f].size(), 796u);
    for (std::size_t v = 0; v < 796; ++v) {
      for (std::size_t c = 0; c < 3; ++c) {
        double expected = ref.base[3 * v + c];
        for (std::size_t i = 0; i < T; ++i) expected += double{ref.weights[f * T + i]} * ref.targets[i][3 * v + c];
        ASSERT_TRUE(std::isfinite(mesh.frames[f][v][c]));
        ASSERT_NEAR(mesh.frames[f][v][c], expected, 1e-9) << "frame " << f << " vertex " << v;
      }
    }
  }
  // Frame 0 is the base mesh weighted by the first keyframe (which selects target 0, all zeros),
  // and the loop closes: the last keyframe repeats the first.
  for (std::size_t v = 0; v < 796; ++v)
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(mesh.frames[0][v][c], ref.base[3 * v + c]);
      EXPECT_DOUBLE_EQ(mesh.frames[15][v][c], mesh.frames[0][v][c]);
    }
  // The poses differ from each other.
  EXPECT_NE(mesh.frames[1], mesh.frames[0]);

  // At 30 fps: 46 frames over 1.5 s; frame 3 (t = 0.1 s) is keyframe 1, frame 1 (t = 1/30 s) is a
  // third of the way from keyframe 0 to keyframe 1.
  const AnimatedMesh at30 = read_animation(path, "", fps(30.0));
  ASSERT_EQ(at30.frames.size(), 46u);
  EXPECT_EQ(at30.triangles, mesh.triangles);
  for (std::size_t v = 0; v < 796; ++v)
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(at30.frames[3][v][c], mesh.frames[1][v][c], 1e-4);
      const double third = mesh.frames[0][v][c] + (mesh.frames[1][v][c] - mesh.frames[0][v][c]) / 3.0;
      EXPECT_NEAR(at30.frames[1][v][c], third, 1e-4);
    }
}

}  // namespace
}  // namespace famc
