// Seeded random state for tests: the seed comes from FAMC_TEST_SEED when set (to replay a failure),
// else a fixed default, and is printed so that every failure can be reproduced.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

namespace famc::test {

inline uint64_t test_seed(uint64_t default_seed = 20261212) {
  uint64_t seed = default_seed;
  if (const char* env = std::getenv("FAMC_TEST_SEED")) seed = std::strtoull(env, nullptr, 0);
  std::cout << "[ seed     ] FAMC_TEST_SEED=" << seed << "\n";
  return seed;
}

inline std::string seed_note(uint64_t seed) {
  return "(replay with FAMC_TEST_SEED=" + std::to_string(seed) + ")";
}

}  // namespace famc::test
