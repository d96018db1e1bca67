// famc streams as files: writing one so that a failed run leaves nothing behind, recognising one,
// and decoding one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/codec.h"

namespace famc::cli {

// Writes `bytes` to `path` + ".tmp", then renames it to `path`: a reader never sees a partial stream,
// and on failure (IoError) neither file exists.
void write_stream_file(const std::string& path, const std::vector<uint8_t>& bytes);

// True when `path` is a readable file that starts with the famc magic number.
bool is_stream_file(const std::string& path);

// Decodes the stream in file `path` with the golden decoder, its segments on `threads` threads
// (decode_animation). Throws IoError when the file cannot be opened or read, StreamError when its
// contents do not decode.
DecodedAnimation decode_stream_file(const std::string& path, unsigned threads = 1);

// Walks the sections of the stream in file `path` (read_stream_info). Returns the decoder status;
// throws IoError when the file cannot be opened or read.
Status read_stream_file_info(const std::string& path, StreamInfo& info);

}  // namespace famc::cli
