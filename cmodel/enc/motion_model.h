// The encoder's motion model of a stream: the segmentation into clusters with their affines and the
// quantised skinning weights, and what the skinning section carries of it (docs/bitstream.md,
// "Skinning section").
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "enc/section_writer.h"
#include "enc/segmentation.h"
#include "enc/skinning.h"

namespace famc {

struct MotionModel {
  Segmentation segmentation;
  std::vector<SkinnedVertex> skinning;  // per vertex, quantised to the stream's weight bits
};

// Skinning weights for `segmentation` (none for one cluster), quantised to weight_bits.
// Preconditions: as compute_skinning_weights; 1 <= weight_bits <= 12.
MotionModel fit_motion_model(const FrameSequence& frames, const std::vector<Triangle>& triangles,
                             Segmentation segmentation, int weight_bits);

// The model with its vertices in the order `order` (vertex c of the result is vertex order[c]), the
// clusters renumbered in order of first appearance (long runs for the partition coding).
// Precondition: order is a permutation of the model's vertices.
MotionModel permuted(const MotionModel& model, const std::vector<uint32_t>& order);

// The skinning section of a model whose vertices are in coded order, x0 their I-mesh positions:
// centres are the rounded means of the clusters' rest positions; a cluster's neighbour list is the
// (at most 8, then sorted) clusters most used by its eta = 1 vertices; the weights of unlisted
// clusters fall to the own cluster; a vertex whose listed weights sum to 0 or above 2^weight_bits
// gets eta = 0.
SkinningSyntax stream_skinning(const MotionModel& model, const std::vector<std::array<uint16_t, 3>>& x0,
                               int weight_bits);

}  // namespace famc
