// Reading and writing animated meshes: a folder of OBJ or OFF frames, or a base OBJ/OFF mesh plus a
// PC2 point cache.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

#include "io/mesh.h"

namespace famc {

// A problem with the contents of an input file (or folder): the message has the form
// "path:line: what", or "path: what" when no single line is at fault (line() == 0).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& path, std::size_t line, const std::string& what);

  const std::string& path() const { return path_; }
  std::size_t line() const { return line_; }  // 1-based; 0 when the error is not tied to a line

 private:
  std::string path_;
  std::size_t line_;
};

// Reads an animated mesh with constant connectivity.
//
// * path is a folder, pc2_path empty: every "*.obj" file or every "*.off" file in the folder (the
//   extension is matched case-insensitively; other files and subfolders are ignored) is one frame.
//   The frames are ordered by the number in the file name (the last run of decimal digits in the
//   name without its extension), numerically: 1.obj, 2.obj, ..., 10.obj, and frame_007.obj is
//   number 7. The first frame provides the triangle list; every later frame must have the same
//   vertex count and exactly the same face list.
// * path is an OBJ/OFF file, pc2_path names a PC2 point cache: the PC2 samples are ALL the frames
//   (sample 0 is the I mesh); the OBJ/OFF file only provides the connectivity, its vertex
//   positions are not used, and its vertex count must equal the point count of the cache.
// * path is an OBJ/OFF file, pc2_path empty: a one-frame animation.
// * path is an OBJ file holding several objects ("o" lines), pc2_path empty, objects_as_frames:
//   each object is one frame, in file order; every object must have the same vertex count and the
//   same faces (relative to its first vertex) as the first, and its faces must name only its own
//   vertices. Vertices and faces before the first "o" line form an object of their own.
// * path is a glTF 2.0 file (".gltf" or ".glb", case-insensitive), pc2_path empty: the first mesh
//   primitive animated by morph targets or by a skin, sampled at the keyframe times (fps == 0) or at
//   fps frames per second (io/gltf_reader.h says exactly how). fps must be 0 for every other kind of
//   input, and objects_as_frames false for every input but one OBJ file.
//
// OBJ: "v x y z" (an optional per-vertex colour "v x y z r g b" is dropped) and "f" lines are read;
// "f" entries may be "i", "i/t", "i//n" or "i/t/n"; a negative i counts back from the last vertex
// read so far (-1 is the latest), positive indices are 1-based and must name a vertex defined
// earlier in the file. "o" lines start objects, which are merged into one mesh (or read as frames,
// above). All other lines ("vn", "vt", "g", "s", "usemtl", "mtllib", "l", "p", ...) are ignored, as
// is everything from a '#' to the end of a line. Line continuations ('\') are not supported.
//
// What is dropped or changed is told to options.warn, one line per kind (with the counts, summed
// over the frame files of a folder): normals (vn), texture coordinates (vt), material lines
// (mtllib, usemtl), vertex and face colours, polylines (l) and points (p), several objects merged,
// faces with more than 3 corners split into triangles; for glTF what gltf_reader.h lists.
// OFF: the "OFF" keyword, the counts "V F E", V lines "x y z", F lines "n i0 .. i(n-1)" with
// 0-based indices; anything after the n indices of a face (the optional face colour) is ignored.
// Faces with more than three vertices are fan-triangulated: (i0 i1 i2), (i0 i2 i3), ...
// Faces with fewer than three vertices are an error. A face may repeat a vertex (see mesh.h).
//
// PC2: 12-byte signature "POINTCACHE2\0", int32 version (must be 1), int32 numPoints,
// float32 startFrame, float32 sampleRate (both ignored), int32 numSamples (>= 1), then
// numSamples * numPoints * 3 float32 values, all little-endian; the file must end there.
//
// Throws InputError naming the file (and line, for text files) on: a missing file or folder, a
// folder without OBJ/OFF files, a folder that mixes the two, a frame name without a number, two
// frames with the same number, a malformed "v"/"f"/OFF line, a NaN or infinite coordinate, a face
// index that names no vertex, a mesh without vertices, a vertex count or face list that differs
// from the first frame, a bad or truncated PC2 file, pc2_path given together with a folder, or
// objects that cannot be frames (different vertex counts or faces, a face across objects).
// Never returns an empty or inconsistent mesh.
struct ReadOptions {
  double fps = 0.0;                // glTF: 0 samples at the keyframe times, else frames per second
  bool objects_as_frames = false;  // one OBJ file of several objects: one frame per object
  // Told one line for each kind of thing the reader dropped or changed (above).
  std::function<void(const std::string&)> warn;
  // Told one line saying what it did on request (objects_as_frames).
  std::function<void(const std::string&)> note;
};
AnimatedMesh read_animation(const std::string& path, const std::string& pc2_path = "", const ReadOptions& options = {});

// True when `name` ends with `suffix`, ignoring case: a file's kind by its extension (".obj", ".pc2").
bool ends_with_ignoring_case(const std::string& name, const std::string& suffix);

// The writers create the output folder if needed and replace existing files of the same name, each
// file atomically (io/file_output.h: a failed write leaves the old file); other files in the folder
// are left alone, so write into an empty folder (a StagedFolder, to replace an old output only once
// the new one is complete) when the result is to be read back with read_animation. They throw
// std::invalid_argument for a mesh that is not well-formed (see mesh.h) or that has a coordinate the reader would reject (NaN, infinite, or
// above 1e308 in magnitude for the text formats, above FLT_MAX for PC2), and std::runtime_error
// naming the file when it cannot be written.

// Writes 1.obj .. N.obj, one per frame: "v" lines with coordinates printed as "%.9g", then "f"
// lines with 1-based indices. Nine significant digits are what float32 needs: a coordinate read
// back rounds to the same float32 value as the one written, and it is within 5e-9 (relative) of
// the double written, but in general not bit-identical to it.
void write_obj_folder(const AnimatedMesh& mesh, const std::string& dir);

// Writes 1.off .. N.off, one per frame, with the same number format as write_obj_folder.
void write_off_folder(const AnimatedMesh& mesh, const std::string& dir);

// Writes every frame as one PC2 sample (startFrame 0, sampleRate 1), coordinates rounded to
// float32. The connectivity is not stored: write it separately (e.g. one frame with
// write_obj_folder). Also throws std::invalid_argument when a count overflows int32.
void write_pc2(const AnimatedMesh& mesh, const std::string& path);
// The bytes write_pc2 writes (for an output that is not a file, e.g. standard output).
std::string pc2_bytes(const AnimatedMesh& mesh);

}  // namespace famc
