// The parts of famc's reports that several commands print, as text (console.h) and as --json fields.
#pragma once

#include "codec/codec.h"
#include "io/mesh.h"
#include "json_report.h"

namespace famc::cli {

// Bytes per part of a stream: header, I mesh, skinning, segments (each section counted with its
// 4-byte byte count, so that the parts add up to the total), with their shares of the total.
void print_stream_parts(const StreamInfo& info);
// {"header_bytes", "imesh_bytes", "skinning_bytes", "segments_bytes", "total_bytes"}, the same counts.
Json stream_parts_json(const StreamInfo& info);

struct Distortion {
  double kg_error_percent, rmse, max_abs_error;
};
// The distortion of `test` against `reference` (io/metrics.h); same shapes required.
Distortion measure_distortion(const AnimatedMesh& reference, const AnimatedMesh& test);
// One line starting with `label`: KG error, RMSE and max abs error.
void print_distortion(const char* label, const Distortion& d);
Json distortion_json(const Distortion& d);

// Where a stream is damaged (codec.h, StreamDamage): null when it is whole, else {"part" ("header",
// "imesh", "skinning", "segment" or "trailer"), "segment" (segments only), "offset", "stop_offset",
// "status", "message", "description"}.
Json damage_json(const StreamDamage& d, const StreamHeader& h);

}  // namespace famc::cli
