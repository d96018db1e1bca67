// codec/output_files.h against io/mesh_io.h's writers on decode_animation's float mesh: the PC2 bytes,
// the raw bytes and every OBJ and OFF file identical, on the frozen streams, on synthetic streams with
// random bounding boxes (negative, tiny and huge coordinates, so that every number form of "%.9g"
// appears) and on 1 to 3 threads; a coordinate the format cannot hold is refused with the io writer's
// own error.
#include <gtest/gtest.h>

#include <cfloat>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "codec/codec.h"
#include "codec/output_files.h"
#include "enc/encoder.h"
#include "io/mesh_io.h"
#include "synthetic.h"
#include "test_seed.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

struct Case {
  std::string name;
  std::vector<uint8_t> stream;
};

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string read_text(const fs::path& path) {
  const std::vector<uint8_t> b = read_bytes(path);
  return {b.begin(), b.end()};
}

// The frozen streams, and synthetic ones whose positions span random boxes (the encoder maps them to
// the grid; the box sets the float mapping and so the printed numbers).
std::vector<Case> cases(uint64_t seed) {
  std::vector<Case> out;
  for (const auto& e : fs::directory_iterator(FAMC_FROZEN_DIR))
    if (e.path().extension() == ".famc") out.push_back({e.path().filename().string(), read_bytes(e.path())});
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 6; ++i) {
    AnimatedMesh m = test::synthetic_animation(6 + i, 4, 7, seed + i);
    const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-6, 8)(rng));
    const double offset = std::uniform_real_distribution<double>(-2, 2)(rng) * scale;
    for (auto& frame : m.frames)
      for (auto& p : frame)
        for (double& x : p) x = x * scale + offset;
    EncoderConfig config;
    config.segment_frames = 3;
    config.clusters = 2;
    config.reorder_vertices = i % 2 == 1;
    out.push_back({"synthetic " + std::to_string(i) + " scale " + std::to_string(scale),
                   encode_animation(m, config).stream});
  }
  return out;
}

DecodedFrames decode(const Case& c) {
  MemoryByteSource src(c.stream.data(), c.stream.size());
  DecodedFrames d;
  EXPECT_TRUE(decode_frames(src, d, 1).ok()) << c.name;
  return d;
}

AnimatedMesh float_mesh(const DecodedFrames& d) { return grid_frames_to_mesh(d.header, user_order_frames(d), d.triangles); }

// Empty when the two folders hold the same files with the same bytes, else the first difference.
std::string folder_difference(const fs::path& want, const fs::path& got) {
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(want)) {
    ++files;
    const fs::path other = got / e.path().filename();
    if (!fs::exists(other)) return "missing " + other.string();
    const std::string a = read_text(e.path()), b = read_text(other);
    if (a != b) {
      size_t i = 0;
      while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
      return e.path().filename().string() + " differs at byte " + std::to_string(i) + ": want '" +
             a.substr(i > 20 ? i - 20 : 0, 60) + "', got '" + b.substr(i > 20 ? i - 20 : 0, 60) + "'";
    }
  }
  const size_t got_files = static_cast<size_t>(std::distance(fs::directory_iterator(got), fs::directory_iterator()));
  if (got_files != files) return std::to_string(got_files) + " files instead of " + std::to_string(files);
  return {};
}

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("famc_test_output_files_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFiles, Pc2AndRawBytesEqualTheIoWriters) {
  const uint64_t seed = test::test_seed();
  for (const Case& c : cases(seed)) {
    const DecodedFrames d = decode(c);
    MemoryByteSource src(c.stream.data(), c.stream.size());
    DecodedAnimation a;
    ASSERT_TRUE(decode_animation(src, a).ok()) << c.name;
    const std::string want_pc2 = pc2_bytes(a.mesh);
    const std::vector<uint8_t> want_raw = output_bytes(a);
    std::vector<uint8_t> scratch;
    const std::string_view raw = raw_output_bytes(d, scratch);
    EXPECT_TRUE(raw == std::string_view(reinterpret_cast<const char*>(want_raw.data()), want_raw.size()))
        << c.name << " " << test::seed_note(seed);
    for (unsigned threads : {1u, 2u, 3u}) {
      const OutputBytes pc2 = pc2_file_bytes(d, threads);
      ASSERT_EQ(pc2.size, want_pc2.size()) << c.name << ", " << threads << " threads";
      size_t at = 0;
      while (at < pc2.size && pc2.data[at] == want_pc2[at]) ++at;
      EXPECT_EQ(at, pc2.size) << c.name << ", " << threads << " threads: first different byte (header 32 bytes, then "
                              << "12 per vertex) " << test::seed_note(seed);
    }
  }
}

TEST_F(OutputFiles, ObjAndOffFilesEqualTheIoWriters) {
  const uint64_t seed = test::test_seed();
  for (const Case& c : cases(seed)) {
    const DecodedFrames d = decode(c);
    const AnimatedMesh mesh = float_mesh(d);
    for (const TextFormat format : {TextFormat::obj, TextFormat::off}) {
      const char* name = format == TextFormat::obj ? "obj" : "off";
      const fs::path want = dir_ / (std::string("want_") + name);
      (format == TextFormat::obj ? write_obj_folder : write_off_folder)(mesh, want.string());
      for (unsigned threads : {1u, 2u, 3u}) {
        const fs::path got = dir_ / (std::string(name) + std::to_string(threads));
        write_text_frames(d, format, got.string(), threads);
        EXPECT_EQ(folder_difference(want, got), "") << c.name << ", " << name << ", " << threads << " threads "
                                                    << test::seed_note(seed);
      }
    }
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
}

// A box whose coordinates overflow float32 (PC2) or a NaN step (every format): the io writers' errors.
TEST_F(OutputFiles, UnwritableCoordinatesGiveTheIoWritersErrors) {
  const uint64_t seed = test::test_seed();
  DecodedFrames d = decode(cases(seed).front());
  const auto bits = [](float f) {
    uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
  };
  const auto error_of = [](auto&& write) {
    try {
      write();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  d.header.bbox_min_bits[1] = bits(FLT_MAX);
  d.header.grid_step_bits = bits(FLT_MAX / 4);
  const std::string want = error_of([&] { pc2_bytes(float_mesh(d)); });
  EXPECT_NE(want, "no error");
  EXPECT_EQ(error_of([&] { pc2_file_bytes(d, 2); }), want);
  d.header.grid_step_bits = bits(std::nanf(""));
  for (const TextFormat format : {TextFormat::obj, TextFormat::off}) {
    const std::string text_want = error_of([&] {
      (format == TextFormat::obj ? write_obj_folder : write_off_folder)(float_mesh(d), (dir_ / "want").string());
    });
    EXPECT_NE(text_want, "no error");
    EXPECT_EQ(error_of([&] { write_text_frames(d, format, (dir_ / "got").string(), 2); }), text_want);
  }
}

}  // namespace
}  // namespace famc
