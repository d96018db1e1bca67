// Boundary vectors of the conformance suite (docs/conformance.md, "Boundary vectors"): for every
// boundary of spec/checks.def, streams exactly at it and just past it, built so that the two sides of
// a bound differ in the one value; and streams whose roundings hit their ties and whose clips sit at
// and just past their bounds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace famc::vectors {

// One row of spec/checks.def.
struct Target {
  const char* name;
  const char* check;  // errors.def name, "none" for roundings and clips
  const char* kind;   // bound, value, rounding, clip
  const char* at;
  const char* past;
};
const std::vector<Target>& targets();
// The sides a target's kind needs: {"at", "past"}, {"past"}, {"tie+", "tie-"}.
std::vector<std::string> target_sides(const Target& t);

struct BoundaryVector {
  std::string name;         // bound_<what>: a valid vector, or an error vector's site
  std::string description;
  std::vector<std::string> targets;  // "<target>:<side>"
  std::vector<uint8_t> stream;
};

// Every boundary vector, in a fixed order (deterministic: integer arithmetic only).
std::vector<BoundaryVector> boundary_vectors();

}  // namespace famc::vectors
