// The famc tool end to end: encode, info, decode (OBJ, OFF, PC2, raw) and compare on a small synthetic
// animation; the documented exit code for each kind of failure, with no output left behind; outputs
// that never replace an input or an old output unless complete (write errors through RLIMIT_FSIZE in
// the child); the command-line conventions (--version, --help, unknown commands and options, -o -,
// line-buffered reports, progress lines).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/mesh_io.h"
#include "md5.h"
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

  std::string command(const std::string& args) const {
    return "cd '" + dir_.string() + "' && exec '" FAMC_CLI "' " + args + " >stdout.txt 2>stderr.txt";
  }

  // Runs famc with `args` (paths in them are relative to the temp folder); returns its exit code and
  // keeps its stdout and stderr in out_ and err_.
  int famc(const std::string& args) {
    const int status = std::system(command(args).c_str());
    out_ = read_text(dir_ / "stdout.txt");
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // famc in a child whose files may not grow beyond `max_file_bytes` (RLIMIT_FSIZE; SIGXFSZ ignored,
  // so that a write beyond the limit fails with EFBIG as on a full or size-limited file system).
  int famc_limited(const std::string& args, rlim_t max_file_bytes) {
    const pid_t pid = fork();
    if (pid == 0) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{max_file_bytes, max_file_bytes};
      setrlimit(RLIMIT_FSIZE, &limit);
      execl("/bin/sh", "sh", "-c", command(args).c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    out_ = read_text(dir_ / "stdout.txt");
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // famc started in the background, in a process group of its own (to be killed with kill(-pid)).
  pid_t start(const std::string& args) const {
    const pid_t pid = fork();
    if (pid == 0) {
      setpgid(0, 0);
      execl("/bin/sh", "sh", "-c", command(args).c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }

  bool exists(const std::string& name) const { return fs::exists(dir_ / name); }

  // Every file under `name` (a file or a folder) with its contents, to compare before and after.
  std::map<std::string, std::string> snapshot(const std::string& name) const {
    std::map<std::string, std::string> files;
    const fs::path root = dir_ / name;
    if (fs::is_regular_file(root)) files[name] = read_text(root);
    if (fs::is_directory(root))
      for (const auto& e : fs::recursive_directory_iterator(root)) files[fs::relative(e.path(), dir_).string()] = read_text(e.path());
    return files;
  }

  // Names in the temp folder that look like a famc temporary (a file or folder left behind).
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().filename().string().find(".famc-tmp-") != std::string::npos) found.push_back(e.path().string());
    return found;
  }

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
  EXPECT_TRUE(exists("s.famc"));
  EXPECT_TRUE(temporaries().empty());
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
    ASSERT_EQ(famc("decode '" FAMC_FROZEN_DIR "/" + name + ".famc' -o " + name + ".pc2 --md5"), 0) << err_;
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
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Cli, FailedEncodeKeepsTheOldStream) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  const std::string before = read_text(dir_ / "s.famc");
  EXPECT_EQ(famc("encode empty -o s.famc"), 2);
  EXPECT_EQ(read_text(dir_ / "s.famc"), before);
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Cli, BadOptionIsBadUsage) {
  EXPECT_EQ(famc("encode in -o s.famc --bits 3"), 2);
  EXPECT_TRUE(contains(err_, "--bits")) << err_;
  EXPECT_EQ(famc("encode in"), 2);  // no -o
  EXPECT_FALSE(exists("s.famc"));
}

// A missing or unreadable input is an I/O error on every command, with the same message.
TEST_F(Cli, MissingOrUnreadableInputIsIoErrorOnEveryCommand) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  for (const char* args : {"info nofile.famc", "info nofile.famc --json", "cycles nofile.famc", "decode nofile.famc -o x.pc2",
                           "dump nofile.famc -o d", "trace nofile.famc -o t.txt", "efficiency s.famc nofile.famc",
                           "compare in nofile.famc", "compare nofile in", "compare in in --pc2-b nofile.pc2",
                           "encode nofile -o x.famc", "encode base/1.obj --pc2 nofile.pc2 -o x.famc",
                           "cabac-roundtrip nofile"}) {
    EXPECT_EQ(famc(args), 4) << args << ": " << err_;
    EXPECT_TRUE(contains(err_, "famc: cannot open nofile")) << args << ": " << err_;
    EXPECT_TRUE(contains(err_, "No such file")) << args << ": " << err_;
  }
  ASSERT_EQ(famc("info nofile.famc --json"), 4);
  EXPECT_EQ(nlohmann::json::parse(out_).at("exit_status"), "io_error");
  if (geteuid() != 0) {  // root reads any file
    fs::copy_file(dir_ / "s.famc", dir_ / "locked.famc");
    fs::permissions(dir_ / "locked.famc", fs::perms::none);
    EXPECT_EQ(famc("info locked.famc"), 4);
    EXPECT_TRUE(contains(err_, "famc: cannot open locked.famc: Permission denied")) << err_;
    EXPECT_EQ(famc("cycles locked.famc"), 4);
  }
  EXPECT_FALSE(exists("x.pc2") || exists("d") || exists("t.txt") || exists("x.famc"));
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
  EXPECT_TRUE(contains(err_, "no_such_dir/s.famc: cannot create")) << err_;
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

// --- nothing is ever lost ------------------------------------------------------------------------

TEST_F(Cli, DecodeRefusesToWriteOverItsInput) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  const auto before = snapshot("s.famc");
  EXPECT_EQ(famc("decode s.famc -o s.famc --format pc2"), 2);
  EXPECT_TRUE(contains(err_, "the output s.famc is the input s.famc")) << err_;
  EXPECT_EQ(snapshot("s.famc"), before);
  EXPECT_EQ(famc("info s.famc"), 0) << err_;  // still a stream
  // The same file under another name: a hard link and a symbolic link.
  fs::create_hard_link(dir_ / "s.famc", dir_ / "hard.pc2");
  fs::create_symlink(dir_ / "s.famc", dir_ / "soft.bin");
  EXPECT_EQ(famc("decode s.famc -o hard.pc2"), 2);
  EXPECT_TRUE(contains(err_, "(the same file)")) << err_;
  EXPECT_EQ(famc("decode s.famc -o soft.bin"), 2);
  EXPECT_EQ(famc("trace s.famc -o hard.pc2"), 2);
  EXPECT_EQ(snapshot("s.famc"), before);
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Cli, EncodeRefusesToWriteOverItsInputs) {
  const auto mesh = snapshot("base");
  const auto cache = snapshot("in.pc2");
  EXPECT_EQ(famc("encode base/1.obj -o base/1.obj"), 2);
  EXPECT_TRUE(contains(err_, "the output base/1.obj is the input base/1.obj")) << err_;
  EXPECT_EQ(famc("encode base/1.obj --pc2 in.pc2 -o in.pc2"), 2);
  EXPECT_TRUE(contains(err_, "the output in.pc2 is the input in.pc2")) << err_;
  EXPECT_EQ(famc("encode base/1.obj --pc2 in.pc2 -o ./base/../in.pc2"), 2);
  EXPECT_EQ(famc("encode in -o in"), 2);  // the input folder itself
  EXPECT_EQ(snapshot("base"), mesh);
  EXPECT_EQ(snapshot("in.pc2"), cache);
  EXPECT_TRUE(temporaries().empty());
}

