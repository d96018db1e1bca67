#include "errors.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include "io/mesh_io.h"
#include "json_report.h"

namespace famc::cli {

const char* exit_code_name(int code) {
  switch (code) {
    case kExitOk: return "ok";
    case kExitCheckFailed: return "check_failed";
    case kExitBadInput: return "bad_input";
    case kExitDecodeError: return "decode_error";
    case kExitIoError: return "io_error";
  }
  return "unknown";
}

void check_input(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (::access(path.c_str(), R_OK | X_OK) != 0) throw IoError("cannot open " + path + ": " + std::strerror(errno));
    return;
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw IoError("cannot open " + path + ": " + std::strerror(errno));
}

namespace {

// The exit code of the exception in flight and its one-line message; `decode_status` is set for a
// stream error.
int classify(std::string& message, const char*& decode_status) {
  try {
    throw;
  } catch (const InputError& e) {  // names the file (and line) already
    message = e.what();
    return kExitBadInput;
  } catch (const UsageError& e) {
    message = e.what();
    return kExitBadInput;
  } catch (const StreamError& e) {
    decode_status = status_code_name(e.status().code);
    message = std::string("decode error (") + decode_status + "): " + e.what();
    return kExitDecodeError;
  } catch (const std::invalid_argument& e) {  // the encoder's configuration and mesh checks
    message = e.what();
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    message = "out of memory";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {  // IoError, and famc_io's writers on a failed write
    message = e.what();
    return kExitIoError;
  } catch (const std::exception& e) {  // e.g. a malformed JSON file (nlohmann::json)
    message = e.what();
    return kExitBadInput;
  }
}

}  // namespace

int run_command(const std::function<int()>& command, JsonReport* json) {
  int code = kExitOk;
  std::string message;
  const char* decode_status = nullptr;
  try {
    code = command();
  } catch (const std::exception&) {
    code = classify(message, decode_status);
    std::fprintf(stderr, "famc: %s\n", message.c_str());
  }
  if (json && json->enabled()) json->emit(code, message, decode_status);
  return code;
}

}  // namespace famc::cli
