// read_animation and the writers: frame order, round trips through OBJ, OFF and PC2 on seeded random
// data, the warnings for what is dropped or changed, OBJ objects read as frames, one test per kind of
// bad input (each error must name the file, and the line where there is one), and the real cow and
// chicken sequences.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include "io/mesh_io.h"
#include "test_seed.h"
#include "test_corpus.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

// A fresh folder under the system temp folder, removed with everything in it at the end of the
// test.
class TempDir {
 public:
  TempDir() {
    std::random_device entropy;
    const std::string name =
        "famc_test_io_" + std::to_string(entropy()) + std::to_string(entropy());
    path_ = fs::temp_directory_path() / name;
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// A random well-formed animation. With float_exact, every coordinate is a float32 value, which PC2
// stores exactly and "%.9g" text reproduces up to the rounding to float32.
AnimatedMesh random_animation(std::mt19937_64& rng, bool float_exact) {
  std::uniform_int_distribution<uint32_t> vertex_count(3, 60);
  std::uniform_int_distribution<std::size_t> frame_count(1, 8);
  std::uniform_real_distribution<double> coordinate(-1000.0, 1000.0);
  std::uniform_int_distribution<int> exponent(-12, 6);

  AnimatedMesh mesh;
  mesh.num_vertices = vertex_count(rng);
  std::uniform_int_distribution<uint32_t> vertex(0, mesh.num_vertices - 1);
  mesh.triangles.resize(2 * mesh.num_vertices);
  for (Triangle& triangle : mesh.triangles) triangle = {vertex(rng), vertex(rng), vertex(rng)};
  mesh.frames.resize(frame_count(rng), std::vector<Position>(mesh.num_vertices));
  for (std::vector<Position>& frame : mesh.frames) {
    for (Position& position : frame) {
      for (double& value : position) {
        // Spread over many magnitudes so that both fixed and exponent notation are exercised.
        value = std::ldexp(coordinate(rng), exponent(rng));
        if (float_exact) value = static_cast<float>(value);
      }
    }
  }
  return mesh;
}

void expect_same_animation(const AnimatedMesh& expected, const AnimatedMesh& actual) {
  EXPECT_EQ(expected.num_vertices, actual.num_vertices);
  EXPECT_EQ(expected.triangles, actual.triangles);
  EXPECT_EQ(expected.frames, actual.frames);
}

// Same connectivity, and every coordinate equal after rounding both to float32 (or, with
// relative_tolerance > 0, within that relative distance of the expected double).
void expect_close_animation(const AnimatedMesh& expected, const AnimatedMesh& actual,
                            double relative_tolerance) {
  EXPECT_EQ(expected.num_vertices, actual.num_vertices);
  EXPECT_EQ(expected.triangles, actual.triangles);
  ASSERT_EQ(expected.frames.size(), actual.frames.size());
  for (std::size_t f = 0; f < expected.frames.size(); ++f) {
    ASSERT_EQ(expected.frames[f].size(), actual.frames[f].size());
    for (std::size_t v = 0; v < expected.frames[f].size(); ++v) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const double want = expected.frames[f][v][axis];
        const double got = actual.frames[f][v][axis];
        if (relative_tolerance > 0.0) {
          ASSERT_NEAR(got, want, relative_tolerance * std::fabs(want)) << "frame " << f;
        } else {
          ASSERT_EQ(static_cast<float>(got), static_cast<float>(want)) << "frame " << f;
        }
      }
    }
  }
}

// Runs `read` and checks that it throws InputError whose message contains every one of `needles`.
void expect_input_error(const std::function<void()>& read,
                        const std::vector<std::string>& needles) {
  try {
    read();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& error) {
    const std::string message = error.what();
    for (const std::string& needle : needles) {
      EXPECT_NE(message.find(needle), std::string::npos)
          << "message '" << message << "' lacks '" << needle << "'";
    }
  }
}

// A one-triangle frame whose x coordinates all equal `tag`, so that the frame can be recognised.
std::string triangle_obj(double tag) {
  const std::string x = std::to_string(tag);
  return "v " + x + " 0 0\nv " + x + " 1 0\nv " + x + " 0 1\nf 1 2 3\n";
}

// ----- Frame order ---------------------------------------------------------------------------

