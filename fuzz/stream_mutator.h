// Structure-aware mutation of famc streams for libFuzzer (LLVMFuzzerCustomMutator). Byte-level
// mutation of a stream almost always breaks the framing first (a section byte count that no longer
// matches its coded data is `corrupt`/`truncated` before anything deep is parsed), so most mutants
// would only exercise the framer. This mutator mutates inside one section's payload and then rewrites
// that section's 32-bit byte count, or sets one header field to a value at or next to its profile
// limit, so that mutants reach the I mesh, skinning and segment syntax. One mutation in eight is a
// plain libFuzzer mutation of the whole input, so framing errors stay reachable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace famc_fuzz {

constexpr size_t kHeaderBytes = 40;  // docs/bitstream.md, "Stream header"

struct Section {
  size_t count_offset;  // where its u32le byte count is
  size_t payload_offset;
  size_t payload_bytes;  // clamped to the bytes present
};

inline uint32_t load_u32le(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

inline void store_u32le(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (8 * i));
}

// The sections a stream's framing announces, each clamped to the bytes that are there.
inline std::vector<Section> walk_sections(const uint8_t* data, size_t size) {
  std::vector<Section> sections;
  size_t at = kHeaderBytes;
  while (at + 4 <= size) {
    const size_t payload = at + 4;
    const size_t declared = load_u32le(data + at);
    const size_t present = declared < size - payload ? declared : size - payload;
    sections.push_back({at, payload, present});
    at = payload + present;
  }
  return sections;
}

// A header field and the values worth trying: each limit, one past it, and the typical values.
struct HeaderField {
  size_t offset;
  size_t width;
  std::vector<uint32_t> values;
};

inline const std::vector<HeaderField>& header_fields() {
  static const std::vector<HeaderField> fields = {
      {4, 1, {0, 1, 2, 255}},                                   // version
      {5, 1, {0, 1, 2, 3, 4}},                                  // entropy_coder
      {6, 1, {3, 4, 8, 12, 16, 17}},                            // grid_bits G
      {7, 1, {0, 1, 8, 12, 13}},                                // weight_bits Qw
      {8, 1, {0, 2, 5, 6}},                                     // f_shift b
      {9, 1, {0, 1, 2, 8, 64, 65}},                             // segment_frames S
      {12, 4, {0, 1, 2, 3, 4, 16, 64, 1u << 20, (1u << 20) + 1}},  // num_vertices V
      {16, 4, {0, 1, 2, 4, 16, 64, 1u << 21, (1u << 21) + 1}},     // num_triangles T
      {20, 4, {0, 1, 2, 3, 8, 64, 65, 1u << 20, (1u << 20) + 1}},  // num_p_frames F
  };
  return fields;
}

inline size_t mutate_stream(uint8_t* data, size_t size, size_t max_size, unsigned seed) {
  std::minstd_rand rng(seed);
  const bool framed = size >= kHeaderBytes + 4 && std::memcmp(data, "FAMC", 4) == 0;
  if (!framed || rng() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);

  if (rng() % 4 == 0) {
    const auto& fields = header_fields();
    const HeaderField& f = fields[rng() % fields.size()];
    const uint32_t v = f.values[rng() % f.values.size()];
    for (size_t i = 0; i < f.width; ++i) data[f.offset + i] = uint8_t(v >> (8 * i));
    return size;
  }

  const std::vector<Section> sections = walk_sections(data, size);
  if (sections.empty()) return LLVMFuzzerMutate(data, size, max_size);
  const Section s = sections[rng() % sections.size()];
  const size_t rest = size - (s.payload_offset + s.payload_bytes);
  const size_t room = max_size - (size - s.payload_bytes);  // what the payload may grow to
  std::vector<uint8_t> payload(data + s.payload_offset, data + s.payload_offset + s.payload_bytes);
  payload.resize(room > payload.size() ? room : payload.size());
  const size_t payload_bytes =
      s.payload_bytes == 0 ? 0 : LLVMFuzzerMutate(payload.data(), s.payload_bytes, room);
  if (payload_bytes == 0) return LLVMFuzzerMutate(data, size, max_size);
  // The bytes after the section move with the payload's new length.
  std::memmove(data + s.payload_offset + payload_bytes, data + s.payload_offset + s.payload_bytes, rest);
  std::memcpy(data + s.payload_offset, payload.data(), payload_bytes);
  store_u32le(data + s.count_offset, uint32_t(payload_bytes));
  return s.payload_offset + payload_bytes + rest;
}

}  // namespace famc_fuzz

// Each target that includes this header (one per executable) uses the stream mutator.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
  return famc_fuzz::mutate_stream(data, size, max_size, seed);
}
