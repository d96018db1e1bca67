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
        t.row[s].lps |= uint64_t{lps | shift << 8} << (16 * q);
      }
      for (int mps = 0; mps < 2; ++mps) {
        for (int is_lps = 0; is_lps < 2; ++is_lps) {
          ContextModel c{static_cast<uint8_t>(s), static_cast<uint8_t>(mps)};
          update_context(c, mps ^ is_lps);
          t.row[s].next |= uint64_t{c.pStateIdx | uint32_t{c.valMPS} << 8} << (16 * (2 * mps + is_lps));
        }
      }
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