TEST(ReadFolder, SortsFramesNumerically) {
  TempDir dir;
  for (const int number : {10, 2, 1})
    write_text(dir.file(std::to_string(number) + ".obj"), triangle_obj(number));
  const AnimatedMesh mesh = read_animation(dir.str());
  ASSERT_EQ(mesh.frames.size(), 3u);
  EXPECT_EQ(mesh.frames[0][0][0], 1.0);
  EXPECT_EQ(mesh.frames[1][0][0], 2.0);
  EXPECT_EQ(mesh.frames[2][0][0], 10.0);
}

TEST(ReadFolder, NumberIsTheLastDigitRunAndOtherFilesAreIgnored) {
  TempDir dir;
  write_text(dir.file("take2_frame10.obj"), triangle_obj(10));
  write_text(dir.file("take2_frame9.OBJ"), triangle_obj(9));
  write_text(dir.file("take2_frame011.obj"), triangle_obj(11));
  write_text(dir.file("README.txt"), "not a mesh");
  fs::create_directories(dir.file("sub.obj"));  // a folder, not a frame
  const AnimatedMesh mesh = read_animation(dir.str());
  ASSERT_EQ(mesh.frames.size(), 3u);
  EXPECT_EQ(mesh.frames[0][0][0], 9.0);
  EXPECT_EQ(mesh.frames[1][0][0], 10.0);
  EXPECT_EQ(mesh.frames[2][0][0], 11.0);
}

// ----- Round trips -------------------------------------------------------------------------

TEST(RoundTrip, ObjFolder) {
  const uint64_t seed = test::test_seed();
  SCOPED_TRACE(test::seed_note(seed));
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    TempDir dir;
    const AnimatedMesh mesh = random_animation(rng, true);
    write_obj_folder(mesh, dir.str());
    expect_close_animation(mesh, read_animation(dir.str()), 0.0);
  }
}

TEST(RoundTrip, OffFolder) {
  const uint64_t seed = test::test_seed();
  SCOPED_TRACE(test::seed_note(seed));
  std::mt19937_64 rng(seed + 1);
  for (int trial = 0; trial < 5; ++trial) {
    TempDir dir;
    const AnimatedMesh mesh = random_animation(rng, true);
    write_off_folder(mesh, dir.str());
    expect_close_animation(mesh, read_animation(dir.str()), 0.0);
  }
}

TEST(RoundTrip, Pc2WithObjConnectivity) {
  const uint64_t seed = test::test_seed();
  SCOPED_TRACE(test::seed_note(seed));
  std::mt19937_64 rng(seed + 2);
  for (int trial = 0; trial < 5; ++trial) {
    TempDir dir;
    const AnimatedMesh mesh = random_animation(rng, true);
    write_pc2(mesh, dir.file("anim.pc2"));
    // The base mesh only provides connectivity; give it different positions to prove they are
    // not used.
    AnimatedMesh base = mesh;
    base.frames.assign(1, std::vector<Position>(mesh.num_vertices, Position{7.0, 7.0, 7.0}));
    write_obj_folder(base, dir.file("base"));
    expect_same_animation(mesh, read_animation(dir.file("base/1.obj"), dir.file("anim.pc2")));
  }
}

TEST(RoundTrip, TextKeepsNineSignificantDigitsOfDoubles) {
  const uint64_t seed = test::test_seed();
  SCOPED_TRACE(test::seed_note(seed));
  std::mt19937_64 rng(seed + 3);
  const AnimatedMesh mesh = random_animation(rng, false);
  TempDir obj_dir, off_dir;
  write_obj_folder(mesh, obj_dir.str());
  write_off_folder(mesh, off_dir.str());
  expect_close_animation(mesh, read_animation(obj_dir.str()), 5e-9);
  expect_close_animation(mesh, read_animation(off_dir.str()), 5e-9);
}

TEST(RoundTrip, ShortDecimalsAreExact) {
  AnimatedMesh mesh;
  mesh.num_vertices = 3;
  mesh.triangles = {{0, 1, 2}};
  mesh.frames = {{{0.1, -2.5, 1e-7}, {123456.789, 0.0, -0.001}, {3.0, 1e20, -7.25}}};
  TempDir dir;
  write_obj_folder(mesh, dir.str());
  expect_same_animation(mesh, read_animation(dir.str()));
}

