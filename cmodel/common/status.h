// Error reporting shared by every famc decoder stage: a code a program can test and a message a person
// can read. Decoding never throws; each stage returns or records a Status.
#pragma once

#include <cstdint>

namespace famc {

enum class StatusCode : uint8_t {
  ok = 0,
  truncated,          // the data ended before the syntax did
  bad_magic,          // not a famc stream
  unsupported_version,
  profile_violation,  // a declared size or parameter lies outside the profile limits
  corrupt,            // a syntax element holds a value the specification forbids
  io_error,
};

// A status is a code plus a static message (string literal), so recording one never allocates.
struct Status {
  StatusCode code = StatusCode::ok;
  const char* message = "ok";

  constexpr bool ok() const { return code == StatusCode::ok; }
  static constexpr Status success() { return {}; }
};

constexpr const char* status_code_name(StatusCode c) {
  switch (c) {
    case StatusCode::ok: return "ok";
    case StatusCode::truncated: return "truncated";
    case StatusCode::bad_magic: return "bad_magic";
    case StatusCode::unsupported_version: return "unsupported_version";
    case StatusCode::profile_violation: return "profile_violation";
    case StatusCode::corrupt: return "corrupt";
    case StatusCode::io_error: return "io_error";
  }
  return "unknown";
}

}  // namespace famc
