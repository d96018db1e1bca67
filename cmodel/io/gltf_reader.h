// Reading an animated mesh from a glTF 2.0 file (.gltf JSON or .glb binary) whose mesh is animated by
// morph targets, with tinygltf. read_animation (io/mesh_io.h) calls this for .gltf/.glb paths.
#pragma once

#include <string>

#include "io/mesh.h"

namespace famc {

// True for a path whose extension is ".gltf" or ".glb" (case-insensitive).
bool is_gltf_path(const std::string& path);

// True when famc was built with tinygltf (Debian package libtinygltf-dev); otherwise
// read_gltf_animation throws InputError saying so.
bool gltf_input_supported();

// Reads the animation of the first mesh primitive that has morph targets:
//
// * The mesh: the first primitive (meshes in file order, primitives in mesh order) with at least one
//   morph target. It must be a TRIANGLES primitive (strips, fans, lines and points are rejected); its
//   POSITION attribute (float VEC3) gives the base positions and its indices (unsigned byte, short
//   or int; none: consecutive triplets) the triangles. Each target's POSITION accessor (float VEC3,
//   sparse accessors allowed) gives per-vertex displacements; a target without POSITION displaces
//   nothing. Positions are in the mesh's own coordinate system: node transforms (and skins) are not
//   applied. Other attributes (normals, colours, texture coordinates) are ignored.
// * The animation: the first channel, over the animations in file order and their channels in order,
//   whose target path is "weights" and whose target node instances that mesh. Its sampler's input
//   gives the keyframe times (float, strictly increasing), its output the weights (float or
//   normalized integers), one per target per keyframe (three per target per keyframe for
//   CUBICSPLINE: in-tangent, value, out-tangent).
// * The frames: with fps == 0, one frame at each keyframe time (frame k = keyframe k). With fps > 0,
//   frames at t_0 + k / fps for k = 0, 1, ... while the time does not pass the last keyframe (within
//   1e-9 s). The weights at time t follow the sampler's interpolation: LINEAR (linear between the two
//   keyframes around t), STEP (the keyframe at or before t) or CUBICSPLINE (the glTF Hermite spline,
//   tangents scaled by the keyframe interval). Frame = base + sum_i w_i(t) * target_i, evaluated in
//   double precision from the float32 values in the file.
//
// Throws InputError naming the file when the file cannot be read or parsed, when it requires an
// extension (e.g. KHR_draco_mesh_compression, EXT_meshopt_compression), when no primitive has morph
// targets, when no animation drives that mesh's weights, or on anything malformed in what is read
// (accessor types or bounds, an index that names no vertex, a weight count that does not match,
// times that do not increase, an unknown interpolation, a non-finite position); fps must be 0 or
// positive and finite (std::invalid_argument otherwise).
AnimatedMesh read_gltf_animation(const std::string& path, double fps = 0.0);

}  // namespace famc
