// What a decoder of a stream has to hold (Estimate::needs) and the hardware profile's worst case per
// frame (worst_case_frame_cycles, cycles/cycle_model.h; docs/cycles.md, "The worst case per frame").
#pragma once

#include <cstdint>

#include "cycles/cycle_model.h"

namespace famc::cycles::detail {

// Fills in `n` (its clusters, max_neighbours and weights already set by the parse) from the estimate
// `e`'s stream figures and the parse's maxima: the RTL's memories sized for the stream, the limits of
// e.level it exceeds and the lowest level it fits.
void fill_needs(const Estimate& e, uint32_t triangles, uint32_t max_frames, uint32_t max_log2_length, Needs& n);

}  // namespace famc::cycles::detail
