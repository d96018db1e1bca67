#include "stream_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "codec/file_byte_source.h"
#include "errors.h"

namespace famc::cli {
namespace {

// The decoders see a read error as the end of the data; this tells the two apart.
void throw_if_unreadable(const FileByteSource& src) {
  if (!src.error().empty()) throw IoError(src.error());
}

}  // namespace

void write_stream_file(const std::string& path, const std::vector<uint8_t>& bytes) {
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw IoError(tmp + ": cannot create: " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw IoError(tmp + ": write error");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot replace with " + tmp + ": " + std::strerror(error));
  }
}

bool is_stream_file(const std::string& path) {
  FileByteSource src(path);
  for (uint8_t expected : kMagic) {
    uint8_t byte;
    if (!src.next_byte(byte) || byte != expected) return false;
  }
  return true;
}

DecodedAnimation decode_stream_file(const std::string& path, unsigned threads) {
  FileByteSource src(path);
  throw_if_unreadable(src);
  DecodedAnimation decoded;
  const Status st = decode_animation(src, decoded, threads);
  throw_if_unreadable(src);
  if (!st.ok()) throw StreamError(st);
  return decoded;
}

Status read_stream_file_info(const std::string& path, StreamInfo& info) {
  FileByteSource src(path);
  throw_if_unreadable(src);
  const Status st = read_stream_info(src, info);
  throw_if_unreadable(src);
  return st;
}

}  // namespace famc::cli
