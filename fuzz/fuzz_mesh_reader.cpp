// The mesh readers on arbitrary bytes: the first byte picks OBJ, OFF, a base OBJ with a PC2 point
// cache, or glTF binary; the rest is written to a file the reader opens. Every input either reads or
// throws an error that names the file; nothing else.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "io/mesh_io.h"

namespace {

std::string scratch(const char* ext) {
  return "/tmp/famc_fuzz_" + std::to_string(getpid()) + ext;
}

void write_file(const std::string& path, const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int kind = data[0] % 4;
  ++data, --size;
  static const char* const ext[4] = {".obj", ".off", ".obj", ".glb"};
  const std::string path = scratch(ext[kind]);
  std::string pc2;
  if (kind == 2) {  // a one-triangle base mesh; the input is the PC2 file
    static const char base[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    write_file(path, reinterpret_cast<const uint8_t*>(base), sizeof base - 1);
    pc2 = scratch(".pc2");
    write_file(pc2, data, size);
  } else {
    write_file(path, data, size);
  }
  try {
    const famc::AnimatedMesh m = famc::read_animation(path, pc2);
    for (const auto& t : m.triangles)
      for (uint32_t i : t)
        if (i >= m.num_vertices) __builtin_trap();  // the readers validate indices
  } catch (const std::runtime_error&) {
  }
  std::remove(path.c_str());
  if (!pc2.empty()) std::remove(pc2.c_str());
  return 0;
}