TEST(RoundTrip, SingleFileIsOneFrame) {
  TempDir dir;
  write_text(dir.file("mesh.obj"), triangle_obj(4));
  const AnimatedMesh mesh = read_animation(dir.file("mesh.obj"));
  EXPECT_EQ(mesh.num_vertices, 3u);
  ASSERT_EQ(mesh.frames.size(), 1u);
  EXPECT_EQ(mesh.frames[0][2], (Position{4.0, 0.0, 1.0}));
}

// ----- OBJ and OFF syntax ------------------------------------------------------------------

TEST(ObjSyntax, IndexFormsNegativeIndicesAndIgnoredLines) {
  TempDir dir;
  write_text(dir.file("1.obj"),
             "# exported by hand\r\n"
             "mtllib scene.mtl\r\n"
             "o thing\r\n"
             "g group\r\n"
             "s 1\r\n"
             "usemtl skin\r\n"
             "v 0 0 0\r\n"
             "v\t1.5e0 +2 -3  # trailing comment\r\n"
             "v 4 5 6 0.5 0.5 0.5\r\n"
             "v .25 -0 1E-3\r\n"
             "vt 0 0\r\n"
             "vn 0 0 1\r\n"
             "l 1 2\r\n"
             "\r\n"
             "f 1/1/1 2/1/1 3/1/1\r\n"
             "f 1//1 3//1 4//1\r\n"
             "f 2/1 3/1 4/1\r\n"
             "f -4 -2 -1\r\n");
  const AnimatedMesh mesh = read_animation(dir.str());
  ASSERT_EQ(mesh.num_vertices, 4u);
  EXPECT_EQ(mesh.frames[0][1], (Position{1.5, 2.0, -3.0}));
  EXPECT_EQ(mesh.frames[0][2], (Position{4.0, 5.0, 6.0}));
  EXPECT_EQ(mesh.frames[0][3], (Position{0.25, 0.0, 0.001}));
  const std::vector<Triangle> expected = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {0, 2, 3}};
  EXPECT_EQ(mesh.triangles, expected);
}

TEST(ObjSyntax, PolygonsAreFanTriangulatedAndRepeatedVerticesAllowed) {
  TempDir dir;
  write_text(dir.file("1.obj"),
             "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\n"
             "f 1 2 3 4 5\n"
             "f 1 1 2\n");
  const AnimatedMesh mesh = read_animation(dir.str());
  const std::vector<Triangle> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 0, 1}};
  EXPECT_EQ(mesh.triangles, expected);
}

TEST(OffSyntax, CommentsCountsOnTheKeywordLineQuadsAndFaceColours) {
  TempDir dir;
  write_text(dir.file("1.off"),
             "OFF 4 2 0\n"
             "# vertices\n"
             "0 0 0\n"
             "1 0 0\n"
             "\n"
             "1 1 0\n"
             "0 1 0\n"
             "4 0 1 2 3 255 0 0\n"
             "3 3 2 1\n");
  const AnimatedMesh mesh = read_animation(dir.str());
  ASSERT_EQ(mesh.num_vertices, 4u);
  EXPECT_EQ(mesh.frames[0][2], (Position{1.0, 1.0, 0.0}));
  const std::vector<Triangle> expected = {{0, 1, 2}, {0, 2, 3}, {3, 2, 1}};
  EXPECT_EQ(mesh.triangles, expected);
}

// ----- What is dropped or changed, said one line per kind ------------------------------------

// Reads `path` and returns the warnings, one line each.
std::vector<std::string> read_warnings(const std::string& path, ReadOptions options = {}) {
  std::vector<std::string> warnings;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  read_animation(path, "", options);
  return warnings;
}

