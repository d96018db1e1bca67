// Test helper: DCT context sets in random states, as they are after some coding.
#pragma once

#include <random>

#include "common/stream_format.h"

namespace famc::test {

inline DctContexts random_contexts(std::mt19937_64& rng) {
  DctContexts ctx;
  ctx.init();
  ContextModel* all = &ctx.skip_flag;  // DctContexts is a plain sequence of ContextModel members
  for (size_t i = 0; i < sizeof(DctContexts) / sizeof(ContextModel); ++i)
    all[i] = {static_cast<uint8_t>(rng() % 63), static_cast<uint8_t>(rng() % 2)};
  return ctx;
}

}  // namespace famc::test
