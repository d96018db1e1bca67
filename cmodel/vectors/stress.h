// The stress generator of the conformance suite: fills the syntax of every section directly (the
// structures of enc/section_writer.h) with legal but extreme values that the encoder rarely or never
// produces, from a recorded seed, and writes the stream with the encoder's section writers.
//
// Deterministic on every machine: its own pseudo-random generator (splitmix64) and integer
// arithmetic only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/stream_format.h"

namespace famc::vectors {

class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed) {}
  uint64_t next();
  uint32_t below(uint32_t n);                   // 0 .. n - 1 (n >= 1)
  int64_t range(int64_t lo, int64_t hi);        // lo .. hi inclusive
  bool chance(uint32_t percent) { return below(100) < percent; }

 private:
  uint64_t s_;
};

struct StressSpec {
  std::string name;
  std::string description;
  uint64_t seed = 1;
  // stream header
  uint8_t entropy_coder = 2;
  int grid_bits = 16, weight_bits = 8, f_shift = 2;
  uint32_t segment_frames = 8, vertices = 8, triangles = 8, p_frames = 8;
  bool random_float_bits = false;  // bbox and grid step: arbitrary bit patterns (not checked)
  // I mesh
  bool vertex_order = false;
  enum class Positions { random, extremes, small } positions = Positions::random;
  // skinning
  uint32_t clusters = 1;
  enum class Neighbours { none, random, max } neighbours = Neighbours::random;
  enum class Eta { random, all, none, alternate } eta = Eta::random;
  enum class Weights { random, extreme } weights = Weights::random;
  std::vector<uint32_t> partition_runs;  // run lengths (cycled); empty: random runs
  // segments
  enum class DctLength { smallest, random, max } dct_length = DctLength::smallest;
  enum class Steps { random, one, max, big_levels } steps = Steps::random;
  // Rows: the mix of row kinds; motion rows scaled separately so that reconstructions can stay in the grid.
  enum class Rows { mixed, empty, max_level, max_accumulator, escapes, last_only, small, last_sweep } rows = Rows::mixed,
                                                                                        motion_rows = Rows::mixed;
  // Non-canonical but legal forms the encoder's writers never produce: rows whose p and f equal the
  // skip candidate coded with skip_flag = 0, and partition runs split into consecutive pairs with the
  // same symbol.
  bool noncanonical = false;
  int coding_offset = 0;  // level coding i of the vector: k = (coding_offset + i) % 8 + 1, two contexts by parity
  bool random_coding = false;
};

struct StressVector {
  std::vector<uint8_t> stream;
  StreamHeader header;
  // The quantised levels of every row after inverse delta prediction, in decoding order: what the
  // golden decoder must reproduce (the generator's own bookkeeping, checked against the decoder).
  std::vector<std::vector<int32_t>> row_levels;
  std::vector<std::string> features;  // what this vector exercises (manifest)
};

StressVector generate_stress_vector(const StressSpec& spec);

// The stress part of the suite.
std::vector<StressSpec> stress_suite();

}  // namespace famc::vectors
