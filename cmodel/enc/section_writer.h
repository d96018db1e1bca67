// The writers of famc's sections (docs/bitstream.md): each takes the values of the syntax elements and
// returns the section's CABAC bytes. They make no coding decision, so the encoder and the conformance
// stress generator (which writes legal but extreme values directly) share them.
// Preconditions: the values satisfy the constraints of the specification (the decoder's checks).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/cabac_encoder.h"
#include "common/stream_format.h"
#include "enc/dct_array_encoder.h"
#include "io/mesh.h"

namespace famc {

struct ImeshSyntax {
  bool vertex_order_present = false;
  std::vector<uint32_t> coded_to_original;         // written when vertex_order_present
  std::vector<std::array<uint16_t, 3>> positions;  // coded order
  std::vector<Triangle> triangles;                 // coded indices
};

// The skinning model as the stream carries it.
struct SkinningSyntax {
  uint32_t num_clusters = 1;
  std::vector<uint32_t> cluster_of_vertex;        // coded order
  std::vector<std::array<int32_t, 3>> centres;    // per cluster, on the grid
  std::vector<std::vector<uint32_t>> neighbours;  // per cluster, increasing, at most 8
  std::vector<uint8_t> eta;                       // per vertex (0 where its cluster has no neighbours)
  std::vector<std::vector<uint32_t>> weights;     // per vertex with eta = 1: one per neighbour of its cluster
  // Non-empty: the partition is coded as these (symbol, run) pairs, which may repeat a symbol in
  // consecutive pairs (legal, never written by the encoder: the conformance suite's stress vectors);
  // empty: the canonical pairs of cluster_of_vertex. Used only when num_clusters > 1.
  std::vector<std::pair<uint32_t, uint32_t>> explicit_partition;
};

struct SegmentSyntax {
  uint32_t num_frames = 1;
  int log2_dct_length = 0;
  uint32_t step[3] = {1, 1, 1};  // D rows, b rows, residual rows
  LevelCoding coding[4];         // motion, x, y, z (coder2/coder3)
  uint8_t magnitude_planes[4] = {0, 0, 0, 0};  // coder1: bit planes of |level| - 1 per array
  std::vector<RowPlan> motion_rows;    // K * 12, row = param * K + cluster
  std::vector<RowPlan> axis_rows[3];   // V each, coded order
};

struct SectionBits {
  uint64_t motion_bits = 0, residual_bits = 0;  // inside a segment
  BinCounts bins;
};

std::vector<uint8_t> write_imesh_section(const StreamHeader& h, const ImeshSyntax& s, SectionBits& bits);
std::vector<uint8_t> write_skinning_section(const StreamHeader& h, const SkinningSyntax& s, SectionBits& bits);
// In the syntax of h.entropy_coder: coder2/coder3 (CABAC, sec. 5), coder1 (CABAC, sec. 4) or nary.
// For coder1 and nary, f is not quantised (h.f_shift does not apply) and there is no skip flag.
std::vector<uint8_t> write_segment_section(const StreamHeader& h, const SegmentSyntax& s, SectionBits& bits);

// The number of bit planes coder1 needs for the magnitudes of an array's residuals.
uint8_t magnitude_planes(const std::vector<RowPlan>& rows, uint32_t n);

// Appends a section: its 32-bit little-endian byte count, then the bytes.
void append_section(const std::vector<uint8_t>& payload, std::vector<uint8_t>& stream);

}  // namespace famc
