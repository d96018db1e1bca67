// Real content for the encoder vectors: small cuts of real animated meshes (a range of frames and a
// connected sub-mesh), kept in vectors/sources/ as an OBJ (connectivity and frame 0) plus a PC2 point
// cache (every frame, float32), and the encoder settings the suite codes them with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "enc/encoder.h"
#include "io/mesh.h"

namespace famc::vectors {

struct SourceCut {
  std::string name;           // vectors/sources/<name>.obj and .pc2
  std::string sequence;       // where it comes from (SOURCE text)
  std::string frame_pattern;  // frame file under the data folder, printf pattern of the frame number
  uint32_t first_frame = 1;   // number of the first frame file
  uint32_t num_frames = 1;
  uint32_t seed_vertex = 0;   // the sub-mesh: the first num_vertices vertices reached breadth-first from it
  uint32_t num_vertices = 1;
};

std::vector<SourceCut> source_cuts();

// Cuts `cut` out of the frame files under `data_dir`. Throws InputError / std::runtime_error.
AnimatedMesh cut_source(const std::string& data_dir, const SourceCut& cut);
// <dir>/<name>.obj and <dir>/<name>.pc2; read back with read_source.
void write_source(const AnimatedMesh& mesh, const std::string& dir, const std::string& name);
AnimatedMesh read_source(const std::string& dir, const std::string& name);

struct EncoderSpec {
  std::string name;
  std::string source;  // a SourceCut name
  uint32_t frames;     // frames of the source used (I mesh + frames - 1 P frames)
  EncoderConfig config;
  std::string description;
};

std::vector<EncoderSpec> encoder_suite();

// The settings as a short text for the manifest ("quant_bits=8 affine_bits=12 ...").
std::string describe_config(const EncoderConfig& c);

}  // namespace famc::vectors
