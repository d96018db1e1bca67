// The RTL decoder configurations the testbench is built for (rtl_sim/CMakeLists.txt verilates
// famc_dec_top once per configuration).
#pragma once

#include "Vfamc_dec_top.h"
#include "Vfamc_dec_top___024root.h"
#include "famc_rtl_decoder.h"

namespace famc_rtl {

// famc_dec_top with its default parameters: the HLS model's FIFO depths and 8 inverse DCT lanes.
struct StandardDecoder : Decoder<Vfamc_dec_top> {
  static constexpr const char* kDescription = "RTL, FIFO depths standard";
};

}  // namespace famc_rtl