// A 9-frame decode into a folder holding the 61 frames of another animation must not leave 52 of them
// behind: refused, or with --force the folder replaced as a whole.
TEST_F(Cli, DecodeIntoAFolderOfOtherFramesIsRefusedOrReplacedWhole) {
  write_obj_folder(test::synthetic_animation(4, 3, 61, 7), path("old"));
  ASSERT_EQ(famc("encode in -o s.famc --bits 12"), 0) << err_;
  const auto before = snapshot("old");
  ASSERT_EQ(before.size(), 61u);
  EXPECT_EQ(famc("decode s.famc -o old"), 2);
  EXPECT_TRUE(contains(err_, "the output folder old is not empty (61 files")) << err_;
  EXPECT_TRUE(contains(err_, "--force")) << err_;
  EXPECT_EQ(snapshot("old"), before);

  ASSERT_EQ(famc("decode s.famc -o old --force"), 0) << err_;
  const AnimatedMesh decoded = read_animation(path("old"));
  EXPECT_EQ(decoded.frames.size(), 9u);
  EXPECT_EQ(snapshot("old").size(), 9u);  // 1.obj .. 9.obj and nothing else
  ASSERT_EQ(famc("decode s.famc -o fresh"), 0) << err_;
  EXPECT_EQ(snapshot("fresh").size(), 9u);
  EXPECT_EQ(read_animation(path("fresh")).frames, decoded.frames);

  // An empty folder is written into; a folder with subfolders is never replaced.
  ASSERT_EQ(famc("decode s.famc -o empty --format off"), 0) << err_;
  EXPECT_EQ(snapshot("empty").size(), 9u);
  fs::create_directories(dir_ / "tree" / "sub");
  EXPECT_EQ(famc("decode s.famc -o tree --force"), 2);
  EXPECT_TRUE(contains(err_, "holds a subfolder ('sub')")) << err_;
  EXPECT_TRUE(fs::is_directory(dir_ / "tree" / "sub"));
  // A folder that holds the input is never replaced either.
  fs::create_directories(dir_ / "holder");
  fs::copy_file(dir_ / "s.famc", dir_ / "holder" / "s.famc");
  EXPECT_EQ(famc("decode holder/s.famc -o holder --force"), 2);
  EXPECT_TRUE(contains(err_, "contains the input")) << err_;
  EXPECT_TRUE(exists("holder/s.famc"));
  EXPECT_TRUE(temporaries().empty());
}

// Write errors (files limited to 1 KiB in the child): the old output stays as it was, nothing
// partial or temporary is left, exit 4.
TEST_F(Cli, AWriteErrorKeepsTheOldPc2) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 12"), 0) << err_;
  std::ofstream(dir_ / "out.pc2", std::ios::binary) << "the previous output";
  const auto before = snapshot("out.pc2");
  EXPECT_EQ(famc_limited("decode s.famc -o out.pc2", 1024), 4) << err_;
  EXPECT_TRUE(contains(err_, "out.pc2: write error")) << err_;
  EXPECT_EQ(snapshot("out.pc2"), before);
  EXPECT_TRUE(temporaries().empty());
  ASSERT_EQ(famc("decode s.famc -o out.pc2"), 0) << err_;  // without the limit it works
  EXPECT_EQ(fs::file_size(dir_ / "out.pc2"), 32u + 50 * 9 * 12);
}

TEST_F(Cli, AWriteErrorKeepsTheOldFolderOrLeavesNone) {
  ASSERT_EQ(famc("encode in -o old.famc --bits 4"), 0) << err_;
  ASSERT_EQ(famc("decode old.famc -o out_obj"), 0) << err_;
  ASSERT_EQ(famc("encode in -o s.famc --bits 12"), 0) << err_;
  const auto before = snapshot("out_obj");
  EXPECT_EQ(famc_limited("decode s.famc -o out_obj --force", 1024), 4) << err_;
  EXPECT_TRUE(contains(err_, "write error")) << err_;
  EXPECT_EQ(snapshot("out_obj"), before);
  EXPECT_EQ(famc_limited("decode s.famc -o new_obj", 1024), 4) << err_;
  EXPECT_FALSE(exists("new_obj"));
  EXPECT_TRUE(temporaries().empty());
}

TEST_F(Cli, AWriteErrorKeepsTheOldStream) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 4"), 0) << err_;
  const auto before = snapshot("s.famc");
  EXPECT_EQ(famc_limited("encode in -o s.famc --bits 13", fs::file_size(dir_ / "s.famc")), 4) << err_;
  EXPECT_EQ(snapshot("s.famc"), before);
  EXPECT_TRUE(temporaries().empty());
}

// --- command-line conventions --------------------------------------------------------------------

TEST_F(Cli, VersionNamesTheReleaseRevisionAndBitstream) {
  ASSERT_EQ(famc("--version"), 0) << err_;
  EXPECT_TRUE(contains(out_, "famc 0.1.0 (git ")) << out_;
  EXPECT_TRUE(contains(out_, "bitstream version 1, profile famc-v1")) << out_;
}

TEST_F(Cli, HelpListsEveryCommandWithItsSynopsisAndSummary) {
  ASSERT_EQ(famc("--help"), 0);
  for (const char* synopsis :
       {"famc encode INPUT --output OUT.famc [options]", "famc decode STREAM --output OUT [options]",
        "famc info STREAM [options]", "famc compare A B [options]", "famc verify --golden GOLDEN --candidate CANDIDATE",
        "famc trace STREAM [options]", "famc efficiency STREAMS... [options]", "famc vectors [options]"})
    EXPECT_TRUE(contains(out_, synopsis)) << synopsis << "\n" << out_;
  EXPECT_TRUE(contains(out_, "Decode a famc stream with the C model (golden) decoder")) << out_;
  EXPECT_TRUE(contains(out_, "docs/cli.md")) << out_;
}

TEST_F(Cli, UnknownCommandsAndOptionsAreNamed) {
  EXPECT_EQ(famc("frobnicate x"), 2);
  EXPECT_TRUE(contains(err_, "unknown command 'frobnicate'")) << err_;
  EXPECT_EQ(famc(""), 2);
  EXPECT_TRUE(contains(err_, "no command given")) << err_;
  // Named before the missing -o, which CLI11 would otherwise report first.
  EXPECT_EQ(famc("encode --bogus x"), 2);
  EXPECT_TRUE(contains(err_, "encode: unknown option '--bogus'")) << err_;
  EXPECT_FALSE(contains(err_, "required")) << err_;
  EXPECT_EQ(famc("decode s.famc -o out --formt pc2"), 2);
  EXPECT_TRUE(contains(err_, "unknown option '--formt'")) << err_;
  EXPECT_EQ(famc("--bogus"), 2);
  EXPECT_TRUE(contains(err_, "unknown option '--bogus'")) << err_;
}

