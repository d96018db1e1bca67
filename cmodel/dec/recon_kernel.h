// The reconstruction kernels of a segment (dav1d's `_c` and optimised pattern): the inverse DCT of one
// residual row and the skinned reconstruction of one vertex over the segment's frames.
//
//   _c     the reference: common/idct.h's inverse_dct and, per frame, skinned_predict_q24 and
//          reconstruct_coordinate of common/skinning_prediction.h. The golden decoder's own code:
//          reconstruct_vertex_c is what dec/segment_decoder.cpp runs (with its trace) on every decode
//          that is observed, and on every decode when the reference kernels are selected.
//   _fast  the same integers, restructured for the vector units (dec/recon_kernel_fast.cpp, built
//          outside the fixed-point-only flags of famc_dec; still integer arithmetic only): the inverse
//          DCT as N/2-wide products over the even and odd halves of the basis (no recursion, no
//          history); the reconstruction with each cluster's motion laid out frame after frame
//          (ClusterTracks, filled once per segment), so that the loop over a vertex's frames is
//          contiguous and vectorises, and with the weights folded into x0 once per vertex.
//
// The plain decode (no observer) of dec/segment_decoder.cpp runs the kernels selected here; the
// default is the fast ones, FAMC_KERNELS=c in the environment (read once) or select_recon_kernels
// chooses the reference. tests/codec/test_recon_kernels.cpp checks every variant this machine runs
// against _c: seeded random inputs at the profile's bounds, and every vector and frozen stream decoded
// with both selections, field by field.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/idct.h"
#include "common/profile.h"
#include "common/skinning_prediction.h"

namespace famc {

// A segment's cluster motions, cluster-major for the fast kernel: a[(k * 9 + i) * 64 + t] is entry i of
// cluster k's A at frame t (|A| <= 2^26 + 2^24 fits 32 bits), t[(k * 3 + i) * 64 + t] its translation.
// Frames past the segment's are left as they were (never read).
struct ClusterTracks {
  static constexpr uint32_t kFrames = profile::kMaxDctLength;
  std::vector<int32_t> a;
  std::vector<int64_t> t;
};

// One vertex over a segment's n frames.
struct VertexRecon {
  const int32_t* x0;              // its I-mesh position (3 grid values)
  const VertexSkin* skin;         // its clusters and weights (all < num_clusters)
  const ClusterAffine* affine;    // affine[t * num_clusters + k]: the reference kernel's layout
  const ClusterTracks* tracks;    // the same motions, prepared by ReconKernels::prepare (fast kernel)
  uint32_t num_clusters;
  uint32_t num_frames;            // n, 1..64
  int weight_bits;                // 1..12
  int grid_bits;                  // 1..16
  const int64_t (*residual)[profile::kMaxDctLength];  // residual[axis][t], Q8, |r| <= 2^25
  std::array<uint16_t, 3>* out;   // out[t * stride]: the vertex's position at frame t
  size_t stride;
};

struct ReconKernels {
  const char* name;
  // y[n] = clip((sum_k X[k] T(k, n) + 2^13) >> 14, +-limit), n < num_outputs (common/idct.h).
  // Preconditions: |X| within the profile (dequantise_row accepted it), 1 <= num_outputs <= 2^log2n.
  void (*inverse_dct)(const IdctBasis& basis, const int32_t* coeffs, uint32_t num_outputs, int64_t limit,
                      int64_t* out);
  // Lays out the segment's motions affine[t * K + k], t < n, for reconstruct_vertex (the reference
  // kernel reads `affine` and leaves `tracks` alone). Allocates only when K grows.
  void (*prepare)(const ClusterAffine* affine, uint32_t num_clusters, uint32_t num_frames, ClusterTracks& tracks);
  // The vertex's reconstructed grid positions at its n frames.
  void (*reconstruct_vertex)(const VertexRecon& r);
};

// The reconstruction of one vertex, frame by frame, as the specification writes it; `on_frame(t, p,
// pos)` is told each frame's prediction p[3] (Q24) and position (the golden decoder's trace).
template <class OnFrame>
void reconstruct_vertex_c(const VertexRecon& r, OnFrame&& on_frame) {
  for (uint32_t t = 0; t < r.num_frames; ++t) {
    int64_t p[3];
    skinned_predict_q24(r.x0, *r.skin, &r.affine[size_t{t} * r.num_clusters], r.weight_bits, p);
    std::array<uint16_t, 3>& pos = r.out[size_t{t} * r.stride];
    for (int a = 0; a < 3; ++a)
      pos[a] = static_cast<uint16_t>(reconstruct_coordinate(p[a], r.residual[a][t], r.grid_bits));
    on_frame(t, p, pos);
  }
}

// The reference kernels.
const ReconKernels& recon_kernels_c();
// The fast kernels for each instruction set this machine runs, best last (at least the baseline one).
std::vector<const ReconKernels*> recon_kernels_fast_variants();

enum class ReconKernelChoice : uint8_t { c, fast };
// Process-wide; safe to call while other threads decode (a decode in flight may use either).
void select_recon_kernels(ReconKernelChoice choice);
// What the plain decode runs: nullptr when the reference is selected (the golden decoder's own code
// path, unchanged), else the best fast variant.
const ReconKernels* selected_fast_recon_kernels();

}  // namespace famc
