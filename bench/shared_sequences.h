// The shared sequences for the benchmarks (bench/README.md, "Data"): chicken (3030 vertices, 400
// frames) and dance (7061 vertices, 201 frames). Their folders come from compile definitions
// (bench/CMakeLists.txt unpacks them at configure time) and can be overridden on the command line with
// --chicken=DIR and --dance=DIR. Each is read once and encoded once per Q (K = 16 clusters, the other
// EncoderConfig fields at their defaults), outside any timing, and cached.
#pragma once

#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "enc/encoder.h"
#include "io/mesh_io.h"

#ifndef FAMC_BENCH_CHICKEN_DIR
#define FAMC_BENCH_CHICKEN_DIR ""
#endif
#ifndef FAMC_BENCH_DANCE_DIR
#define FAMC_BENCH_DANCE_DIR ""
#endif

namespace famc::bench {

constexpr uint32_t kClusters = 16;

inline std::map<std::string, std::string>& sequence_folders() {
  static std::map<std::string, std::string> f = {{"chicken", FAMC_BENCH_CHICKEN_DIR}, {"dance", FAMC_BENCH_DANCE_DIR}};
  return f;
}

// Takes --NAME=DIR out of the arguments (the rest is for Google Benchmark).
inline std::vector<char*> take_sequence_flags(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    bool ours = false;
    for (auto& [name, dir] : sequence_folders()) {
      const std::string flag = "--" + name + "=";
      if (i > 0 && std::strncmp(argv[i], flag.c_str(), flag.size()) == 0) {
        dir = argv[i] + flag.size();
        ours = true;
      }
    }
    if (!ours) rest.push_back(argv[i]);
  }
  return rest;
}

// The mesh of a sequence, read once (nullptr when its folder is absent; `why` says so).
inline const AnimatedMesh* sequence_mesh(const std::string& seq, std::string& why) {
  static std::map<std::string, std::unique_ptr<AnimatedMesh>> cache;
  static std::map<std::string, std::string> reasons;
  auto it = cache.find(seq);
  if (it != cache.end()) {
    if (!it->second) why = reasons[seq];
    return it->second.get();
  }
  const std::string& dir = sequence_folders()[seq];
  std::unique_ptr<AnimatedMesh> m;
  std::error_code ec;
  if (!dir.empty() && std::filesystem::is_directory(dir, ec)) {
    try {
      m = std::make_unique<AnimatedMesh>(read_animation(dir));
    } catch (const std::exception& e) {
      why = std::string("cannot read '") + dir + "': " + e.what();
    }
  } else {
    why = "data for '" + seq + "' absent (folder '" + dir + "')";
  }
  if (!m) reasons[seq] = why;
  return (cache[seq] = std::move(m)).get();
}

inline EncoderConfig sequence_config(int q) {
  EncoderConfig c;
  c.quant_bits = q;
  c.clusters = kClusters;
  return c;
}

struct EncodedSequence {
  std::vector<uint8_t> stream;
  EncodeStats stats;
  uint32_t vertices = 0, frames = 0;  // frames including the I mesh
};

// The stream of (seq, q), encoded once and cached (the reconstruction is dropped).
inline const EncodedSequence* encoded_sequence(const std::string& seq, int q, std::string& why) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<EncodedSequence>> cache;
  const auto key = std::make_pair(seq, q);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second.get();
  const AnimatedMesh* m = sequence_mesh(seq, why);
  if (!m) return nullptr;
  auto e = std::make_unique<EncodedSequence>();
  EncodeResult r = encode_animation(*m, sequence_config(q));
  e->stream = std::move(r.stream);
  e->stats = r.stats;
  e->vertices = m->num_vertices;
  e->frames = static_cast<uint32_t>(m->frames.size());
  return (cache[key] = std::move(e)).get();
}

}  // namespace famc::bench
