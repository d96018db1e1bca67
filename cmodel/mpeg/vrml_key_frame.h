// The key frame of a reference stream: the VRML 2.0 IndexedFaceSet the reference encoder saves as
// NAME FF.wrl (IndexedFaceSet::SaveIFSVRML2) and its decoder reads back (LoadIFSVRML2): the points of
// the Coordinate node and the triangles of coordIndex.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace famc::mpeg {

struct KeyFrame {
  std::vector<float> xyz;                          // 3 per vertex, as strtof reads the text (= sscanf %f)
  std::vector<std::array<uint32_t, 3>> triangles;  // coordIndex, every face a triangle
  uint32_t num_vertices() const { return static_cast<uint32_t>(xyz.size() / 3); }
  float bbox_diagonal() const;
};

// Reads `path`. Returns false with `error` set (naming the file) when it cannot be read, has no
// Coordinate points, or has a face that is not a triangle of existing vertices.
bool read_vrml_key_frame(const std::string& path, KeyFrame& out, std::string& error);
// The same on text in memory (`name` for messages).
bool parse_vrml_key_frame(const std::string& text, const std::string& name, KeyFrame& out, std::string& error);

}  // namespace famc::mpeg
