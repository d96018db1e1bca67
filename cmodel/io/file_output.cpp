#include "io/file_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace famc {

std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();  // "out/" names the folder "out"
  return p +".famc-tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void write_file_atomically(const std::string& path, std::string_view data) {
  const std::string tmp = temporary_name(path);
  // O_EXCL: never write into a file someone else created under that name.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  const char* p = data.data();
  size_t left = data.size();
  int error = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_error = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": cannot replace it with " + tmp + ": " + std::strerror(rename_error));
  }
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": write error: " + std::strerror(error) + " (the file was not changed)");
  }
}

StagedFolder::StagedFolder(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  staging_ = temporary_name(dir_);
  if (::mkdir(staging_.c_str(), 0777) != 0)
    throw std::runtime_error(dir_ + ": cannot create " + staging_ + ": " + std::strerror(errno));
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::commit() {
  std::error_code ec;
  const bool replacing = fs::exists(fs::symlink_status(dir_, ec));
  std::string aside;
  if (replacing) {
    aside = temporary_name(dir_);
    if (std::rename(dir_.c_str(), aside.c_str()) != 0)
      throw std::runtime_error(dir_ + ": cannot move the old folder aside: " + std::strerror(errno));
  }
  if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
    const int error = errno;
    if (replacing) std::rename(aside.c_str(), dir_.c_str());  // put the old folder back
    throw std::runtime_error(dir_ + ": cannot move " + staging_ + " into place: " + std::strerror(error));
  }
  committed_ = true;
  if (replacing) fs::remove_all(aside, ec);
}

}  // namespace famc
