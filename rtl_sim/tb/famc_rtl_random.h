// Deterministic random numbers for the testbench's stall patterns and the memory model's timing
// (splitmix64): the same seed gives the same pattern on every platform.
#pragma once

#include <cstdint>

namespace famc_rtl {

class Random {
 public:
  explicit Random(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // true with probability p (never when p <= 0)
  bool chance(double p) { return p > 0 && static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }
  // uniform in 0 .. n
  uint64_t upto(uint64_t n) { return n == 0 ? 0 : next() % (n + 1); }

 private:
  uint64_t s_;
};

}  // namespace famc_rtl