// -o - writes the data to stdout and moves the report to stderr.
TEST_F(Cli, DashIsStandardOutput) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 10 --quiet"), 0) << err_;
  ASSERT_EQ(famc("encode in -o - --bits 10 --quiet"), 0) << err_;
  EXPECT_EQ(out_, read_text(dir_ / "s.famc"));
  EXPECT_TRUE(contains(err_, "rate      ")) << err_;
  ASSERT_EQ(famc("decode s.famc -o file.pc2"), 0) << err_;
  ASSERT_EQ(famc("decode s.famc -o - --format pc2"), 0) << err_;
  EXPECT_EQ(out_, read_text(dir_ / "file.pc2"));
  EXPECT_TRUE(contains(err_, "decoded   s.famc")) << err_;
  EXPECT_EQ(famc("decode s.famc -o -"), 2);  // a folder format cannot go to stdout
  EXPECT_TRUE(contains(err_, "give --format pc2 or raw")) << err_;
  EXPECT_EQ(famc("decode s.famc -o - --format pc2 --json"), 2);
}

// Killed while encoding, a run with its stdout in a file has logged every line printed before: stdout
// is line buffered (it was fully buffered, and such a log stayed empty).
TEST_F(Cli, AKilledRunHasLoggedEveryLinePrinted) {
  write_obj_folder(test::synthetic_animation(60, 60, 40, 3), path("big"));
  const pid_t pid = start("encode big -o big.famc");
  // The first progress line comes once the input is read and reported, before the encoding.
  bool progress_seen = false;
  int status = 0;
  for (int i = 0; i < 20000 && !progress_seen; ++i) {
    progress_seen = contains(read_text(dir_ / "stderr.txt"), "famc encode:   0 % segmentation");
    if (!progress_seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (waitpid(pid, &status, WNOHANG) == pid) break;
  }
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(progress_seen) << "no progress line on stderr before the run ended";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the encode finished before it could be killed";
  EXPECT_TRUE(contains(read_text(dir_ / "stdout.txt"), "input     big: 3600 vertices, 6962 triangles, 40 frames"))
      << read_text(dir_ / "stdout.txt");
  EXPECT_FALSE(exists("big.famc"));
}

// The same for a run that prints a line per step: killed after three vectors of the suite are written,
// its log holds the lines of the vectors before.
TEST_F(Cli, AKilledSuiteGenerationHasLoggedItsVectors) {
  const pid_t pid = start("vectors --out gen --sources '" FAMC_VECTORS_DIR "/sources'");
  auto vector_folders = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_ / "gen", ec))
      n += e.is_directory() && e.path().filename() != "sources";
    return n;
  };
  int status = 0;
  bool ended = false;
  while (vector_folders() < 3 && !(ended = waitpid(pid, &status, WNOHANG) == pid))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(-pid, SIGKILL);
  if (!ended) waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the generation ended before three vectors were written";
  const std::string log = read_text(dir_ / "stdout.txt");
  EXPECT_TRUE(contains(log, "vector    enc_")) << "log: \"" << log << "\"";
}

// On a terminal (a pseudo-terminal from script(1), util-linux/bsdutils) progress is one bar redrawn in
// place, erased before the report.
TEST_F(Cli, ProgressIsABarOnATerminal) {
  const std::string run = "cd '" + dir_.string() + "' && script -qec \"'" FAMC_CLI "' encode in -o s.famc\" /dev/null >tty.txt 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0);
  const std::string tty = read_text(dir_ / "tty.txt");
  EXPECT_TRUE(contains(tty, "\r[......")) << tty;
  EXPECT_TRUE(contains(tty, "%  segmentation, ") || contains(tty, "% segmentation, ")) << tty;
  EXPECT_TRUE(contains(tty, "] 100% done")) << tty;
  EXPECT_TRUE(contains(tty, "\r\033[Kinput") || contains(tty, "\r\033[Kcoding")) << tty;  // erased, then the report
  EXPECT_FALSE(contains(tty, "famc encode:")) << tty;  // no plain lines
}

TEST_F(Cli, ProgressIsPlainLinesOffATerminalAndQuietSilencesIt) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  // The stages of the default (rate-distortion) encoder.
  for (const char* line : {"famc encode:   0 % segmentation, ", "famc encode:  30 % vertex order, ",
                           "famc encode:  35 % segments, ", "famc encode: 100 % done, "})
    EXPECT_TRUE(contains(err_, line)) << line << "\n" << err_;
  EXPECT_FALSE(contains(err_, "\r")) << "a bar on a log";
  ASSERT_EQ(famc("encode in -o s.famc --quiet"), 0) << err_;
  EXPECT_EQ(err_, "");
}

// The progress of a search that encodes several times (--kg): the percent never goes back (each
// encode is one of at most 12), the time left never grows by more than the time that passed between
// two lines (give or take the rounding of the printed figures), and the first line comes within
// 2 s of the start.
TEST_F(Cli, ProgressIsMonotonicAndItsTimeLeftGrowsNoFasterThanTime) {
  write_obj_folder(test::synthetic_animation(24, 24, 24, 5), path("mid"));
  ASSERT_EQ(famc("encode mid -o mid.famc --kg 0.02 --threads 1"), 0) << err_;
  EXPECT_TRUE(contains(err_, "% search encode 2 (of at most 12): segmentation, ")) << err_;
  std::istringstream lines(err_);
  int percent_before = -1, n = 0, estimates = 0;
  double t_before = -1, left_before = -1;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("famc encode: ", 0) != 0) continue;
    int percent = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "famc encode: %d %%", &percent), 1) << line;
    double t = 0;  // the stage names hold no ", "
    ASSERT_EQ(std::sscanf(line.c_str() + line.find(", ") + 2, "%lf s", &t), 1) << line;
    if (n++ == 0) EXPECT_LE(t, 2.0) << line;
    EXPECT_GE(percent, percent_before) << line;
    EXPECT_GE(t, t_before) << line;
    const size_t about = line.find("about ");
    if (about != std::string::npos) {
      double left = 0;
      char unit[8] = {};
      ASSERT_EQ(std::sscanf(line.c_str() + about, "about %lf %7s", &left, unit), 2) << line;
      const bool minutes = std::string(unit) == "min";
      if (minutes) left *= 60;
      if (left_before >= 0) EXPECT_LE(left, left_before + (t - t_before) + (minutes ? 60.0 : 1.0) + 0.1) << line;
      left_before = left;
      ++estimates;
    }
    percent_before = percent;
    t_before = t;
  }
  EXPECT_GE(n, 3) << err_;
  EXPECT_GE(estimates, 2) << err_;  // the bound was checked at least once
  EXPECT_EQ(percent_before, 100) << err_;
}

// --- JSON documents ------------------------------------------------------------------------------

nlohmann::json parse_json(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not one JSON document: " << e.what() << "\n" << text;
    return nlohmann::json::object();
  }
}

