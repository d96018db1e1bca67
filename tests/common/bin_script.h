// Random bin scripts for engine tests: sequences of (kind, context, bin value) drawn from a mix of
// skewed and uniform sources, ending with the terminating bin.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace famc::test {

enum class BinKind : uint8_t { regular, bypass, terminate };

struct ScriptedBin {
  BinKind kind;
  uint16_t ctx;
  uint8_t bin;
};

constexpr int kScriptContexts = 24;

// Context c draws its bins with P(1) = kContextP1[c % 8]: skewed both ways and uniform.
inline double script_p1(int c) {
  static const double p[8] = {0.01, 0.05, 0.2, 0.5, 0.8, 0.95, 0.995, 0.35};
  return p[c % 8];
}

// `n` bins (plus the final terminate): a fraction bypass_share of bypass bins, about 1 in 500 a
// non-final terminate bin (value 0).
inline std::vector<ScriptedBin> make_bin_script(std::mt19937_64& rng, size_t n, double bypass_share) {
  std::vector<ScriptedBin> s;
  s.reserve(n + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> ctx(0, kScriptContexts - 1);
  for (size_t i = 0; i < n; ++i) {
    const double r = u(rng);
    if (r < 0.002) {
      s.push_back({BinKind::terminate, 0, 0});
    } else if (r < 0.002 + bypass_share) {
      s.push_back({BinKind::bypass, 0, static_cast<uint8_t>(u(rng) < 0.5)});
    } else {
      const int c = ctx(rng);
      s.push_back({BinKind::regular, static_cast<uint16_t>(c), static_cast<uint8_t>(u(rng) < script_p1(c))});
    }
  }
  s.push_back({BinKind::terminate, 0, 1});
  return s;
}

}  // namespace famc::test
