// `famc cabac-roundtrip FILE`: codes the bytes of FILE with CABAC and decodes them again, a check of
// the engine on real data. Each byte is binarized as FL(8) MSB first over a binary tree of 255
// contexts (order-0 adaptive model: the context of a bin is the node reached by the bins before it).
#pragma once

#include <string>

namespace famc::cli {

// Returns the process exit code (0: round trip exact).
int cabac_roundtrip(const std::string& path);

}  // namespace famc::cli