uint32_t le32_at(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<uint8_t>(bytes[at + static_cast<size_t>(i)]);
  return v;
}

// The offsets of the byte counts of the skinning section and of each segment, read from the stream's
// bytes here (docs/bitstream.md, "Stream structure": a 40-byte header, then sections of a u32le byte
// count and that many bytes).
std::vector<size_t> section_offsets(const std::string& stream) {
  std::vector<size_t> offsets;
  for (size_t at = 40; at + 4 <= stream.size(); at += 4 + le32_at(stream, at)) offsets.push_back(at);
  return offsets;  // I mesh, skinning, segments
}

void expect_envelope(const nlohmann::json& j, const char* command, int exit_code) {
  EXPECT_EQ(j.value("command", ""), command) << j.dump(1);
  EXPECT_EQ(j.value("schema_version", 0), 1);
  EXPECT_EQ(j["famc"].value("bitstream_version", 0), 1);
  EXPECT_EQ(j["famc"].value("version", ""), "0.1.0");
  EXPECT_EQ(j.value("exit_code", -1), exit_code) << j.dump(1);
  EXPECT_TRUE(j.contains("warnings") && j.contains("error"));
}

TEST_F(Cli, InfoJson) {
  ASSERT_EQ(famc("encode in -o s.famc --segment 4 --quiet"), 0) << err_;
  ASSERT_EQ(famc("info s.famc --json"), 0) << err_;
  const nlohmann::json j = parse_json(out_);
  expect_envelope(j, "info", 0);
  EXPECT_EQ(j["error"], nullptr);
  const std::string stream = read_text(dir_ / "s.famc");
  EXPECT_EQ(j["stream"]["bytes"], stream.size());
  EXPECT_EQ(j["header"]["num_vertices"], 50);
  EXPECT_EQ(j["header"]["num_p_frames"], 8);
  EXPECT_EQ(j["header"]["segment_frames"], 4);
  EXPECT_EQ(j["parts"]["total_bytes"], stream.size());
  const std::vector<size_t> offsets = section_offsets(stream);
  ASSERT_EQ(offsets.size(), 4u);
  ASSERT_EQ(j["segments"].size(), 2u);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(j["segments"][s]["offset"], offsets[2 + s]);
    EXPECT_EQ(j["segments"][s]["payload_bytes"], le32_at(stream, offsets[2 + s]));
    EXPECT_EQ(j["segments"][s]["first_frame"], 1 + 4 * s);
    EXPECT_EQ(j["segments"][s]["last_frame"], 4 + 4 * s);
  }
  EXPECT_EQ(j["damage"], nullptr);
}

// A stream whose last segment is cut: info prints the header and the segments before, then the
// segment and byte offset where the byte counts stop; decode --keep-going writes those frames.
TEST_F(Cli, ADamagedStreamIsShownUpToTheDamageAndDecodedWithKeepGoing) {
  ASSERT_EQ(famc("encode in -o s.famc --segment 4 --bits 12 --quiet"), 0) << err_;
  const std::string stream = read_text(dir_ / "s.famc");
  const size_t last = section_offsets(stream)[3];
  std::ofstream(dir_ / "cut.famc", std::ios::binary) << stream.substr(0, last + 10);
  const std::string where = "segment 1 of 2 (P frames 5..8) at byte " + std::to_string(last) + ", stopped at byte " +
                            std::to_string(last + 10);

  EXPECT_EQ(famc("info cut.famc"), 3);
  EXPECT_TRUE(contains(out_, "vertices  50, triangles 72")) << out_;
  EXPECT_TRUE(contains(out_, "      0         1..4")) << out_;
  EXPECT_FALSE(contains(out_, "5..8  ")) << out_;
  EXPECT_TRUE(contains(out_, "damaged   " + where + ": truncated: segment truncated")) << out_;
  EXPECT_TRUE(contains(err_, "famc: decode error (truncated): " + where)) << err_;
  EXPECT_EQ(famc("info cut.famc --json"), 3);
  nlohmann::json j = parse_json(out_);
  expect_envelope(j, "info", 3);
  EXPECT_EQ(j["error"]["decode_status"], "truncated");
  EXPECT_EQ(j["header"]["num_vertices"], 50);
  EXPECT_EQ(j["segments"].size(), 1u);
  EXPECT_EQ(j["damage"]["part"], "segment");
  EXPECT_EQ(j["damage"]["segment"], 1);
  EXPECT_EQ(j["damage"]["offset"], last);

  ASSERT_EQ(famc("decode s.famc -o full.pc2"), 0) << err_;
  EXPECT_EQ(famc("decode cut.famc -o part.pc2"), 3);
  EXPECT_FALSE(exists("part.pc2"));
  EXPECT_EQ(famc("decode cut.famc -o part.pc2 --keep-going"), 3);
  EXPECT_TRUE(contains(out_, "partial   frames 0..4 of 8: decoding stopped in " + where)) << out_;
  EXPECT_TRUE(contains(err_, "--keep-going wrote the 5 frames decoded before it to part.pc2")) << err_;
  const AnimatedMesh full = read_animation(path("base/1.obj"), path("full.pc2"));
  const AnimatedMesh part = read_animation(path("base/1.obj"), path("part.pc2"));
  ASSERT_EQ(part.frames.size(), 5u);
  for (size_t f = 0; f < 5; ++f) EXPECT_EQ(part.frames[f], full.frames[f]) << "frame " << f;
  // A stream cut inside its I mesh has no frame to write.
  std::ofstream(dir_ / "head.famc", std::ios::binary) << stream.substr(0, 60);
  EXPECT_EQ(famc("decode head.famc -o head.pc2 --keep-going"), 3);
  EXPECT_FALSE(exists("head.pc2"));
}

