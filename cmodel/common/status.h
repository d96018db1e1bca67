// Error reporting shared by every famc decoder stage: a code a program can test, the id of the check
// that failed and a message a person can read (spec/errors.def holds all three for every check).
// Decoding never throws; each stage returns or records a Status.
#pragma once

#include <cstdint>

#include "spec/famc_spec_text.h"

namespace famc {

// A status is a code, the error's id and its static message, so recording one never allocates.
struct Status {
  StatusCode code = StatusCode::ok;
  const char* message = "ok";
  ErrorId error = ErrorId::ok;

  constexpr bool ok() const { return code == StatusCode::ok; }
  static constexpr Status success() { return {}; }
  static constexpr Status of(ErrorId e) { return {error_status(e), error_message(e), e}; }
};

}  // namespace famc
