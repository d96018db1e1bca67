// The famc tool end to end: encode, info, decode (OBJ, OFF, PC2) and compare on a small synthetic
// animation, and the documented exit code for each kind of failure, with no output left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "io/mesh_io.h"
#include "synthetic.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh temp folder holding the synthetic animation as OBJ frames (in/), as a base mesh (base.obj)
// plus point cache (in.pc2), and an empty folder (empty/); removed at the end of the test.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device entropy;
    dir_ = fs::temp_directory_path() / ("famc_test_cli_" + std::to_string(entropy()) + std::to_string(entropy()));
    fs::create_directories(dir_ / "empty");
    mesh_ = test::synthetic_animation(10, 5, 9);
    write_obj_folder(mesh_, path("in"));
    AnimatedMesh base = mesh_;
    base.frames.resize(1);
    write_obj_folder(base, path("base"));
    write_pc2(mesh_, path("in.pc2"));
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs famc with `args` (paths in them are relative to the temp folder); returns its exit code and
  // keeps its stdout and stderr in out_ and err_.
  int famc(const std::string& args) {
    const std::string command = "cd '" + dir_.string() + "' && '" FAMC_CLI "' " + args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    out_ = read_text(dir_ / "stdout.txt");
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  bool exists(const std::string& name) const { return fs::exists(dir_ / name); }

  fs::path dir_;
  AnimatedMesh mesh_;
  std::string out_, err_;
};

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

TEST_F(Cli, EncodeChecksAndReports) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 10 --segment 4 --check"), 0) << err_;
  EXPECT_TRUE(contains(out_, "C model decoder: bit-exact with the encoder's reconstruction (450 vertex-frames)")) << out_;
  EXPECT_TRUE(contains(out_, "stream bits / (50 vertices * 9 frames, I mesh included)")) << out_;
  EXPECT_TRUE(contains(out_, "segment bits (with their byte counts) / (50 vertices * 8 P frames)")) << out_;
  EXPECT_TRUE(contains(out_, "(2 segments)")) << out_;
  EXPECT_TRUE(contains(out_, "KG error")) << out_;
  EXPECT_TRUE(err_.empty()) << "the progress bar is for terminals only: " << err_;
  EXPECT_TRUE(exists("s.famc"));
  EXPECT_FALSE(exists("s.famc.tmp"));
}

TEST_F(Cli, EncodeFromPointCacheAndReordered) {
  ASSERT_EQ(famc("encode base/1.obj --pc2 in.pc2 -o s.famc --reorder --clusters 3 --check"), 0) << err_;
  EXPECT_TRUE(contains(out_, "3 clusters")) << out_;
  EXPECT_TRUE(contains(out_, "bit-exact")) << out_;
}

TEST_F(Cli, InfoListsHeaderAndParts) {
  ASSERT_EQ(famc("encode in -o s.famc --segment 4"), 0) << err_;
  ASSERT_EQ(famc("info s.famc"), 0) << err_;
  const std::string size = std::to_string(fs::file_size(dir_ / "s.famc"));
  EXPECT_TRUE(contains(out_, "s.famc: " + size + " bytes")) << out_;
  EXPECT_TRUE(contains(out_, "vertices  50, triangles 72")) << out_;
  EXPECT_TRUE(contains(out_, "frames    9: I mesh + 8 P frames")) << out_;
  EXPECT_TRUE(contains(out_, "total")) << out_;
  EXPECT_TRUE(contains(out_, "5..8")) << out_;
}

TEST_F(Cli, DecodesToEveryFormat) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 12"), 0) << err_;
  ASSERT_EQ(famc("decode s.famc -o out_obj"), 0) << err_;
  ASSERT_EQ(famc("decode s.famc -o out_off --format off"), 0) << err_;
  ASSERT_EQ(famc("decode s.famc -o out.pc2"), 0) << err_;

  const AnimatedMesh obj = read_animation(path("out_obj"));
  EXPECT_EQ(obj.num_vertices, 50u);
  EXPECT_EQ(obj.frames.size(), 9u);
  EXPECT_EQ(obj.triangles, mesh_.triangles);
  const AnimatedMesh off = read_animation(path("out_off"));
  EXPECT_EQ(off.frames, obj.frames);

  // The decoded files hold the stream's positions, up to the 9 digits of the text and the float32 of
  // PC2; the reconstruction is close to the input.
  EXPECT_EQ(famc("compare s.famc out_obj --max-error 1e-7"), 0) << out_ << err_;
  EXPECT_EQ(famc("compare s.famc base/1.obj --pc2-b out.pc2 --max-error 1e-6"), 0) << out_ << err_;
  EXPECT_EQ(famc("compare in s.famc --max-error 0.01"), 0) << out_ << err_;
  EXPECT_TRUE(contains(out_, "(famc stream, decoded)")) << out_;
  EXPECT_TRUE(contains(out_, "KG error")) << out_;
}

