// Test helpers for the codec: decode a stream with the golden decoder into user vertex order, and
// compare two grid animations field by field.
#pragma once

#include <sstream>
#include <string>

#include "dec/decoder.h"
#include "enc/encoder.h"

namespace famc::test {

class GridCollector final : public DecoderSink {
 public:
  void on_header(const StreamHeader& h) override { header = h; }
  void on_imesh(const ImeshOutput& im) override {
    order = im.coded_to_original;
    frames.assign(header.num_p_frames + 1, std::vector<std::array<uint16_t, 3>>(header.num_vertices));
    coded = frames;
    for (size_t c = 0; c < order.size(); ++c) frames[0][order[c]] = coded[0][c] = im.positions[c];
    triangles.resize(im.triangles.size());
    for (size_t t = 0; t < im.triangles.size(); ++t)
      for (int j = 0; j < 3; ++j) triangles[t][j] = order[im.triangles[t][j]];
  }
  void on_segment(const SegmentOutput& s) override {
    const size_t V = header.num_vertices;
    for (uint32_t t = 0; t < s.num_frames; ++t)
      for (size_t c = 0; c < V; ++c)
        frames[s.first_frame + t][order[c]] = coded[s.first_frame + t][c] = s.positions[t * V + c];
    ++segments;
  }
  StreamHeader header;
  std::vector<uint32_t> order;
  GridFrames frames;  // user vertex order
  GridFrames coded;   // coded vertex order, as the decoder emits it
  std::vector<std::array<uint32_t, 3>> triangles;
  uint32_t segments = 0;
};

inline Status decode_grid(const std::vector<uint8_t>& stream, GridCollector& out) {
  MemoryByteSource src(stream.data(), stream.size());
  return decode_stream(src, out);
}

// The decoded output as bytes: frame-major, then coded vertex, then x y z, each 16-bit little-endian.
inline std::vector<uint8_t> output_bytes(const GridFrames& coded) {
  std::vector<uint8_t> out;
  for (const auto& f : coded)
    for (const auto& p : f)
      for (uint16_t x : p) out.push_back(static_cast<uint8_t>(x)), out.push_back(static_cast<uint8_t>(x >> 8));
  return out;
}

// Empty when equal, else the first difference: frame, vertex, axis, both values.
inline std::string first_difference(const GridFrames& want, const GridFrames& got) {
  std::ostringstream o;
  if (want.size() != got.size()) {
    o << "frame count " << got.size() << " vs " << want.size();
    return o.str();
  }
  for (size_t f = 0; f < want.size(); ++f) {
    if (want[f].size() != got[f].size()) {
      o << "frame " << f << ": vertex count " << got[f].size() << " vs " << want[f].size();
      return o.str();
    }
    for (size_t v = 0; v < want[f].size(); ++v)
      for (int a = 0; a < 3; ++a)
        if (want[f][v][a] != got[f][v][a]) {
          o << "frame " << f << ", vertex " << v << ", axis " << "xyz"[a] << ": decoded " << got[f][v][a]
            << ", expected " << want[f][v][a];
          return o.str();
        }
  }
  return {};
}

}  // namespace famc::test
