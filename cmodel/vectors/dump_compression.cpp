#include "vectors/dump_compression.h"

#include <zstd.h>

#include <cctype>
#include <cstring>
#include <stdexcept>

namespace famc::vectors {

namespace {
// Level 9: the demo stream's hex dumps (22 MB) in 4.2 MB, 1.3 s on one core of the loaded test
// machine; level 19 gives 3.4 MB in 18 s.
constexpr int kLevel = 9;
}  // namespace

std::string compress_dump(const std::string& bytes) {
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  const size_t n = ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), kLevel);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::string decompress_dump(const std::string& compressed, const std::string& what) {
  const unsigned long long size = ZSTD_getFrameContentSize(compressed.data(), compressed.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN)
    throw std::runtime_error(what + " is not a Zstandard frame of known size (famc dump's compact form)");
  std::string out(static_cast<size_t>(size), '\0');
  const size_t n = ZSTD_decompress(out.data(), out.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(n) || n != size)
    throw std::runtime_error(what + ": " + (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "shorter than its header says"));
  return out;
}

bool is_compressed_name(const std::string& name) {
  const size_t k = std::strlen(kCompressedSuffix);
  if (name.size() < k) return false;
  for (size_t i = 0; i < k; ++i)
    if (std::tolower(static_cast<unsigned char>(name[name.size() - k + i])) != kCompressedSuffix[i]) return false;
  return true;
}

std::string without_compressed_suffix(const std::string& name) {
  return is_compressed_name(name) ? name.substr(0, name.size() - std::strlen(kCompressedSuffix)) : name;
}

}  // namespace famc::vectors