TEST_F(Cli, EncodeDecodeCompareAndEfficiencyJson) {
  ASSERT_EQ(famc("encode in -o s.famc --segment 4 --bits 12 --check --json"), 0) << err_;
  nlohmann::json j = parse_json(out_);
  expect_envelope(j, "encode", 0);
  const size_t bytes = fs::file_size(dir_ / "s.famc");
  EXPECT_EQ(j["stream"]["bytes"], bytes);
  EXPECT_EQ(j["stream"]["parts"]["total_bytes"], bytes);
  EXPECT_EQ(j["rate"]["stream_bits"], 8 * bytes);
  EXPECT_DOUBLE_EQ(j["rate"]["bits_per_vertex_per_frame"].get<double>(), 8.0 * static_cast<double>(bytes) / (50 * 9));
  EXPECT_EQ(j["input"]["vertices"], 50);
  EXPECT_EQ(j["input"]["frames"], 9);
  EXPECT_EQ(j["coding"]["segment_frames"], 4);
  EXPECT_EQ(j["coding"]["quant_bits"], 12);
  EXPECT_EQ(j["check"]["bit_exact"], true);

  ASSERT_EQ(famc("decode s.famc -o out.bin --md5 --json"), 0) << err_;
  j = parse_json(out_);
  expect_envelope(j, "decode", 0);
  EXPECT_EQ(j["output"]["format"], "raw");
  EXPECT_EQ(j["decoded"]["frames"], 9);
  EXPECT_EQ(j["partial"], false);
  const std::string raw = read_text(dir_ / "out.bin");
  EXPECT_EQ(raw.size(), 6u * 50 * 9);
  EXPECT_EQ(j["output_md5"], test::md5_hex(reinterpret_cast<const uint8_t*>(raw.data()), raw.size()));

  // b differs from a in one coordinate, by 0.25.
  AnimatedMesh moved = read_animation(path("in"));
  moved.frames[3][17][1] += 0.25;
  write_obj_folder(moved, path("moved"));
  EXPECT_EQ(famc("compare in moved --max-error 0.1 --json"), 1);
  j = parse_json(out_);
  expect_envelope(j, "compare", 1);
  EXPECT_EQ(j["shapes_match"], true);
  EXPECT_NEAR(j["distortion"]["max_abs_error"].get<double>(), 0.25, 1e-8);
  EXPECT_EQ(j["check"]["passed"], false);
  EXPECT_EQ(j["a"]["kind"], "mesh");
  EXPECT_EQ(j["b"]["frames"], 9);

  // The coded bits of the bins, the CABAC framing and the raw bytes add up to the stream (the
  // telescoping accounting of vectors/efficiency.h).
  ASSERT_EQ(famc("efficiency s.famc --json"), 0) << err_;
  j = parse_json(out_);
  expect_envelope(j, "efficiency", 0);
  EXPECT_EQ(j["stream_bits"], 8 * bytes);
  EXPECT_NEAR(j["all_bins"]["coded_bits"].get<double>() + j["framing_bits"].get<double>() + j["raw_bits"].get<double>(),
              8.0 * static_cast<double>(bytes), 1e-6);
  EXPECT_GE(j["parts"].size(), 5u);
}

TEST_F(Cli, JsonOnFailureCarriesTheExitCodeAndError) {
  ASSERT_EQ(famc("encode in -o s.famc --quiet"), 0) << err_;
  EXPECT_EQ(famc("decode s.famc -o s.famc --format pc2 --json"), 2);
  const nlohmann::json j = parse_json(out_);
  expect_envelope(j, "decode", 2);
  EXPECT_EQ(j["exit_status"], "bad_input");
  EXPECT_NE(j["error"]["message"].get<std::string>().find("is the input"), std::string::npos) << j.dump(1);
  EXPECT_TRUE(contains(err_, "famc: the output s.famc is the input")) << err_;
}

// --- inputs ----------------------------------------------------------------------------------------

// The synthetic animation as one OBJ file, one object per frame, the way exporters write them
// (faces in the file's global indices), with normals and texture coordinates the codec drops.
std::string objects_obj(const AnimatedMesh& m) {
  std::ostringstream o;
  o.precision(17);
  for (size_t f = 0; f < m.frames.size(); ++f) {
    o << "o frame" << f << "\n";
    for (const Position& p : m.frames[f]) o << "v " << p[0] << " " << p[1] << " " << p[2] << "\nvn 0 0 1\n";
    o << "vt 0 0\n";
    for (const Triangle& t : m.triangles) {
      o << "f";
      for (uint32_t i : t) o << " " << f * m.num_vertices + i + 1 << "/1";
      o << "\n";
    }
  }
  return o.str();
}

TEST_F(Cli, ObjectsAsFramesAndWhatTheInputLoses) {
  std::ofstream(dir_ / "anim.obj") << objects_obj(mesh_);
  ASSERT_EQ(famc("encode anim.obj -o s.famc --objects-as-frames --quiet --check"), 0) << err_;
  EXPECT_TRUE(contains(out_, "objects   anim.obj: read 9 objects as 9 frames of 50 vertices and 72 triangles")) << out_;
  EXPECT_TRUE(contains(out_, "input     anim.obj: 50 vertices, 72 triangles, 9 frames")) << out_;
  EXPECT_TRUE(contains(err_, "famc: warning: anim.obj: 450 normals (vn lines) dropped")) << err_;
  EXPECT_TRUE(contains(err_, "famc: warning: anim.obj: 9 texture coordinates (vt lines) dropped")) << err_;
  EXPECT_FALSE(contains(err_, "merged")) << err_;
  // The same frames as the folder of OBJ files (written with 9 significant digits).
  EXPECT_EQ(famc("compare in anim.obj --objects-as-frames --max-error 1e-7"), 0) << out_ << err_;
  // Without the option one merged frame, and a warning saying how to get the frames.
  ASSERT_EQ(famc("encode anim.obj -o merged.famc --quiet --json"), 0) << err_;
  EXPECT_TRUE(contains(err_, "9 objects (o lines, 'frame0' .. 'frame8') merged into one mesh of 450 vertices")) << err_;
  const nlohmann::json j = parse_json(out_);
  EXPECT_EQ(j["input"]["frames"], 1);
  ASSERT_EQ(j["warnings"].size(), 3u);
  EXPECT_NE(j["warnings"][2].get<std::string>().find("--objects-as-frames"), std::string::npos);
  EXPECT_EQ(famc("encode in -o s.famc --objects-as-frames"), 2);  // a folder
}

// compare --fps samples a glTF as encode --fps does (without it, 2 keyframes against 38 frames).
TEST_F(Cli, CompareSamplesAGltfLikeEncode) {
  const std::string glb = "'" FAMC_RIGGED_FIGURE "'";
  ASSERT_EQ(famc("encode " + glb + " -o s.famc --fps 30 --bits 12 --quiet"), 0) << err_;
  EXPECT_TRUE(contains(out_, "370 vertices, 256 triangles, 38 frames")) << out_;
  EXPECT_EQ(famc("compare " + glb + " s.famc"), 1);
  EXPECT_TRUE(contains(out_, "shapes differ: 370 vertices x 2 frames vs 370 x 38")) << out_;
  EXPECT_EQ(famc("compare " + glb + " s.famc --fps 30 --max-error 1e-3"), 0) << out_ << err_;
  EXPECT_TRUE(contains(out_, "38 frames")) << out_;
  EXPECT_EQ(famc("compare in s.famc --fps 30"), 2);  // no glTF to sample
}