TEST(Warnings, EveryKindOfDroppedObjContentIsSaidOnceWithItsCount) {
  TempDir dir;
  // The file of ObjSyntax.IndexFormsNegativeIndicesAndIgnoredLines, with a quad and a second object.
  write_text(dir.file("a.obj"),
             "mtllib scene.mtl\no thing\nusemtl skin\n"
             "v 0 0 0\nv 1 0 0\nv 4 5 6 0.5 0.5 0.5\nv 0 1 0\n"
             "vt 0 0\nvt 1 0\nvn 0 0 1\nvn 0 1 0\nvn 1 0 0\nl 1 2\np 3\np 4\n"
             "f 1/1/1 2/2/2 3/1/3\nf 1 2 3 4\no other\nv 9 9 9\nf 5 1 2\n");
  const std::vector<std::string> w = read_warnings(dir.file("a.obj"));
  const std::string p = dir.file("a.obj") + ": ";
  const std::vector<std::string> expected = {
      p + "3 normals (vn lines) dropped: famc codes positions and triangles only",
      p + "2 texture coordinates (vt lines) dropped",
      p + "2 material lines (mtllib, usemtl) dropped",
      p + "1 vertex colours dropped",
      p + "1 polylines (l lines) dropped",
      p + "2 point elements (p lines) dropped",
      p + "1 faces with more than 3 corners split into 2 triangles (fan triangulation)",
      p + "2 objects (o lines, 'thing' .. 'other') merged into one mesh of 5 vertices (--objects-as-frames reads one "
          "frame per object)"};
  EXPECT_EQ(w, expected);
  // A plain triangle mesh: nothing to say.
  write_text(dir.file("b.obj"), triangle_obj(1));
  EXPECT_TRUE(read_warnings(dir.file("b.obj")).empty());
}

TEST(Warnings, AFolderSumsItsFramesAndOffFaceColoursAreSaid) {
  TempDir dir;
  for (int f = 1; f <= 3; ++f) write_text(dir.file(std::to_string(f) + ".obj"), triangle_obj(f) + "vn 0 0 1\n");
  EXPECT_EQ(read_warnings(dir.str()), std::vector<std::string>{
                                          dir.str() + " (3 frame files): 3 normals (vn lines) dropped: famc codes "
                                                      "positions and triangles only"});
  TempDir off;
  write_text(off.file("1.off"), "OFF 4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n3 3 2 1\n");
  EXPECT_EQ(read_warnings(off.str()),
            (std::vector<std::string>{off.str() + " (1 frame files): 1 face colours dropped",
                                      off.str() + " (1 frame files): 1 faces with more than 3 corners split into 2 "
                                                  "triangles (fan triangulation)"}));
}

// ----- One frame per object ------------------------------------------------------------------

// An OBJ file of `objects` objects, each the triangle pair of frame k (vertices offset by 4 k,
// faces in global 1-based indices, as exporters write them).
std::string objects_obj(int objects) {
  std::string t;
  for (int k = 0; k < objects; ++k) {
    t += "o frame" + std::to_string(k + 1) + "\n";
    for (int v = 0; v < 4; ++v)
      t += "v " + std::to_string(v % 2 + k) + " " + std::to_string(v / 2) + " " + std::to_string(0.5 * k) + "\n";
    const int b = 4 * k;
    t += "f " + std::to_string(b + 1) + " " + std::to_string(b + 2) + " " + std::to_string(b + 3) + "\n";
    t += "f " + std::to_string(b + 2) + " " + std::to_string(b + 4) + " " + std::to_string(b + 3) + "\n";
  }
  return t;
}

TEST(ObjectsAsFrames, EachObjectIsAFrame) {
  TempDir dir;
  write_text(dir.file("anim.obj"), objects_obj(5));
  ReadOptions o;
  o.objects_as_frames = true;
  std::vector<std::string> notes, warnings;
  o.note = [&](const std::string& n) { notes.push_back(n); };
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  const AnimatedMesh mesh = read_animation(dir.file("anim.obj"), "", o);
  ASSERT_EQ(mesh.frames.size(), 5u);
  EXPECT_EQ(mesh.num_vertices, 4u);
  EXPECT_EQ(mesh.triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t v = 0; v < 4; ++v)
      EXPECT_EQ(mesh.frames[k][v], (Position{double(v % 2 + k), double(v / 2), 0.5 * double(k)})) << k << " " << v;
  EXPECT_EQ(notes, std::vector<std::string>{dir.file("anim.obj") + ": read 5 objects as 5 frames of 4 vertices and 2 triangles"});
  EXPECT_TRUE(warnings.empty());
  // Without the option: one frame of 20 vertices, and a warning that says how to get the frames.
  const AnimatedMesh merged = read_animation(dir.file("anim.obj"));
  EXPECT_EQ(merged.frames.size(), 1u);
  EXPECT_EQ(merged.num_vertices, 20u);
}

