// io/file_output.h: a file replaced atomically, a staged folder moved into place only on commit, and
// on a write error (RLIMIT_FSIZE in a forked child) the old file or folder unchanged and no
// temporary left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

#include "io/file_output.h"

namespace fs = std::filesystem;

namespace famc {
namespace {

class FileOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device entropy;
    dir_ = fs::temp_directory_path() / ("famc_test_file_output_" + std::to_string(entropy()) + std::to_string(entropy()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // Everything in the folder, by name.
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::directory_iterator(dir_)) n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
  }
  // Runs `fn` in a child whose files may not grow beyond `limit` bytes; returns 0 when fn returned, 1
  // when it threw std::runtime_error (the documented failure), 2 otherwise.
  static int in_limited_child(rlim_t limit, const std::function<void()>& fn) {
    const pid_t pid = fork();
    if (pid == 0) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit l{limit, limit};
      setrlimit(RLIMIT_FSIZE, &l);
      try {
        fn();
        _exit(0);
      } catch (const std::runtime_error&) {
        _exit(1);
      } catch (...) {
        _exit(2);
      }
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

TEST_F(FileOutput, WritesAndReplacesAFile) {
  write_file_atomically(path("a"), "first");
  EXPECT_EQ(read(path("a")), "first");
  write_file_atomically(path("a"), std::string(100000, 'x'));
  EXPECT_EQ(read(path("a")), std::string(100000, 'x'));
  EXPECT_EQ(names(), std::vector<std::string>{"a"});
}

TEST_F(FileOutput, AWriteErrorKeepsTheOldFile) {
  write_file_atomically(path("a"), "old contents");
  EXPECT_EQ(in_limited_child(4096, [&] { write_file_atomically(path("a"), std::string(10000, 'n')); }), 1);
  EXPECT_EQ(read(path("a")), "old contents");
  EXPECT_EQ(names(), std::vector<std::string>{"a"});
  try {
    write_file_atomically(path("no_such_folder/a"), "x");
    ADD_FAILURE() << "no error for a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder/a: cannot create"), std::string::npos) << e.what();
  }
}

TEST_F(FileOutput, AStagedFolderAppearsOnlyOnCommit) {
  {
    StagedFolder staged(path("out"));
    write_file_atomically(staged.path() + "/1.obj", "frame");
    EXPECT_FALSE(fs::exists(path("out")));
  }  // no commit: nothing left
  EXPECT_TRUE(names().empty());
  StagedFolder staged(path("out/"));
  write_file_atomically(staged.path() + "/1.obj", "frame");
  staged.commit();
  EXPECT_EQ(read(path("out/1.obj")), "frame");
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
}

TEST_F(FileOutput, CommitReplacesTheOldFolderAsAWhole) {
  fs::create_directories(path("out"));
  for (int f = 1; f <= 61; ++f) write_file_atomically(path("out/" + std::to_string(f) + ".obj"), "old");
  StagedFolder staged(path("out"));
  for (int f = 1; f <= 5; ++f) write_file_atomically(staged.path() + "/" + std::to_string(f) + ".obj", "new");
  staged.commit();
  std::vector<std::string> frames;
  for (const auto& e : fs::directory_iterator(path("out"))) frames.push_back(read(e.path().string()));
  EXPECT_EQ(frames, std::vector<std::string>(5, "new"));
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
}

TEST_F(FileOutput, AWriteErrorInAStagedFolderKeepsTheOldOne) {
  fs::create_directories(path("out"));
  write_file_atomically(path("out/1.obj"), "old");
  EXPECT_EQ(in_limited_child(4096, [&] {
              StagedFolder staged(path("out"));
              write_file_atomically(staged.path() + "/1.obj", "small");
              write_file_atomically(staged.path() + "/2.obj", std::string(10000, 'n'));
              staged.commit();
            }),
            1);
  EXPECT_EQ(read(path("out/1.obj")), "old");
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
  EXPECT_EQ(std::distance(fs::directory_iterator(path("out")), fs::directory_iterator()), 1);
}

TEST_F(FileOutput, TemporaryNamesAreBesideAndDistinct) {
  const std::string a = temporary_name(path("x.pc2")), b = temporary_name(path("x.pc2"));
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).parent_path(), dir_);
  EXPECT_EQ(a.rfind(path("x.pc2") + ".famc-tmp-" + std::to_string(getpid()) + "-", 0), 0u) << a;
  EXPECT_EQ(temporary_name(path("out/")).rfind(path("out") + ".famc-tmp-", 0), 0u);
}

}  // namespace
}  // namespace famc
