// Verification probes of the famc HLS decoder (not synthesized: everything here is compiled only
// without __SYNTHESIS__). A Probe attached to the plain C++ model (Decoder::set_probe) is told every
// bin with the engine registers, every DCT row's levels, coefficients and inverse DCT output, and every
// vertex's prediction, residual and position, in decoding order: the stages the golden decoder's
// DecoderObserver (cmodel/dec/decoder_observer.h) reports, so that tests/hls compares them one by one.
#pragma once

#ifndef __SYNTHESIS__
#include <cstdint>

namespace famc_hls {

struct ProbeBin {
  uint8_t kind;        // 0 regular, 1 bypass, 2 terminate
  int16_t ctx;         // global context number (docs/bitstream.md order, sets end to end), -1 if none
  uint8_t state_before, mps_before, state_after, mps_after;
  uint8_t bin;
  uint16_t range, offset;  // after the bin (after renormalisation)
  uint64_t bit_position;   // stream bits consumed after the bin
};

class Probe {
 public:
  virtual ~Probe() = default;
  virtual void on_bin(const ProbeBin&) {}
  // levels[0..N-1] of row `row` of `array` (0 motion, 1..3 x y z) of segment `segment`, after
  // inverse delta prediction
  virtual void on_levels(unsigned /*segment*/, unsigned /*array*/, unsigned /*row*/, unsigned /*p*/, unsigned /*f*/, unsigned /*N*/,
                         const int64_t* /*levels*/) {}
  // coefficients[0..N-1] and samples[0..n-1] of a row that passed the dequantisation check
  virtual void on_idct(unsigned /*segment*/, unsigned /*array*/, unsigned /*row*/, unsigned /*N*/, unsigned /*n*/,
                       const int64_t* /*coeffs*/, const int64_t* /*samples*/) {}
  virtual void on_vertex(unsigned /*segment*/, unsigned /*vertex*/, unsigned /*frame*/, const int64_t* /*prediction*/,
                         const int64_t* /*residual*/, const uint16_t* /*position*/) {}
};

}  // namespace famc_hls
#endif
