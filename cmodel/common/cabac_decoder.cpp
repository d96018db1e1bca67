#include "common/cabac_decoder.h"

namespace famc {

const detail::CabacDecodeTable& detail::cabac_decode_table() {
  static const CabacDecodeTable table = [] {
    CabacDecodeTable t{};
    for (int s = 0; s < kNumCabacStates; ++s) {
      for (int q = 0; q < 4; ++q) {
        const uint32_t lps = kRangeTabLps[s][q];
        uint32_t shift = 0;
        while ((lps << shift) < 256) ++shift;
        t.lps[s] |= uint64_t{lps} << (8 * q) | uint64_t{shift} << (32 + 8 * q);
      }
      t.next[s] = static_cast<uint16_t>(kTransIdxMps[s] | kTransIdxLps[s] << 8);
    }
    return t;
  }();
  return table;
}

void CabacDecoder::finish_segment() {
  // The rest of the current byte is loaded: the window holds whole bytes.
  const int skip = static_cast<int>((8 - bit_position() % 8) % 8);
  if (skip == 0) return;
  const uint64_t alignment_bits = value_ >> (kOffsetShift - skip) & ((uint64_t{1} << skip) - 1);
  value_ <<= skip;
  bits_ -= skip;
  if (alignment_bits != 0) fail(ErrorId::alignment);
}

}  // namespace famc
