// Reading an animated mesh from a glTF 2.0 file (.gltf JSON or .glb binary) whose mesh is animated by
// morph targets or by a skin (skeletal animation), with tinygltf. read_animation (io/mesh_io.h) calls
// this for .gltf/.glb paths.
#pragma once

#include <functional>
#include <string>

#include "io/mesh.h"

namespace famc {

// True for a path whose extension is ".gltf" or ".glb" (case-insensitive).
bool is_gltf_path(const std::string& path);

// True when famc was built with tinygltf (Debian package libtinygltf-dev); otherwise
// read_gltf_animation throws InputError saying so.
bool gltf_input_supported();

// Reads the animation of the first mesh primitive animated by morph targets or by a skin:
//
// * The mesh: the first primitive (meshes in file order, primitives in mesh order) that has morph
//   targets, or that has JOINTS_0 and WEIGHTS_0 and whose mesh a node shows with a skin. It must be
//   a TRIANGLES primitive (strips, fans, lines and points are rejected); its POSITION attribute
//   (float VEC3) gives the base positions and its indices (unsigned byte, short or int; none:
//   consecutive triplets) the triangles. Each target's POSITION accessor (float VEC3, sparse
//   accessors allowed) gives per-vertex displacements; a target without POSITION displaces nothing.
//   Other attributes (normals, colours, texture coordinates), the material and the other primitives
//   are dropped, each kind with one line to `warn`.
// * Morph targets: the weights follow the first channel, over the animations in file order and their
//   channels in order, whose target path is "weights" and whose target node shows that mesh (for a
//   mesh without a skin it must exist; with a skin, without one the mesh's default weights hold).
//   Its sampler's input gives the keyframe times (float, strictly increasing), its output the
//   weights (float or normalized integers), one per target per keyframe (three per target per
//   keyframe for CUBICSPLINE: in-tangent, value, out-tangent). Without a skin, positions are in the
//   mesh's own coordinates: node transforms are not applied (said to `warn` when there is one).
// * Skin (glTF 2.0, 3.8): the skin of the first node showing the mesh with one; its joints, their
//   inverse bind matrices (MAT4; absent: identities), and per vertex the joints and weights of
//   JOINTS_n / WEIGHTS_n (n = 0, 1, ...: four influences each; joints unsigned byte or short, weights
//   float or normalized). The skeleton moves by the translation, rotation and scale channels of the
//   animations on the joints and their ancestors: of every such animation when no two of them drive
//   the same property of the same node (exporters often write one animation per joint), else of the
//   first one only (the others are other clips; said to `warn`). At each time every node's local
//   transform (its matrix, or its translation, rotation and scale with the animated ones replaced)
//   is composed from the root down, and a vertex is the linear blend sum over its influences of
//   weight * global(joint) * inverse_bind(joint) * position (after the morph targets); the
//   transform of the node showing the mesh is not applied, as glTF specifies.
// * The frames: with fps == 0, one frame at each keyframe time of the channels used (their union).
//   With fps > 0, frames at t_0 + k / fps for k = 0, 1, ... (t_0 the first keyframe time) while the
//   time does not pass the last keyframe (within 1e-9 s). A channel's value at time t follows its
//   sampler's interpolation: LINEAR (linear between the two keyframes around t; rotations by slerp
//   along the shorter arc), STEP (the keyframe at or before t) or CUBICSPLINE (the glTF Hermite spline,
//   tangents scaled by the keyframe interval; rotations normalised), clamped to its first and last
//   keyframes. Everything is evaluated in double precision from the float32 values in the file.
//
// Throws InputError naming the file when the file cannot be read or parsed, when it requires an
// extension (e.g. KHR_draco_mesh_compression, EXT_meshopt_compression), when no primitive has morph
// targets or a skin, when no animation drives that mesh's weights (without a skin) or its skeleton
// (with one), or on anything malformed in what is read (accessor types or bounds, an index that names
// no vertex or no joint, a weight count that does not match, times that do not increase, an unknown
// interpolation, a node with two parents or a cycle, an animated node with a matrix, a non-finite
// position); fps must be 0 or positive and finite (std::invalid_argument otherwise).
AnimatedMesh read_gltf_animation(const std::string& path, double fps = 0.0,
                                 const std::function<void(const std::string&)>& warn = {});

}  // namespace famc
