// The command-line conventions of the testbench tools (famc_hls_run, famc_hls_sc, famc_rtl_run,
// famc_rtl_fuzz), shared so that they agree with each other and with the famc CLI: its exit codes
// (cmodel/cli/errors.h, docs/cli.md), every option checked before anything is simulated (numbers in
// their range, inputs readable, outputs creatable), and one "TOOL: why" line on stderr per failure.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "spec/famc_spec.h"

namespace famc_tb {

// The famc CLI's exit codes (cmodel/cli/errors.h), as the testbenches use them.
enum Exit : int {
  kExitOk = 0,
  kExitCheckFailed = 1,  // the decoder under test misbehaved: an assertion, an output protocol error, a hang
                         // or deadlock, or a comparison failed
  kExitUsage = 2,        // bad usage: an unknown option, a value that is missing or out of range
  kExitDecodeError = 3,  // a stream did not decode: the decoder ended it with a status other than ok
  kExitIoError = 4,      // a file or folder could not be opened, read, created or written
};

// The name of an exit code in the --json documents (the famc CLI's names).
inline const char* exit_code_name(int code) {
  switch (code) {
    case kExitOk: return "ok";
    case kExitCheckFailed: return "check_failed";
    case kExitUsage: return "bad_input";
    case kExitDecodeError: return "decode_error";
    case kExitIoError: return "io_error";
  }
  return "unknown";
}

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs a tool's main; a UsageError or IoError becomes "TOOL: message" on stderr and its exit code,
// and is passed to `on_error` (when given: e.g. a --json document).
inline int run(const char* tool, const std::function<int()>& body,
               const std::function<void(int, const std::string&)>& on_error = {}) {
  int code = kExitOk;
  std::string message;
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (--help)\n", tool, e.what());
    code = kExitUsage;
    message = e.what();
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    code = kExitIoError;
    message = e.what();
  }
  if (on_error) on_error(code, message);
  return code;
}

// The arguments one by one; value() takes an option's value.
class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool more() const { return i_ + 1 < argc_; }
  std::string next() { return argv_[++i_]; }
  std::string value(const std::string& option) {
    if (!more()) throw UsageError(option + " needs a value");
    return next();
  }

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
};

// A whole unsigned decimal or 0x number in [lo, hi]; `what` says what it is, for the message.
inline uint64_t parse_count(const std::string& option, const std::string& text, uint64_t lo, uint64_t hi,
                            const char* what) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    throw UsageError(option + " " + text + ": " + what + ", a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi));
  return v;
}

inline uint64_t parse_count(const std::string& option, const std::string& text, const char* what) {
  return parse_count(option, text, 0, UINT64_MAX, what);
}

// A finite number in [lo, hi]; `what` says what it is and why the range, for the message.
inline double parse_number(const std::string& option, const std::string& text, double lo, double hi,
                           const char* what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    char range[64];
    std::snprintf(range, sizeof range, "from %g to %g", lo, hi);
    throw UsageError(option + " " + text + ": " + what + ", a number " + range);
  }
  return v;
}

// The highest --stall the testbenches take: the probability of an input gap and of output
// back-pressure per cycle. At 1 the testbench would never offer a byte or take a word, and near it
// the deadlock watchdog (100 000 cycles without a moved word) would blame the design for the
// testbench's silence; at 0.99 that happens with probability below 1e-400.
constexpr double kMaxStall = 0.99;

inline double parse_stall(const std::string& option, const std::string& text) {
  return parse_number(option, text, 0, kMaxStall,
                      "the probability per cycle of an input gap and of output back-pressure (1 would never "
                      "offer input: the testbench, not the design, would stop)");
}

// A whole input file; IoError when it cannot be opened or read.
inline std::vector<uint8_t> read_input(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot open " + path + ": a folder, not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IoError("cannot open " + path + ": " + std::strerror(errno));
  std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  if (f.bad()) throw IoError("cannot read " + path);
  return bytes;
}

// A famc stream to decode: read_input, then a stream of a bitstream version that the C model decodes
// and the hardware tiers do not (docs/bitstream.md, "Versions") is refused as bad input (exit 2) before
// any cycle, naming the version. Other versions and a wrong magic go to the decoder: refusing them is
// its own check (unsupported_version, bad_magic), which the error vectors test.
inline std::vector<uint8_t> read_stream_input(const std::string& path) {
  std::vector<uint8_t> s = read_input(path);
  constexpr unsigned kHardwareVersion = famc::kBitstreamVersion, kCModelVersionMax = famc::kBitstreamVersionMax;
  if (s.size() > 4 && std::memcmp(s.data(), "FAMC", 4) == 0 && s[4] > kHardwareVersion && s[4] <= kCModelVersionMax)
    throw UsageError(path + ": bitstream version " + std::to_string(s[4]) + ", which only the C model decodes (famc decode); " +
                     "the HLS model, the RTL and famc cycles decode version " + std::to_string(kHardwareVersion));
  return s;
}

// Checks, before a run, that `path` can be created or replaced (its folder exists and is writable,
// and it is not a folder); IoError says why.
inline void check_output_file(const std::string& path, const char* what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(std::string("cannot create the ") + what + " " + path + ": a folder");
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw IoError(std::string("cannot create the ") + what + " " + path + ": no folder " + parent.string());
  if (::access(parent.c_str(), W_OK) != 0 || (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0))
    throw IoError(std::string("cannot create the ") + what + " " + path + ": " + std::strerror(errno));
}

// Creates the output folder `dir` (and its parents) before a run and checks that files can be made
// in it; IoError says why.
inline void prepare_output_folder(const std::string& dir, const char* what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(std::string("cannot create the ") + what + " " + dir + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw IoError(std::string("cannot create the ") + what + " " + dir + ": not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw IoError(std::string("cannot write into the ") + what + " " + dir + ": " + std::strerror(errno));
}

// The exit code of a run over several streams, and why: a misbehaving decoder (1) outweighs a stream
// that did not decode (3).
class Outcome {
 public:
  // `why`: the stream's status (and what went wrong), for the message.
  void add(const std::string& stream, bool misbehaved, bool decoded, const std::string& why) {
    ++streams_;
    if (!misbehaved && decoded) return;
    size_t& count = misbehaved ? misbehaved_ : not_decoded_;
    if (count++ == 0) (misbehaved ? first_misbehaved_ : first_not_decoded_) = stream + ": " + why;
  }
  int code() const { return misbehaved_ ? kExitCheckFailed : not_decoded_ ? kExitDecodeError : kExitOk; }
  // "1 of 2 streams did not decode (cut.famc: truncated (...))"; empty when every stream decoded.
  std::string message() const {
    const size_t n = misbehaved_ ? misbehaved_ : not_decoded_;
    if (n == 0) return "";
    return std::to_string(n) + " of " + std::to_string(streams_) + " stream(s) " +
           (misbehaved_ ? "made the decoder misbehave" : "did not decode") + " (" +
           (misbehaved_ ? first_misbehaved_ : first_not_decoded_) + ")";
  }

 private:
  size_t streams_ = 0, misbehaved_ = 0, not_decoded_ = 0;
  std::string first_misbehaved_, first_not_decoded_;
};

// The end of a run: the outcome's message on stderr (when a stream failed) and its exit code.
inline int finish(const char* tool, const Outcome& outcome) {
  const std::string m = outcome.message();
  if (!m.empty()) std::fprintf(stderr, "%s: %s\n", tool, m.c_str());
  return outcome.code();
}

}  // namespace famc_tb
