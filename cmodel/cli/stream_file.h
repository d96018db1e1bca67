// famc streams as files: writing one so that a failed run leaves nothing behind, recognising one,
// and decoding one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/codec.h"

namespace famc::cli {

// Writes `bytes` to `path` atomically, or to standard output for "-" (outputs.h, write_output_file):
// a reader never sees a partial stream, and on failure (IoError) the old file is unchanged.
void write_stream_file(const std::string& path, const std::vector<uint8_t>& bytes);

// True when `path` is a readable file that starts with the famc magic number.
bool is_stream_file(const std::string& path);

// Decodes the stream in file `path` with the golden decoder, its segments on `threads` threads
// (decode_animation: on a stream error, `out` keeps the frames decoded before it and out.damage says
// where, for any thread count). Throws IoError when the file cannot be opened or read.
Status decode_stream_file(const std::string& path, DecodedAnimation& out, unsigned threads = 1);
// The same into the decoder's frames (decode_frames), for writing them out without a float copy.
Status decode_stream_file(const std::string& path, DecodedFrames& out, unsigned threads);

// The same for a stream that must decode whole: throws StreamError, naming where it failed, otherwise.
DecodedAnimation decode_whole_stream_file(const std::string& path);

// Walks the sections of the stream in file `path` (read_stream_info). Returns the decoder status;
// throws IoError when the file cannot be opened or read.
Status read_stream_file_info(const std::string& path, StreamInfo& info);

// The StreamError of a damaged stream, its message naming the section and byte offsets.
[[noreturn]] void throw_stream_error(const StreamDamage& damage, const StreamHeader& header);

}  // namespace famc::cli