TEST_F(Cli, DecodePrintsTheFrozenStreamsOutputMd5) {
  // The md5 recorded with the frozen streams when they were frozen (tests/codec/frozen/md5.txt).
  std::ifstream list(FAMC_FROZEN_DIR "/md5.txt");
  std::string name, output_md5, stream_md5;
  int checked = 0;
  while (list >> name >> output_md5 >> stream_md5 && checked < 3) {
    ASSERT_EQ(famc("decode '" FAMC_FROZEN_DIR "/" + name + ".famc' -o out --md5"), 0) << err_;
    EXPECT_NE(out_.find("md5       " + output_md5 + " "), std::string::npos) << name << "\n" << out_;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST_F(Cli, CompareFailsOnDifferentShapesOrTooLargeError) {
  EXPECT_EQ(famc("compare in base/1.obj"), 1) << out_ << err_;
  EXPECT_TRUE(contains(out_, "shapes differ")) << out_;
  ASSERT_EQ(famc("encode in -o s.famc --bits 4"), 0) << err_;
  EXPECT_EQ(famc("compare in s.famc --max-error 1e-9"), 1) << out_ << err_;
  EXPECT_TRUE(contains(out_, "FAILED")) << out_;
}

TEST_F(Cli, EmptyFolderIsBadInputAndWritesNothing) {
  EXPECT_EQ(famc("encode empty -o s.famc"), 2);
  EXPECT_TRUE(contains(err_, "famc: empty")) << err_;
  EXPECT_FALSE(exists("s.famc"));
  EXPECT_FALSE(exists("s.famc.tmp"));
}

TEST_F(Cli, FailedEncodeKeepsTheOldStream) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  const std::string before = read_text(dir_ / "s.famc");
  EXPECT_EQ(famc("encode empty -o s.famc"), 2);
  EXPECT_EQ(read_text(dir_ / "s.famc"), before);
  EXPECT_FALSE(exists("s.famc.tmp"));
}

TEST_F(Cli, BadOptionIsBadUsage) {
  EXPECT_EQ(famc("encode in -o s.famc --bits 3"), 2);
  EXPECT_TRUE(contains(err_, "--bits")) << err_;
  EXPECT_EQ(famc("encode in"), 2);  // no -o
  EXPECT_EQ(famc("decode missing.famc -o x.pc2"), 2);
  EXPECT_FALSE(exists("s.famc"));
}

TEST_F(Cli, TruncatedStreamIsDecodeErrorAndWritesNothing) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  const std::string stream = read_text(dir_ / "s.famc");
  std::ofstream(dir_ / "cut.famc", std::ios::binary) << stream.substr(0, stream.size() / 2);

  EXPECT_EQ(famc("decode cut.famc -o out.pc2"), 3);
  EXPECT_TRUE(contains(err_, "famc: decode error (truncated): ")) << err_;
  EXPECT_FALSE(exists("out.pc2"));
  EXPECT_EQ(famc("decode cut.famc -o out_obj"), 3);
  EXPECT_FALSE(exists("out_obj"));
  EXPECT_EQ(famc("info cut.famc"), 3);
  EXPECT_TRUE(contains(err_, "decode error (truncated)")) << err_;
  EXPECT_EQ(famc("compare in cut.famc"), 3);
}

TEST_F(Cli, NotAStreamIsDecodeError) {
  EXPECT_EQ(famc("decode in/1.obj -o out.pc2"), 3);
  EXPECT_TRUE(contains(err_, "famc: decode error (bad_magic): ")) << err_;
}

TEST_F(Cli, MissingOutputFolderIsIoErrorAndWritesNothing) {
  EXPECT_EQ(famc("encode in -o no_such_dir/s.famc"), 4);
  EXPECT_TRUE(contains(err_, "no_such_dir/s.famc.tmp: cannot create")) << err_;
  EXPECT_FALSE(exists("no_such_dir"));
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  EXPECT_EQ(famc("decode s.famc -o no_such_dir/out.pc2"), 4);
  EXPECT_FALSE(exists("no_such_dir"));
}

TEST_F(Cli, HelpDocumentsTheExitCodes) {
  ASSERT_EQ(famc("--help"), 0);
  EXPECT_TRUE(contains(out_, "Exit codes: 0 success; 1 ")) << out_;
  for (const char* command : {"encode", "decode", "info", "compare", "cabac-roundtrip"}) {
    EXPECT_EQ(famc(std::string(command) + " --help"), 0) << command;
    EXPECT_TRUE(contains(out_, "Usage:")) << command;
  }
}

}  // namespace
}  // namespace famc
