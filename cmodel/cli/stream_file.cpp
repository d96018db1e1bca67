#include "stream_file.h"

#include "codec/file_byte_source.h"
#include "errors.h"
#include "outputs.h"

namespace famc::cli {
namespace {

// The decoders see a read error as the end of the data; this tells the two apart.
void throw_if_unreadable(const FileByteSource& src) {
  if (!src.error().empty()) throw IoError(src.error());
}

// decode(src) on the file, an I/O error thrown as IoError.
template <class Decode>
Status decode_file(const std::string& path, Decode&& decode) {
  FileByteSource src(path);
  throw_if_unreadable(src);
  const Status st = decode(src);
  throw_if_unreadable(src);
  return st;
}

}  // namespace

void write_stream_file(const std::string& path, const std::vector<uint8_t>& bytes) {
  write_output_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), true);
}

bool is_stream_file(const std::string& path) {
  FileByteSource src(path);
  for (uint8_t expected : kMagic) {
    uint8_t byte;
    if (!src.next_byte(byte) || byte != expected) return false;
  }
  return true;
}

Status decode_stream_file(const std::string& path, DecodedAnimation& out, unsigned threads) {
  return decode_file(path, [&](ByteSource& src) { return decode_animation(src, out, threads); });
}

Status decode_stream_file(const std::string& path, DecodedFrames& out, unsigned threads) {
  return decode_file(path, [&](ByteSource& src) { return decode_frames(src, out, threads); });
}

DecodedAnimation decode_whole_stream_file(const std::string& path) {
  DecodedAnimation decoded;
  if (!decode_stream_file(path, decoded).ok()) throw_stream_error(decoded.damage, decoded.header);
  return decoded;
}

Status read_stream_file_info(const std::string& path, StreamInfo& info) {
  FileByteSource src(path);
  throw_if_unreadable(src);
  const Status st = read_stream_info(src, info);
  throw_if_unreadable(src);
  return st;
}

void throw_stream_error(const StreamDamage& damage, const StreamHeader& header) {
  throw StreamError(damage.status, describe_damage(damage, header));
}

}  // namespace famc::cli
