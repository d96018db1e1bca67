#include "mpeg/vrml_key_frame.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace famc::mpeg {
namespace {

// Tokens of VRML text: separated by white space, commas and brackets; '#' starts a comment.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  bool comment = false;
  for (char ch : text) {
    if (comment) {
      comment = ch != '\n' && ch != '\r';
      continue;
    }
    const bool sep = ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == ',' || ch == '[' || ch == ']' ||
                     ch == '{' || ch == '}' || ch == '#';
    if (ch == '#') comment = true;
    if (sep) {
      if (!cur.empty()) out.push_back(cur), cur.clear();
      if (ch == '[' || ch == ']') out.emplace_back(1, ch);
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool to_float(const std::string& t, float& f) {
  char* end = nullptr;
  errno = 0;
  f = std::strtof(t.c_str(), &end);
  return end != t.c_str() && *end == 0 && std::isfinite(f);
}

bool to_int(const std::string& t, long& v) {
  char* end = nullptr;
  v = std::strtol(t.c_str(), &end, 10);
  return end != t.c_str() && *end == 0;
}

}  // namespace

float KeyFrame::bbox_diagonal() const {
  if (xyz.empty()) return 0;
  float lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {xyz[0], xyz[1], xyz[2]};
  for (size_t i = 0; i < xyz.size(); ++i) {
    lo[i % 3] = std::fmin(lo[i % 3], xyz[i]);
    hi[i % 3] = std::fmax(hi[i % 3], xyz[i]);
  }
  double d = 0;
  for (int c = 0; c < 3; ++c) d += double(hi[c] - lo[c]) * double(hi[c] - lo[c]);
  return static_cast<float>(std::sqrt(d));
}

bool parse_vrml_key_frame(const std::string& text, const std::string& name, KeyFrame& out, std::string& error) {
  out = KeyFrame{};
  if (text.rfind("#VRML V2.0", 0) != 0) {
    error = name + ": not a VRML 2.0 file (no '#VRML V2.0' first line)";
    return false;
  }
  const std::vector<std::string> t = tokens(text);
  size_t i = 0;
  while (i < t.size() && t[i] != "Coordinate") ++i;
  while (i < t.size() && t[i] != "point") ++i;
  if (i + 1 >= t.size() || t[i + 1] != "[") {
    error = name + ": no IndexedFaceSet Coordinate points";
    return false;
  }
  for (i += 2; i < t.size() && t[i] != "]"; ++i) {
    float f;
    if (!to_float(t[i], f)) {
      error = name + ": Coordinate point '" + t[i] + "' is not a finite number";
      return false;
    }
    out.xyz.push_back(f);
  }
  if (out.xyz.empty() || out.xyz.size() % 3 != 0) {
    error = name + ": Coordinate points are not a non-empty list of x y z";
    return false;
  }
  while (i < t.size() && t[i] != "coordIndex") ++i;
  if (i + 1 >= t.size() || t[i + 1] != "[") {
    error = name + ": no coordIndex";
    return false;
  }
  std::vector<uint32_t> face;
  for (i += 2; i < t.size() && t[i] != "]"; ++i) {
    long v;
    if (!to_int(t[i], v) || v < -1 || v >= static_cast<long>(out.num_vertices())) {
      error = name + ": coordIndex '" + t[i] + "' is not -1 or a vertex index";
      return false;
    }
    if (v >= 0) {
      face.push_back(static_cast<uint32_t>(v));
      continue;
    }
    if (face.size() != 3) {
      error = name + ": a face of " + std::to_string(face.size()) + " vertices (the reference reads triangles only)";
      return false;
    }
    out.triangles.push_back({face[0], face[1], face[2]});
    face.clear();
  }
  if (!face.empty()) {
    error = name + ": the last face of coordIndex does not end with -1";
    return false;
  }
  return true;
}

bool read_vrml_key_frame(const std::string& path, KeyFrame& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  return parse_vrml_key_frame(s.str(), path, out, error);
}

}  // namespace famc::mpeg
