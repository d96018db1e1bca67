// The RTL's stage dumps in the vectors' formats (cmodel/vectors/dumps.h), every stage the golden
// decoder's: the probes report the syntax elements, bins, DCT rows and vertex frames through the
// observer (famc_rtl_decoder.h, famc_rtl_syntax.h); the I mesh section's output (imesh, triangles) is
// the decoder's output words, handed to the writer here.
#pragma once

#include <array>
#include <cstdint>

#include "dec/decoder.h"
#include "famc_hls_output.h"
#include "vectors/dumps.h"

namespace famc_rtl {

// The stages the RTL writes: all nine.
inline constexpr auto& kDumpedStages = famc::vectors::kStages;

// The I mesh of a decoded output: the vertex order, frame 0's positions and the triangles (coded
// vertex indices).
inline void write_imesh(famc::vectors::DumpWriter& writer, const famc_hls::Decoded& out) {
  famc::ImeshOutput im;
  im.coded_to_original = out.perm;
  im.triangles = out.tri;
  for (uint32_t c = 0; c < out.V && 3 * size_t{c} + 2 < out.pos.size(); ++c)
    im.positions.push_back({out.pos[3 * c], out.pos[3 * c + 1], out.pos[3 * c + 2]});
  writer.imesh(im);
}

}  // namespace famc_rtl
