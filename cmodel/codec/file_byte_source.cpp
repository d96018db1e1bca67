#include "codec/file_byte_source.h"

#include <cerrno>
#include <cstring>

namespace famc {

constexpr size_t kBufferBytes = size_t{64} << 10;

FileByteSource::FileByteSource(const std::string& path) : path_(path), buffer_(kBufferBytes) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    error_ = path + ": cannot open: " + std::strerror(errno);
    at_end_ = true;
  }
}

FileByteSource::~FileByteSource() {
  if (file_) std::fclose(file_);
}

bool FileByteSource::refill() {
  if (at_end_) return false;
  next_ = 0;
  filled_ = std::fread(buffer_.data(), 1, buffer_.size(), file_);
  if (filled_ > 0) return true;
  at_end_ = true;
  if (std::ferror(file_)) error_ = path_ + ": read error: " + std::strerror(errno);
  return false;
}

}  // namespace famc
