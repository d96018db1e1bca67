// famc's exit codes, and the exceptions through which a command reaches them.
#pragma once

#include <functional>
#include <stdexcept>

#include "common/status.h"

namespace famc::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,  // a check failed, or the compared animations differ in shape
  kExitBadInput = 2,     // bad usage, or an input or option the tool cannot work with
  kExitDecodeError = 3,  // a famc stream did not decode
  kExitIoError = 4,      // a file could not be opened, read, created or written
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A famc stream that does not decode; the Status says where and why.
class StreamError : public std::runtime_error {
 public:
  explicit StreamError(const Status& status) : std::runtime_error(status.message), status_(status) {}
  const Status& status() const { return status_; }

 private:
  Status status_;
};

// Runs a command; whatever it throws becomes one "famc: ..." line on stderr and the exit code above.
int run_command(const std::function<int()>& command);

}  // namespace famc::cli
