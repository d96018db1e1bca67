// A ByteSource that reads a file through a 64 KiB buffer, so that a stream of any length is decoded
// without holding it in memory.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "common/byte_source.h"

namespace famc {

class FileByteSource final : public ByteSource {
 public:
  // Opens `path` for reading; check error() before use.
  explicit FileByteSource(const std::string& path);
  ~FileByteSource() override;
  FileByteSource(const FileByteSource&) = delete;
  FileByteSource& operator=(const FileByteSource&) = delete;

  bool next_byte(uint8_t& byte) override {
    if (next_ == filled_ && !refill()) return false;
    byte = buffer_[next_++];
    ++position_;
    return true;
  }
  uint64_t position() const override { return position_; }

  // Empty while all is well; otherwise why the file could not be opened or read ("path: reason").
  // A decoder sees a read error as the end of the data, so a caller that gets `truncated` back
  // checks this first to tell an I/O error from a short stream.
  const std::string& error() const { return error_; }

 private:
  bool refill();

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string error_;
  std::vector<uint8_t> buffer_;
  size_t next_ = 0, filled_ = 0;
  uint64_t position_ = 0;
  bool at_end_ = false;  // end of file or error: next_byte keeps returning false
};

}  // namespace famc
