// The compact form of the dump files (docs/conformance.md, "Compact dumps"): a dump file X written by
// `famc dump` as X.zst, its bytes in one Zstandard frame (RFC 8878), so that `zstd -d X.zst` gives X
// byte for byte; `famc verify` reads either form (and any dump file so compressed).
#pragma once

#include <string>

namespace famc::vectors {

// The suffix of a compressed dump file.
inline constexpr const char* kCompressedSuffix = ".zst";

// X's compressed form (one frame at compression level 9, the content size in its header).
std::string compress_dump(const std::string& bytes);
// The bytes of a compressed form; throws std::runtime_error naming `what` when it is not one frame of
// a known size.
std::string decompress_dump(const std::string& compressed, const std::string& what);
// Whether a file name ends with the suffix (case-insensitive), and the name without it.
bool is_compressed_name(const std::string& name);
std::string without_compressed_suffix(const std::string& name);

}  // namespace famc::vectors