// famc cycles: the estimate's report and JSON agree, the knobs and the config file act, the phases add
// up, and what has no hardware decoder or does not decode is refused with its exit code (the estimate
// itself is checked against the RTL cycle for cycle in tests/cycles).
TEST_F(Cli, CyclesEstimatesTheHardwareDecoderAndRefusesWhatItCannot) {
  ASSERT_EQ(famc("encode in -o s.famc --bits 10 --segment 4"), 0) << err_;
  ASSERT_EQ(famc("cycles s.famc --json"), 0) << err_;
  const nlohmann::json standard = parse_json(out_);
  EXPECT_EQ(standard.at("command"), "cycles");
  EXPECT_EQ(standard.at("config").at("name"), "standard");
  const uint64_t cycles = standard.at("cycles");
  ASSERT_GT(cycles, 0u);
  uint64_t phase_cycles = 0;
  for (const auto& ph : standard.at("phases")) phase_cycles += ph.at("cycles").get<uint64_t>();
  EXPECT_EQ(phase_cycles + 1, cycles);
  EXPECT_EQ(standard.at("processes").size(), 4u);
  EXPECT_EQ(standard.at("clock"), nullptr);
  ASSERT_EQ(famc("cycles s.famc"), 0) << err_;
  EXPECT_TRUE(contains(out_, "cycles      " + std::to_string(cycles) + " ")) << out_;
  EXPECT_TRUE(contains(out_, "segment 1")) << out_;

  // a faster configuration takes fewer cycles; a file with its settings is the same configuration
  ASSERT_EQ(famc("cycles s.famc --config fast --json"), 0) << err_;
  const nlohmann::json fast = parse_json(out_);
  EXPECT_LT(fast.at("cycles").get<uint64_t>(), cycles);
  {
    std::ofstream cfg(path("fast.cfg"));
    cfg << "# the fast configuration\nbypass_per_cycle = 3\nidct_lanes = 32\n";
  }
  ASSERT_EQ(famc("cycles s.famc --config fast.cfg --json"), 0) << err_;
  EXPECT_EQ(parse_json(out_).at("cycles"), fast.at("cycles"));
  ASSERT_EQ(famc("cycles s.famc --bypass-per-cycle 3 --idct-lanes 32 --json"), 0) << err_;
  EXPECT_EQ(parse_json(out_).at("config").at("name"), "fast");
  EXPECT_EQ(parse_json(out_).at("cycles"), fast.at("cycles"));

  // per frame: the I mesh frame and the 8 P frames; at a clock, the frame rate and whether it keeps up
  ASSERT_EQ(famc("cycles s.famc --per frame --clock 250MHz --fps 30 --json"), 0) << err_;
  const nlohmann::json timed = parse_json(out_);
  EXPECT_EQ(timed.at("frames").size(), 9u);
  EXPECT_DOUBLE_EQ(timed.at("clock").at("hz").get<double>(), 250e6);
  EXPECT_EQ(timed.at("clock").at("fps").at("keeps_up"), true);
  ASSERT_EQ(famc("cycles s.famc --clock 1kHz --fps 30"), 0) << err_;
  EXPECT_TRUE(contains(out_, "does NOT keep up")) << out_;

  EXPECT_EQ(famc("cycles s.famc --idct-lanes 3"), 2);
  EXPECT_TRUE(contains(err_, "idct_lanes")) << err_;
  EXPECT_EQ(famc("cycles s.famc --clock fast"), 2);
  EXPECT_EQ(famc("cycles s.famc --clock 250"), 2);  // 250 Hz was almost never meant: the unit is required
  EXPECT_TRUE(contains(err_, "give the unit (Hz, kHz, MHz or GHz)")) << err_;
  EXPECT_EQ(famc("cycles s.famc --clock 250e6"), 2);
  for (const auto& [clock, hz] : {std::pair<const char*, double>{"250MHz", 250e6}, {"1.2GHz", 1.2e9},
                                  {"800kHz", 800e3}, {"'250 mhz'", 250e6}, {"5e8Hz", 5e8}}) {
    ASSERT_EQ(famc(std::string("cycles s.famc --json --clock ") + clock), 0) << clock << ": " << err_;
    EXPECT_DOUBLE_EQ(parse_json(out_).at("clock").at("hz").get<double>(), hz) << clock;
  }
  {  // a repeated key in a configuration file: refused with both lines
    std::ofstream cfg(path("twice.cfg"));
    cfg << "# lanes\nidct_lanes = 4\nbypass_per_cycle = 1\nidct_lanes = 8\n";
  }
  EXPECT_EQ(famc("cycles s.famc --config twice.cfg"), 2);
  EXPECT_TRUE(contains(err_, "twice.cfg:4: `idct_lanes` is set again (first on line 2)")) << err_;
  {
    std::ofstream cfg(path("once.cfg"));
    cfg << "idct_lanes = 8\nbypass_per_cycle = 1\n";
  }
  ASSERT_EQ(famc("cycles s.famc --config once.cfg --json"), 0) << err_;
  EXPECT_EQ(parse_json(out_).at("config").at("idct_lanes"), 8);
  EXPECT_EQ(famc("cycles s.famc --fps 30"), 2);
  EXPECT_EQ(famc("cycles s.famc --per hour"), 2);
  EXPECT_EQ(famc("cycles s.famc --config nowhere"), 2);
  EXPECT_TRUE(contains(err_, "standard, minimal")) << err_;

  ASSERT_EQ(famc("encode in -o n.famc --coder nary"), 0) << err_;
  EXPECT_EQ(famc("cycles n.famc"), 2);
  EXPECT_TRUE(contains(err_, "coder2 and coder3 streams only")) << err_;
  const std::string whole = read_text(dir_ / "s.famc");
  {
    std::ofstream cut(path("cut.famc"), std::ios::binary);
    cut << whole.substr(0, whole.size() / 2);
  }
  EXPECT_EQ(famc("cycles cut.famc --json"), 3);
  EXPECT_EQ(parse_json(out_).at("exit_status"), "decode_error");
}

// The profile's worst case per frame bounds a stream within the hardware profile; for a stream above
// it (V 16 900 > 16 384) the line says that none applies, and the JSON has fits_profile false.
TEST_F(Cli, CyclesWorstCaseSaysWhetherTheStreamFitsTheProfile) {
  ASSERT_EQ(famc("encode in -o s.famc"), 0) << err_;
  ASSERT_EQ(famc("cycles s.famc --json"), 0) << err_;
  nlohmann::json j = parse_json(out_);
  EXPECT_EQ(j.at("fits_profile"), true);
  EXPECT_TRUE(j.at("needs").at("above_profile").empty());
  EXPECT_GT(j.at("worst_case_frame_cycles").get<uint64_t>(), 0u);
  ASSERT_EQ(famc("cycles s.famc"), 0) << err_;
  EXPECT_TRUE(contains(out_, "which bounds this stream (within the profile)")) << out_;

  write_obj_folder(test::synthetic_animation(130, 130, 2), path("big"));
  ASSERT_EQ(famc("encode big -o big.famc --bits 4 --clusters 1"), 0) << err_;
  ASSERT_EQ(famc("cycles big.famc --json"), 0) << err_;
  j = parse_json(out_);
  EXPECT_EQ(j.at("fits_profile"), false);
  EXPECT_TRUE(j.at("worst_case_frame_cycles").is_null());
  ASSERT_FALSE(j.at("needs").at("above_profile").empty());
  EXPECT_TRUE(contains(j.at("needs").at("above_profile")[0], "num_vertices 16900 > 16384")) << j.at("needs");
  ASSERT_EQ(famc("cycles big.famc --clock 250MHz"), 0) << err_;
  EXPECT_TRUE(contains(out_, "worst case  none applies: the stream is above the hardware profile")) << out_;
  EXPECT_FALSE(contains(out_, "profile's largest stream")) << out_;
}

