// Reconstruction of a decoded reference stream (ref_stream.h) into vertex positions.
//
// reference: the reference decoder's float arithmetic operation for operation (FAMCDecoder.cpp,
//   DCTEncoder.cpp, LiftCodec.cpp, MotionModel.cpp): dequantisation level / ((2^nbits - 1) / fMax) in double cast to
//   float, the orthonormal float DCT-II basis (cos in double with the reference's PI, cast to float),
//   inverse DCT as a float dot product, affine transforms from the control points by float division,
//   float skinning weights, global motion; in the lifting mode the inverse integer lifting and a double
//   dequantisation instead of the coordinates' DCT. Compiled without floating-point contraction, it matches the
//   reference decoder built with g++ on x86-64 (docs/mpeg_reference.md, "Reconstruction").
// fixed: the same reconstruction in integer arithmetic (Q-format fixed point, no float operations in
//   the loop), for a hardware decoder; its error against the reference mode is bounded as
//   docs/mpeg_reference.md states.
//
// Output: the F frames of every AU in stream order (the reference decoder's `NAME_dec` output: the key
// frame is not repeated), vertices in the key frame's order, x y z per vertex.
#pragma once

#include <vector>

#include "mpeg/ref_stream.h"
#include "mpeg/vrml_key_frame.h"

namespace famc::mpeg {

enum class RefReconstruction { reference, fixed };

// Preconditions: `stream` was decoded by decode_ref_stream for key.num_vertices() vertices without error.
void reconstruct_ref_stream(const RefStream& stream, const KeyFrame& key, RefReconstruction mode,
                            std::vector<float>& xyz);

// The traversal of the key frame's vertices in which the coordinate residual rows are coded
// (IndexedFaceSet::ComputeVerticesTraversal): breadth first inside each cluster, over the directed
// edges v0->v1, v1->v2, v2->v0 of the triangles in order, starting from each unvisited vertex in
// index order.
// DCTEncoder's basis of length L: base[n * L + k] = (float)(sqrt(c_n / L) cos(PI (2k + 1) n / (2L))),
// c_0 = 1, c_n = 2, computed in double with the reference's PI (3.141592653589).
std::vector<float> ref_dct_basis(uint32_t L);

std::vector<uint32_t> vertex_traversal(const KeyFrame& key, const std::vector<uint32_t>& partition);

}  // namespace famc::mpeg
