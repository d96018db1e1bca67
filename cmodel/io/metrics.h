// Distortion and rate measures for animated meshes.
#pragma once

#include <cstdint>

#include "io/mesh.h"

namespace famc {

// The distortion measures compare the positions of `original` and `decoded` over ALL the frames
// passed (the I mesh frames[0] included); to leave frames out, pass meshes without them. The
// connectivity is not compared. Both meshes must have the same frame count (>= 1), the same
// num_vertices (>= 1) and num_vertices positions in every frame; otherwise std::invalid_argument
// is thrown.

// The Karni-Gotsman error in percent: 100 * ||A - A'||_F / ||A - E(A)||_F, where A (3V x F) holds
// every original coordinate, A' the decoded ones, and E(A) replaces each coordinate by the mean of
// that axis over the vertices of the same frame (the per-frame centroid), so that a global motion
// of the whole mesh does not inflate the denominator. Returns 0 when the meshes are identical and
// +infinity when they differ but the original has no spread at all (every frame a single point).
double kg_error_percent(const AnimatedMesh& original, const AnimatedMesh& decoded);

// sqrt(mean of the squared coordinate differences) over the 3 * V * F coordinates.
double rmse(const AnimatedMesh& original, const AnimatedMesh& decoded);

// The largest absolute coordinate difference (per axis, not a Euclidean distance).
double max_abs_error(const AnimatedMesh& original, const AnimatedMesh& decoded);

// bits / (vertices * frames). The caller decides what is counted, and must say so when reporting:
// e.g. the whole bitstream or only the P-mesh part, over all frames or only the P frames.
// Throws std::invalid_argument if vertices or frames is 0.
double bits_per_vertex_per_frame(uint64_t bits, uint32_t vertices, uint32_t frames);

}  // namespace famc