// A quality finer than the grid can use (the rate-distortion encoder's step is a quarter of a grid
// step at Q = G - 3) is clamped to G - 3 with a warning that says why, in the text and the JSON; the
// fixed rules (where Q counts level bits) are not clamped. An error target reports the q its search
// chose, the same number in the report's coding and target lines and in the JSON.
TEST_F(Cli, QualityBeyondTheGridIsClampedAndTheChosenQualityIsReported) {
  ASSERT_EQ(famc("encode in -o q13.famc --bits 13 --json"), 0) << err_;
  nlohmann::json j = parse_json(out_);
  EXPECT_TRUE(j.at("warnings").empty()) << j.at("warnings");
  EXPECT_EQ(j.at("coding").at("quant_bits"), 13);
  EXPECT_EQ(j.at("coding").at("quality"), 13.0);
  EXPECT_FALSE(j.contains("requested_quant_bits"));
  ASSERT_EQ(famc("encode in -o q15.famc --bits 15 --json"), 0) << err_;
  j = parse_json(out_);
  ASSERT_EQ(j.at("warnings").size(), 1u);
  const std::string warning = j.at("warnings")[0];
  EXPECT_TRUE(contains(warning, "--bits 15 is finer than the 16-bit grid can use")) << warning;
  EXPECT_TRUE(contains(warning, "coding at Q 13")) << warning;
  EXPECT_EQ(j.at("requested_quant_bits"), 15);
  EXPECT_EQ(j.at("coding").at("quant_bits"), 13);
  EXPECT_EQ(read_text(dir_ / "q15.famc"), read_text(dir_ / "q13.famc"));  // coded at Q 13, byte for byte
  ASSERT_EQ(famc("encode in -o q15.famc --bits 15"), 0) << err_;
  EXPECT_TRUE(contains(err_, "famc: warning: --bits 15 is finer")) << err_;
  EXPECT_TRUE(contains(out_, ", Q 13, ")) << out_;
  ASSERT_EQ(famc("encode in -o g12.famc --grid-bits 12 --bits 11 --json"), 0) << err_;
  EXPECT_EQ(parse_json(out_).at("coding").at("quant_bits"), 9);
  ASSERT_EQ(famc("encode in -o fixed.famc --fixed-rules --bits 16 --json"), 0) << err_;
  j = parse_json(out_);
  EXPECT_TRUE(j.at("warnings").empty()) << j.at("warnings");
  EXPECT_EQ(j.at("coding").at("quant_bits"), 16);

  ASSERT_EQ(famc("encode in -o kg.famc --kg 0.5 --json"), 0) << err_;
  j = parse_json(out_);
  const double q = j.at("target").at("quality");
  EXPECT_EQ(j.at("coding").at("quality"), q);
  EXPECT_TRUE(j.at("coding").at("quant_bits").is_null());
  EXPECT_EQ(j.at("coding").at("quality_chosen_by"), "--kg");
  ASSERT_EQ(famc("encode in -o kg.famc --kg 0.5"), 0) << err_;
  char q_text[32];
  std::snprintf(q_text, sizeof q_text, "%.3f", q);
  EXPECT_TRUE(contains(out_, std::string("Q ") + q_text + " (chosen by the --kg search)")) << out_;
  EXPECT_TRUE(contains(out_, std::string("at q ") + q_text)) << out_;
}

