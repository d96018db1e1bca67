// famc's exit codes, and the exceptions through which a command reaches them.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "common/status.h"

namespace famc::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,  // a check failed, or the compared animations differ in shape
  kExitBadInput = 2,     // bad usage, or an input or option the tool cannot work with
  kExitDecodeError = 3,  // a famc stream did not decode (also: decode --keep-going wrote a partial output)
  kExitIoError = 4,      // a file could not be opened, read, created or written
};

// The name of an exit code in --json documents: "ok", "check_failed", "bad_input", "decode_error",
// "io_error".
const char* exit_code_name(int code);

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command line the tool cannot act on: a missing or contradictory option, or an output that would
// overwrite an input.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A famc stream that does not decode; the Status says why, `where` (may be empty) where.
class StreamError : public std::runtime_error {
 public:
  explicit StreamError(const Status& status, const std::string& where = "")
      : std::runtime_error(where.empty() ? status.message : where + ": " + status.message), status_(status) {}
  const Status& status() const { return status_; }

 private:
  Status status_;
};

// Checks that an input (a file, or a folder where the command takes one) exists and can be read;
// else IoError "cannot open PATH: why" (exit 4), the same on every command.
void check_input(const std::string& path);

class JsonReport;

// Runs a command; whatever it throws becomes one "famc: ..." line on stderr and the exit code above.
// With an enabled `json` report, the command's document is then printed on stdout, with the exit
// code and the error (json_report.h).
int run_command(const std::function<int()>& command, JsonReport* json = nullptr);

}  // namespace famc::cli
