// A writer of reference FAMC streams (the MPEG-4 AFX reference software's syntax, docs/mpeg_reference.md)
// in the DCT mode, for conformance material: famc's reader (ref_stream.h) and the reference decoder
// read what it writes. It is a plain encoder, not a good one: one cluster (K = 1), constant control
// points (the skinned prediction is the centred key frame), no coded weights, one SNR band; the
// global motion is the barycentre trajectory, and the coordinate residuals carry the rest.
#pragma once

#include <cstdint>
#include <vector>

#include "mpeg/vrml_key_frame.h"

namespace famc::mpeg {

struct RefWriterOptions {
  uint32_t frames_per_au = 20;  // frames coded per AU (each AU predicts from the key frame)
  uint8_t coord_bits = 12;      // qCoord: quantisation bits of the coordinate residuals (1..30)
  uint8_t motion_bits = 16;     // quantisation bits of the global motion and the control points
};

// Writes the AUs coding `frames` (each 3 * key.num_vertices() floats, x y z per vertex) from the key
// frame `key`. Preconditions: frames non-empty, every frame of the key frame's size, option bits in
// range.
std::vector<uint8_t> write_ref_stream(const KeyFrame& key, const std::vector<std::vector<float>>& frames,
                                      const RefWriterOptions& options);

// The key frame as the reference decoder reads it (NAME FF.wrl): VRML 2.0, points printed so that they
// read back as the same floats.
std::string vrml_key_frame_text(const KeyFrame& key);

}  // namespace famc::mpeg