// The lines of a text file after its one comment line.
std::vector<std::string> records(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// famc info reads each segment's quantisation steps from its header: the steps the full decoder
// reports (the syntax dump's step_d, step_b, step_residual), and the quality they stand for, which is
// the q famc encode reports in text and JSON (--bits or the --kg / --max-error search's choice) within
// the residual step's rounding.
TEST_F(Cli, InfoReportsTheQuantisationEncodeChose) {
  for (const std::string& target : {"--bits 8", "--bits 11", "--kg 0.5", "--max-error 0.05"}) {
    fs::remove(dir_ / "s.famc");
    ASSERT_EQ(famc("encode in -o s.famc --segment 4 " + target + " --json"), 0) << target << ": " << err_;
    const double q = parse_json(out_).at("coding").at("quality");
    ASSERT_EQ(famc("info s.famc --json"), 0) << err_;
    const nlohmann::json info = parse_json(out_);
    fs::remove_all(dir_ / "d");
    ASSERT_EQ(famc("dump s.famc -o d --format text --stages syntax"), 0) << err_;
    const std::vector<std::string> syntax = records(read_text(dir_ / "d" / "syntax.txt"));
    ASSERT_EQ(info.at("segments").size(), 2u);
    for (size_t s = 0; s < 2; ++s) {
      const nlohmann::json& seg = info.at("segments")[s];
      for (const char* step : {"d", "b", "residual"}) {
        const std::string element = " seg" + std::to_string(s) + " step_" + step + " ";
        std::string value;
        for (const std::string& line : syntax)
          if (contains(line, element)) value = line.substr(line.rfind(' ') + 1);
        EXPECT_EQ(std::to_string(seg.at("steps").at(step).get<uint32_t>()), value) << target << element;
      }
      const double residual = seg.at("steps").at("residual");
      EXPECT_NEAR(seg.at("quality").get<double>(), q, 0.75 / (residual - 0.5)) << target << " segment " << s;
    }
    EXPECT_EQ(info.at("quality"), info.at("segments")[0].at("quality"));
    ASSERT_EQ(famc("info s.famc"), 0) << err_;
    char line[64];
    std::snprintf(line, sizeof line, "quality   q %.3f", info.at("quality").get<double>());
    EXPECT_TRUE(contains(out_, line)) << out_;
  }
}

// famc dump: compact by default (the hex dumps, each X.hex as X.hex.zst, the same bytes once
// decompressed, which famc verify reads on either side; the text dumps only with --format text), the
// size of each stage printed, and --stages, --frames and --segments selecting records (checked
// against the whole text dump: the syntax records name their section, pred and recon their frame).
TEST_F(Cli, DumpIsCompactByDefaultAndSelectsStagesFramesAndSegments) {
  ASSERT_EQ(famc("encode in -o s.famc --segment 4 --quiet"), 0) << err_;
  ASSERT_EQ(famc("dump s.famc -o text --format text"), 0) << err_;
  ASSERT_EQ(famc("dump s.famc -o compact"), 0) << err_;
  const std::string report = out_;
  uint64_t text_bytes = 0, compact_bytes = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "text")) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (name == "dumps.json") continue;
    if (ext != ".txt" && ext != ".hex") {
      EXPECT_EQ(read_text(dir_ / "compact" / name), read_text(e.path())) << name;
      continue;
    }
    text_bytes += fs::file_size(e.path());
    EXPECT_FALSE(exists("compact/" + name)) << name;
    if (ext == ".txt") {
      EXPECT_FALSE(exists("compact/" + name + ".zst")) << name;
      continue;
    }
    const std::string packed = read_text(dir_ / "compact" / (name + ".zst"));
    ASSERT_FALSE(packed.empty()) << name;
    EXPECT_EQ(packed.substr(0, 4), std::string("\x28\xb5\x2f\xfd", 4)) << name << ": not a Zstandard frame";
    compact_bytes += packed.size();
    EXPECT_TRUE(contains(report, "  " + name.substr(0, name.find('.')) + " ")) << report;
  }
  for (const auto& f : parse_json(read_text(dir_ / "compact" / "dumps.json")).at("files"))
    EXPECT_FALSE(contains(f.at("file").get<std::string>(), ".txt")) << f;
  EXPECT_LT(compact_bytes * 3, text_bytes) << compact_bytes << " of " << text_bytes;
  std::printf("[ result   ] famc dump: stage dumps %llu bytes compact, %llu as text and hex\n",
              static_cast<unsigned long long>(compact_bytes), static_cast<unsigned long long>(text_bytes));
  // the compact hex files are the text form's: verify finds every word equal, either way round (a
  // compact golden's text dumps are made from its stream)
  EXPECT_EQ(famc("verify --golden text --candidate compact"), 0) << out_;
  EXPECT_TRUE(contains(out_, "bins.hex")) << out_;
  EXPECT_EQ(famc("verify --golden compact --candidate text"), 0) << out_;
  {
    std::ofstream(dir_ / "compact" / "recon.hex.zst", std::ios::binary) << "not zstd";
  }
  EXPECT_EQ(famc("verify --golden text --candidate compact"), 4);
  EXPECT_TRUE(contains(err_, "recon.hex.zst is not a Zstandard frame")) << err_;

  // --stages and --frames: segment 1 is frames 5..8, the last of the stream
  ASSERT_EQ(famc("dump s.famc -o part --format text --stages syntax,pred,recon --frames 6..7"), 0) << err_;
  for (const auto& e : fs::directory_iterator(dir_ / "part")) {
    const std::string name = e.path().filename().string();
    const std::string stage = name.substr(0, name.find('.'));
    EXPECT_TRUE(stage == "syntax" || stage == "pred" || stage == "recon" || stage == "stream" || stage == "output" ||
                stage == "dumps")
        << name;
  }
  std::vector<std::string> want;
  for (const std::string& r : records(read_text(dir_ / "text" / "recon.txt")))
    if (contains(r, " t6 ") || contains(r, " t7 ")) want.push_back(r);
  EXPECT_EQ(records(read_text(dir_ / "part" / "recon.txt")), want);
  EXPECT_EQ(want.size(), 2u * 50u);
  want.clear();
  for (const std::string& r : records(read_text(dir_ / "text" / "syntax.txt")))
    if (contains(r, " seg1 ")) want.push_back(r);
  EXPECT_EQ(records(read_text(dir_ / "part" / "syntax.txt")), want);
  EXPECT_FALSE(want.empty());
  EXPECT_EQ(read_text(dir_ / "part" / "output.bin"), read_text(dir_ / "text" / "output.bin"));
  const nlohmann::json manifest = parse_json(read_text(dir_ / "part" / "dumps.json"));
  EXPECT_EQ(manifest.at("selection").at("first_frame"), 6);
  EXPECT_EQ(manifest.at("selection").at("last_frame"), 7);
  EXPECT_FALSE(parse_json(read_text(dir_ / "text" / "dumps.json")).contains("selection"));
  // --segments 0: segment 0's records only; frame 0 (the I mesh) belongs to no segment
  ASSERT_EQ(famc("dump s.famc -o seg0 --format text --segments 0"), 0) << err_;
  want.clear();
  for (const std::string& r : records(read_text(dir_ / "text" / "syntax.txt")))
    if (contains(r, " seg0 ")) want.push_back(r);
  EXPECT_EQ(records(read_text(dir_ / "seg0" / "syntax.txt")), want);
  EXPECT_TRUE(records(read_text(dir_ / "seg0" / "imesh.txt")).empty());
  for (const std::string& r : records(read_text(dir_ / "seg0" / "pred.txt"))) EXPECT_EQ(r.rfind("s0 ", 0), 0u) << r;
  // frame 0 alone: the I mesh, the triangles and the sections before the segments, no DCT row
  ASSERT_EQ(famc("dump s.famc -o f0 --format text --frames 0"), 0) << err_;
  EXPECT_EQ(read_text(dir_ / "f0" / "imesh.hex"), read_text(dir_ / "text" / "imesh.hex"));
  EXPECT_EQ(read_text(dir_ / "f0" / "triangles.txt"), read_text(dir_ / "text" / "triangles.txt"));
  EXPECT_TRUE(records(read_text(dir_ / "f0" / "levels.txt")).empty());
  EXPECT_TRUE(records(read_text(dir_ / "f0" / "recon.hex")).empty());
  for (const std::string& r : records(read_text(dir_ / "f0" / "syntax.txt")))
    EXPECT_FALSE(contains(r, " seg0 ") || contains(r, " seg1 ")) << r;

  for (const char* bad : {"--stages nope", "--stages bins,", "--frames 5..2", "--frames x", "--frames -1",
                          "--segments 1,a", "--format zip"}) {
    EXPECT_EQ(famc(std::string("dump s.famc -o bad ") + bad), 2) << bad;
    EXPECT_FALSE(exists("bad")) << bad;
    EXPECT_TRUE(contains(err_, "famc: ")) << bad << ": " << err_;
  }
}

// docs/cli.md documents every command famc --help lists and every option of each.
TEST_F(Cli, DocsDescribeEveryCommandAndOption) {
  const std::string docs = read_text(FAMC_DOCS_CLI);
  ASSERT_FALSE(docs.empty());
  ASSERT_EQ(famc("--help"), 0);
  std::istringstream help(out_);
  std::vector<std::string> commands;
  for (std::string line; std::getline(help, line);)
    if (line.rfind("  famc ", 0) == 0) commands.push_back(line.substr(7, line.find(' ', 7) - 7));
  ASSERT_GE(commands.size(), 10u) << out_;
  for (const std::string& command : commands) {
    EXPECT_TRUE(contains(docs, "## famc " + command + "\n")) << command;
    ASSERT_EQ(famc(command + " --help"), 0) << command;
    // An option line: "  -o,--output OUT REQUIRED  ..." or "  --fps FLOAT ...".
    std::istringstream options(out_.substr(out_.find("Options:")));
    for (std::string line; std::getline(options, line);) {
      const size_t at = line.find_first_not_of(' ');
      if (at != 2 || line[at] != '-') continue;
      const std::string names = line.substr(at, line.find(' ', at) - at);
      const std::string option = names.substr(names.rfind("--"));
      if (option == "--help") continue;
      EXPECT_TRUE(contains(docs, "`" + option) || contains(docs, ", " + option + " ")) << command << " " << option;
    }
  }
  for (const char* code : {"| 0 | `ok`", "| 1 | `check_failed`", "| 2 | `bad_input`", "| 3 | `decode_error`", "| 4 | `io_error`"})
    EXPECT_TRUE(contains(docs, code)) << code;
}

}  // namespace
}  // namespace famc
