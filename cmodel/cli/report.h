// The parts of famc's reports that several commands print.
#pragma once

#include "codec/codec.h"
#include "io/mesh.h"

namespace famc::cli {

// Bytes per part of a stream: header, I mesh, skinning, segments (each section counted with its
// 4-byte byte count, so that the parts add up to the total), with their shares of the total.
void print_stream_parts(const StreamInfo& info);

// KG error, RMSE and max abs error of `test` against `reference`, one line starting with `label`.
void print_distortion(const char* label, const AnimatedMesh& reference, const AnimatedMesh& test);

}  // namespace famc::cli
