// The famc software encoder: an animated mesh in, a famc stream (docs/bitstream.md) out, with the
// encoder's own reconstruction computed by the decoder's fixed-point code (closed loop).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "common/stream_format.h"
#include "io/mesh.h"

namespace famc {

struct EncoderConfig {
  // The entropy-coding configuration (paper sec. 7); all four decode to the same positions:
  // nary: the N-ary arithmetic coder baseline; coder1: the CABAC design of sec. 4; coder2: sec. 5,
  // delta-prediction parameters by the sum of absolute residuals (the original FAMC rule);
  // coder3: coder2's syntax with the parameters chosen by estimated bits (sec. 6).
  EntropyCoder coder = EntropyCoder::coder3;
  // The stream header's version: 1 (every tier decodes it) or 2 (docs/bitstream.md, "Version 2": the C
  // model only; the vertices are coded in the I mesh traversal's order, reorder_vertices and
  // order_by_rate do not apply).
  uint8_t bitstream_version = kBitstreamVersion;
  // Rate-distortion decisions (docs/bitstream.md, "Non-normative encoder"): one residual step for the
  // stream set by Q, the affine steps in proportion, RDOQ of the residuals (coder3), and (clusters = 0)
  // K chosen by J = D + lambda R. false: the fixed rules, steps from the largest coefficient per segment
  // (quant_bits, affine_bits), rounding, K by prediction error: the encoder of the conformance suite.
  bool rate_distortion = true;
  int quant_bits = 8;          // Q, 4..16: fixed rules, residual levels use Q bits (step = ceil(max |coefficient| /
                               // (2^Q - 1))); rate-distortion, the step is 2^(G + 3 - Q) Q8 grid units (rate_distortion.h)
  double quant_offset = 0.0;   // rate-distortion: added to Q (in -4..4): a continuous quality, coarser than Q 4 too
  bool rdoq = true;            // rate-distortion, coder3: residual coefficients by RDOQ (false: rounded)
  int affine_bits = 12;        // fixed rules: the same for the affine motion parameters, 4..16
  uint32_t clusters = 0;       // K, 1..64; 0: chosen by the encoder (segmentation.h, choose_cluster_count)
  uint32_t max_auto_clusters = 64;  // the largest K chosen by the encoder
  uint32_t segment_frames = 64;  // P frames per segment, 1..64
  int grid_bits = 16;          // G, 4..16
  int weight_bits = 8;         // Qw
  int f_shift = 2;             // b
  uint32_t max_p = 16;         // delta prediction search range, 0..32
  bool reorder_vertices = false;  // code vertices in breadth-first order over the mesh (carried in the stream)
  // Code the triangles sorted, each rotated to start at its smallest vertex (the same triangles with the
  // same winding, in another order, which the decoder outputs): smaller corner deltas in the I mesh.
  bool reorder_triangles = false;
  // Rate-distortion mode: reorder_vertices and max_p (the given value or 32) are chosen by coded size.
  bool order_by_rate = true;
  // Rate-distortion mode: segment_frames is chosen by coded size among S, S / 2 and S / 4 (down to 8)
  // and, for fewer P frames than S, the largest power of two below their count.
  bool segment_length_by_rate = true;
  uint32_t threads = 0;        // worker threads (segments, segmentation trials); 0: every hardware thread. The
                               // stream does not depend on it.
  // Called with the fraction done (0..1) and a stage name, for a progress display.
  std::function<void(double, const char*)> progress;
};

struct EncodeStats {
  uint64_t header_bytes = 0, imesh_bytes = 0, skinning_bytes = 0, segment_bytes = 0;
  uint64_t motion_bits = 0, residual_bits = 0;  // inside the segments
  uint32_t clusters = 0, eta_vertices = 0;
  bool reordered = false;  // the vertices are coded in breadth-first order
  uint32_t max_p = 0;      // the delta prediction search range used
  uint32_t segment_frames = 0;  // the P frames per segment used
  // Rate-distortion mode with K chosen: (K, estimated J = D + lambda R) of every count tried, in order.
  std::vector<std::pair<uint32_t, double>> cluster_trials;
  uint64_t regular_bins = 0, bypass_bins = 0;
};

struct EncodeResult {
  std::vector<uint8_t> stream;
  StreamHeader header;
  GridFrames reconstruction;  // what every conforming decoder outputs
  GridFrames input_on_grid;   // the input quantised to the grid
  EncodeStats stats;
};

// The triangles in a canonical order: each rotated to start at its smallest index (the winding
// kept), then sorted. Two lists hold the same triangles with the same windings exactly when their
// canonical forms are equal; with reorder_triangles the stream carries them in this order.
std::vector<Triangle> canonical_triangles(std::vector<Triangle> triangles);

// Throws std::invalid_argument for a configuration outside the profile or a mesh the stream cannot
// hold (no frames, more than 2^20 vertices, non-finite coordinates, coordinates of magnitude above
// FLT_MAX, which the float32 grid mapping of the header cannot hold), with a message saying which.
EncodeResult encode_animation(const AnimatedMesh& mesh, const EncoderConfig& config);

}  // namespace famc
