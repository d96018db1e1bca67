// famc's commands on the MPEG-4 AFX reference software's FAMC streams (cmodel/mpeg,
// docs/mpeg_reference.md): `famc info`, `famc trace` and `famc decode` hand a stream that starts with
// the AU start code 0x000001F0 to these.
#pragma once

#include <cstdint>
#include <string>

#include "io/mesh.h"

namespace famc::cli {

class JsonReport;

// True when `path` is a readable file that starts with the reference stream's AU start code.
bool is_mpeg_ref_file(const std::string& path);

// `famc info`: every AU's header and the bytes of its parts (byte layer only; with a key frame, the
// entropy layer is decoded too and reported: clusters, weighted vertices, residual parameters).
int run_mpeg_info(const std::string& stream, const std::string& key_frame, JsonReport& json);

// `famc trace`: every syntax element (and with `bins` every bin) with its bit position. Needs the
// key frame (its vertex count sizes the CABAC sections).
int run_mpeg_trace(const std::string& stream, const std::string& key_frame, const std::string& output, bool bins);

struct MpegDecodeOptions {
  std::string input, key_frame, output, format, reconstruction = "fixed";
  bool force = false;
};
// `famc decode STREAM --key-frame KEY.wrl -o OUT`: obj/off folders, pc2, or f32 (raw float32, the
// layout of the instrumented reference decoder's NAME_dec.f32).
int run_mpeg_decode(const MpegDecodeOptions& o, JsonReport& json);

// `famc encode INPUT -o OUT --format mpeg-ref [--key-frame KEY.wrl]`: the animation as a reference
// stream (mpeg/ref_writer.h; frame 0 is the key frame, written as VRML to `key_frame`, default OUT
// without its extension + "FF.wrl"), `frames_per_au` frames per AU, `coord_bits` as qCoord.
int run_mpeg_encode(const AnimatedMesh& mesh, const std::string& output, const std::string& key_frame,
                    uint32_t frames_per_au, int coord_bits, JsonReport& json);

}  // namespace famc::cli