TEST(ObjectsAsFrames, ObjectsThatCannotBeFramesAreErrors) {
  TempDir dir;
  ReadOptions o;
  o.objects_as_frames = true;
  write_text(dir.file("count.obj"), objects_obj(2) + "o frame3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 9 10 11\n");
  expect_input_error([&] { read_animation(dir.file("count.obj"), "", o); },
                     {dir.file("count.obj"), "object 2 'frame3' has 3 vertices and 1 triangles, the first object 4 and 2"});
  write_text(dir.file("across.obj"), objects_obj(2) + "f 1 2 5\n");
  expect_input_error([&] { read_animation(dir.file("across.obj"), "", o); },
                     {dir.file("across.obj"), "object 1 'frame2': a face names vertex 1 of another object"});
  expect_input_error([&] { read_animation(dir.str(), "", o); }, {dir.str(), "applies only to one OBJ file"});
}

// ----- Bad input ---------------------------------------------------------------------------

TEST(BadInput, VertexCountDiffersAcrossFrames) {
  TempDir dir;
  write_text(dir.file("1.obj"), triangle_obj(1));
  write_text(dir.file("2.obj"), triangle_obj(2) + "v 0 0 0\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("2.obj"), "4 vertices"});
}

TEST(BadInput, FaceListDiffersAcrossFrames) {
  TempDir dir;
  write_text(dir.file("1.obj"), triangle_obj(1));
  write_text(dir.file("2.obj"), "v 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("2.obj"), "face list differs"});
  write_text(dir.file("2.obj"), triangle_obj(2) + "f 3 2 1\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("2.obj"), "2 triangles"});
}

TEST(BadInput, FaceIndexOutOfRangeNamesFileAndLine) {
  TempDir dir;
  write_text(dir.file("1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":5:", "'9'"});
  write_text(dir.file("1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":4:"});
  write_text(dir.file("1.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":4:"});
  // A face may only use vertices defined before it.
  write_text(dir.file("1.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":3:"});
}

TEST(BadInput, MalformedFaceEntries) {
  TempDir dir;
  for (const char* face :
       {"f 1 2", "f 1/ 2 3", "f 1/1/ 2 3", "f 1 2 3x", "f 1 2 a", "f 1/x 2 3", "f 1 2 3.0"}) {
    SCOPED_TRACE(face);
    write_text(dir.file("1.obj"), std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + face + "\n");
    expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":4:"});
  }
}

TEST(BadInput, MalformedVertices) {
  TempDir dir;
  for (const char* vertex : {"v 1 2", "v 1 2 x", "v 1 2 3 4", "v 1 2 3 4 5 6 7", "v 1,0 2 3",
                             "v 1e999 0 0", "v +-1 0 0"}) {
    SCOPED_TRACE(vertex);
    write_text(dir.file("1.obj"), std::string("v 0 0 0\n") + vertex + "\nv 0 1 0\nf 1 2 3\n");
    expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj") + ":2:"});
  }
}

TEST(BadInput, NonFiniteCoordinate) {
  TempDir dir;
  for (const char* value : {"nan", "NaN", "inf", "-infinity"}) {
    SCOPED_TRACE(value);
    write_text(dir.file("1.obj"), std::string("v 0 0 0\nv 1 ") + value + " 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error([&] { read_animation(dir.str()); },
                       {dir.file("1.obj") + ":2:", "not finite"});
  }
}

TEST(BadInput, MeshWithoutVertices) {
  TempDir dir;
  write_text(dir.file("1.obj"), "# nothing here\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.obj"), "no vertices"});
}

TEST(BadInput, EmptyFolderAndFolderWithoutMeshes) {
  TempDir dir;
  expect_input_error([&] { read_animation(dir.str()); }, {dir.str(), "no .obj or .off"});
  write_text(dir.file("notes.txt"), "v 0 0 0\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.str(), "no .obj or .off"});
}

TEST(BadInput, MixedObjAndOff) {
  TempDir dir;
  write_text(dir.file("1.obj"), triangle_obj(1));
  write_text(dir.file("2.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_input_error([&] { read_animation(dir.str()); }, {dir.str(), "1.obj", "2.off"});
}

TEST(BadInput, FrameNamesWithoutNumberOrDuplicated) {
  TempDir dir;
  write_text(dir.file("1.obj"), triangle_obj(1));
  write_text(dir.file("rest.obj"), triangle_obj(0));
  expect_input_error([&] { read_animation(dir.str()); }, {dir.file("rest.obj"), "no number"});
  fs::remove(dir.file("rest.obj"));
  write_text(dir.file("01.obj"), triangle_obj(1));
  expect_input_error([&] { read_animation(dir.str()); }, {dir.str(), "01.obj", "1.obj"});
}

TEST(BadInput, MissingPathAndUnknownExtension) {
  TempDir dir;
  expect_input_error([&] { read_animation(dir.file("absent")); }, {dir.file("absent")});
  write_text(dir.file("mesh.ply"), "ply\n");
  expect_input_error([&] { read_animation(dir.file("mesh.ply")); }, {dir.file("mesh.ply")});
  write_text(dir.file("1.obj"), triangle_obj(1));
  expect_input_error([&] { read_animation(dir.str(), dir.file("anim.pc2")); }, {dir.str()});
}

TEST(BadInput, MalformedOff) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"COFF\n3 1 0\n", ":1:"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n", ":4:"},                           // ends after 2 of 3 vertices
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":6:"},           // index 3 of 3 vertices
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", ":6:"},             // a 2-gon
      {"OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", ":4:"},         // NaN
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", ":7:"},  // extra face
      {"OFF\n-3 1 0\n", ":2:"},
  };
  for (const auto& [text, line] : cases) {
    SCOPED_TRACE(text);
    write_text(dir.file("1.off"), text);
    expect_input_error([&] { read_animation(dir.str()); }, {dir.file("1.off") + line});
  }
}

// ----- PC2 ---------------------------------------------------------------------------------

class Pc2Input : public ::testing::Test {
 protected:
  void SetUp() override {
    write_text(base_, triangle_obj(0));
    AnimatedMesh mesh;
    mesh.num_vertices = 3;
    mesh.frames.assign(2, std::vector<Position>(3, Position{1.0, 2.0, 3.0}));
    write_pc2(mesh, pc2_);
    valid_ = test::read_text(pc2_);
    ASSERT_EQ(valid_.size(), 32u + 2 * 3 * 12);
  }

  void expect_error_for(const std::string& bytes, const std::string& needle) {
    write_text(pc2_, bytes);
    expect_input_error([&] { read_animation(base_, pc2_); }, {pc2_, needle});
  }

  std::string with_int32(std::size_t offset, int32_t value) const {
    std::string bytes = valid_;
    for (std::size_t i = 0; i < 4; ++i) {
      bytes[offset + i] = static_cast<char>((static_cast<uint32_t>(value) >> (8 * i)) & 0xff);
    }
    return bytes;
  }

  TempDir dir_;
  std::string base_ = dir_.file("base.obj");
  std::string pc2_ = dir_.file("anim.pc2");
  std::string valid_;
};

TEST_F(Pc2Input, ValidFileReads) {
  const AnimatedMesh mesh = read_animation(base_, pc2_);
  ASSERT_EQ(mesh.frames.size(), 2u);
  EXPECT_EQ(mesh.frames[1][2], (Position{1.0, 2.0, 3.0}));
}

TEST_F(Pc2Input, GarbageHeader) {
  expect_error_for("POINTCACHE3" + valid_.substr(11), "not a PC2 file");
  expect_error_for("POINT", "not a PC2 file");
  expect_error_for(with_int32(12, 2), "version 2");
  expect_error_for(with_int32(16, -1), "negative");
  expect_error_for(with_int32(28, 0), "no samples");
  expect_error_for(with_int32(16, 4), "has 4 points");
}

TEST_F(Pc2Input, TruncatedOrOverlong) {
  expect_error_for(valid_.substr(0, valid_.size() - 1), "truncated");
  expect_error_for(valid_.substr(0, 32), "truncated");
  expect_error_for(with_int32(28, std::numeric_limits<int32_t>::max()), "truncated");
  expect_error_for(valid_ + "x", "after the last sample");
}

TEST_F(Pc2Input, NonFiniteSample) {
  const int32_t quiet_nan_bits = 0x7fc00000;
  // The y coordinate of point 1 in sample 1 (3 points of 12 bytes per sample, after the header).
  expect_error_for(with_int32(32 + (1 * 3 + 1) * 12 + 4, quiet_nan_bits), "sample 1, point 1");
}

// ----- Writers -----------------------------------------------------------------------------

TEST(Writers, RejectMalformedMeshes) {
  TempDir dir;
  AnimatedMesh mesh;
  mesh.num_vertices = 3;
  EXPECT_THROW(write_obj_folder(mesh, dir.str()), std::invalid_argument);  // no frames
  mesh.frames.assign(1, std::vector<Position>(2));
  EXPECT_THROW(write_off_folder(mesh, dir.str()), std::invalid_argument);  // short frame
  mesh.frames.assign(1, std::vector<Position>(3));
  mesh.triangles = {{0, 1, 3}};
  EXPECT_THROW(write_obj_folder(mesh, dir.str()), std::invalid_argument);  // bad index
  mesh.triangles = {{0, 1, 2}};
  mesh.frames[0][0][0] = 1e300;
  EXPECT_THROW(write_pc2(mesh, dir.file("a.pc2")), std::invalid_argument);  // not a float
  mesh.frames[0][0][0] = std::numeric_limits<double>::max();
  EXPECT_THROW(write_obj_folder(mesh, dir.str()), std::invalid_argument);  // "1.79769313e+308"
  mesh.frames[0][0][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_off_folder(mesh, dir.str()), std::invalid_argument);
  EXPECT_THROW(write_pc2(mesh, dir.file("a.pc2")), std::invalid_argument);
}

TEST(Writers, ReportIoFailure) {
  TempDir dir;
  AnimatedMesh mesh;
  mesh.num_vertices = 3;
  mesh.frames.assign(1, std::vector<Position>(3));
  write_text(dir.file("file"), "");
  EXPECT_THROW(write_obj_folder(mesh, dir.file("file")), std::runtime_error);
  EXPECT_THROW(write_off_folder(mesh, dir.file("file/sub")), std::runtime_error);
  EXPECT_THROW(write_pc2(mesh, dir.file("missing/a.pc2")), std::runtime_error);
}

// ----- Real sequences ----------------------------------------------------------------------

TEST(RealSequence, Cow) {
  const std::string frames = FAMC_COW_FRAMES;
  if (frames.empty() || !fs::is_directory(frames)) GTEST_SKIP() << "shared cow sequence absent";
  const AnimatedMesh mesh = read_animation(frames);
  EXPECT_EQ(mesh.num_vertices, 2904u);
  EXPECT_EQ(mesh.triangles.size(), 5804u);
  EXPECT_EQ(mesh.frames.size(), 204u);

  // The rest-pose file (CRLF line ends, fewer digits) holds the connectivity and positions
  // of 1.obj.
  const AnimatedMesh rest = read_animation(FAMC_COW_REST);
  EXPECT_EQ(rest.triangles, mesh.triangles);
  ASSERT_EQ(rest.num_vertices, mesh.num_vertices);
  for (std::size_t v = 0; v < mesh.num_vertices; ++v) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(rest.frames[0][v][axis], mesh.frames[0][v][axis], 1e-9);
    }
  }
}

TEST(RealSequence, BundledChickenExcerpt) {
  const std::string frames = FAMC_CHICKEN_EXCERPT_FRAMES;
  if (frames.empty() || !fs::is_directory(frames)) GTEST_SKIP() << "bundled excerpt absent";
  const AnimatedMesh excerpt = read_animation(frames);
  EXPECT_EQ(excerpt.num_vertices, 3030u);
  EXPECT_EQ(excerpt.triangles.size(), 5664u);
  EXPECT_EQ(excerpt.frames.size(), 33u);

  const std::string full_frames = FAMC_CHICKEN_FRAMES;
  if (full_frames.empty() || !fs::is_directory(full_frames)) return;
  const auto start = std::chrono::steady_clock::now();
  const AnimatedMesh full = read_animation(full_frames);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  std::cout << "[   TIME   ] read " << full.frames.size() << " chicken frames in "
            << elapsed.count() << " s\n";
  EXPECT_EQ(full.num_vertices, 3030u);
  EXPECT_EQ(full.triangles, excerpt.triangles);
  ASSERT_EQ(full.frames.size(), 400u);
  // The excerpt is the unmodified first 33 frames.
  for (std::size_t f = 0; f < excerpt.frames.size(); ++f)
    EXPECT_EQ(full.frames[f], excerpt.frames[f]);
}

}  // namespace
}  // namespace famc
