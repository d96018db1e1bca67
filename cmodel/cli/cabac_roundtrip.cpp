#include "cabac_roundtrip.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/cabac_decoder.h"
#include "common/cabac_encoder.h"

namespace famc::cli {

int cabac_roundtrip(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "famc: cannot open %s: %s\n", path.c_str(), std::strerror(errno));
    return 4;  // kExitIoError (errors.h)
  }
  const std::vector<uint8_t> input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  std::vector<uint8_t> coded;
  {
    CabacWriter writer(coded);
    ContextModel tree[256];
    for (auto& c : tree) c = ContextModel::from_init(kEquiprobableInit);
    for (uint8_t byte : input) {
      unsigned node = 1;
      for (int i = 7; i >= 0; --i) {
        const int bin = (byte >> i) & 1;
        writer.encode_decision(tree[node], bin);
        node = (node << 1) | static_cast<unsigned>(bin);
      }
    }
    writer.encode_terminate(1);
  }

  const auto t0 = std::chrono::steady_clock::now();
  CabacDecoder decoder(coded.data(), coded.size());
  ContextModel tree[256];
  for (auto& c : tree) c = ContextModel::from_init(kEquiprobableInit);
  std::vector<uint8_t> decoded(input.size());
  for (auto& byte : decoded) {
    unsigned node = 1;
    for (int i = 0; i < 8; ++i) node = (node << 1) | static_cast<unsigned>(decoder.decode_decision(tree[node]));
    byte = static_cast<uint8_t>(node & 0xFF);
  }
  const int end = decoder.decode_terminate();
  decoder.finish_segment();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const bool exact = decoder.ok() && end == 1 && decoded == input && decoder.consumed_bytes() == coded.size();
  std::printf("input      %s: %zu bytes\n", path.c_str(), input.size());
  std::printf("CABAC      %zu bytes, %.3f bits per byte (order-0 model, 255 contexts)\n", coded.size(),
              input.empty() ? 0.0 : 8.0 * static_cast<double>(coded.size()) / static_cast<double>(input.size()));
  std::printf("decode     %.1f Mbins/s\n", seconds > 0 ? 8.0 * static_cast<double>(input.size()) / seconds / 1e6 : 0.0);
  std::printf("round trip %s\n", exact ? "exact" : "MISMATCH");
  if (!decoder.ok()) std::printf("decoder    %s\n", decoder.status().message);
  return exact ? 0 : 1;
}

}  // namespace famc::cli
