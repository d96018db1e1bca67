// The reader of the MPEG-4 AFX reference software's streams (cmodel/mpeg) on arbitrary bytes: the byte
// layer, the entropy layer for a key frame of 200 vertices (the vertex count of the corpus streams,
// tests/mpeg/ref_streams, which seed it), and both reconstructions of whatever decodes.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mpeg/ref_reconstruct.h"
#include "mpeg/ref_stream.h"

namespace {

// A 10 x 20 grid of triangles: any key frame of 200 vertices decodes the same syntax.
famc::mpeg::KeyFrame grid_key_frame() {
  famc::mpeg::KeyFrame key;
  for (uint32_t y = 0; y < 20; ++y)
    for (uint32_t x = 0; x < 10; ++x) key.xyz.insert(key.xyz.end(), {float(x), float(y), 0.5f * float(x ^ y)});
  for (uint32_t y = 0; y + 1 < 20; ++y)
    for (uint32_t x = 0; x + 1 < 10; ++x) {
      const uint32_t v = y * 10 + x;
      key.triangles.push_back({v, v + 1, v + 10});
      key.triangles.push_back({v + 1, v + 11, v + 10});
    }
  return key;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const famc::mpeg::KeyFrame key = grid_key_frame();
  famc::mpeg::RefStream s;
  famc::mpeg::read_ref_structure(data, size, s);
  const famc::mpeg::RefStatus st = famc::mpeg::decode_ref_stream(data, size, key.num_vertices(), s);
  if (!st.ok()) return 0;
  size_t frames = 0;
  for (const auto& au : s.aus) frames += au.frames();
  for (auto mode : {famc::mpeg::RefReconstruction::reference, famc::mpeg::RefReconstruction::fixed}) {
    std::vector<float> xyz;
    famc::mpeg::reconstruct_ref_stream(s, key, mode, xyz);
    if (xyz.size() != frames * key.num_vertices() * 3) __builtin_trap();  // every frame, every vertex
  }
  return 0;
}
