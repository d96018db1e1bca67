// The output files of `famc decode` made straight from the decoded grid positions (codec.h,
// DecodedFrames), byte for byte what io/mesh_io.h's writers make of decode_animation's float mesh
// (tests/codec/test_output_files.cpp checks it), without the float copy of every frame and without
// formatting every coordinate:
//   - a coordinate is a function of its axis and its grid value alone (grid_position_to_float), so each
//     axis's values are converted or printed once per distinct grid value (a table over the grid values
//     the frames use) and then copied;
//   - the triangle lines are the same in every OBJ/OFF frame and are printed once;
//   - frames are converted and written on several threads, each thread a contiguous run of frames.
// The checks of the io writers (a coordinate the format cannot hold) are made on each axis's smallest
// and largest grid value used (the mapping is monotonic); when one fails, the io writer itself runs on
// the float mesh and throws its own error.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "codec/codec.h"

namespace famc {

// Bytes of an output, allocated without being zero-filled first (the writers set every byte).
struct OutputBytes {
  std::unique_ptr<char[]> data;
  size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

// The bytes pc2_bytes (io/mesh_io.h) gives for the decoded animation: every frame, user vertex order,
// float32 coordinates. `threads`: 0 is every core.
OutputBytes pc2_file_bytes(const DecodedFrames& d, unsigned threads);

// The conformance suite's output.bin layout (output_bytes of codec.h): frames 0 .. F, coded vertex
// order, x y z as u16 little-endian. On a little-endian machine the buffer of `d` itself; otherwise
// converted into `scratch`. Valid while `d` (and `scratch`) are.
std::string_view raw_output_bytes(const DecodedFrames& d, std::vector<uint8_t>& scratch);

enum class TextFormat : uint8_t { obj, off };

// Writes 1.obj .. N.obj (or .off) into `dir` as write_obj_folder / write_off_folder (io/mesh_io.h) do
// for the decoded animation, each file atomically; `threads`: 0 is every core. On an error the files of
// other frames may have been written (as with the io writers, write into a staged folder); the error
// thrown is that of the first failing frame.
void write_text_frames(const DecodedFrames& d, TextFormat format, const std::string& dir, unsigned threads);

}  // namespace famc
