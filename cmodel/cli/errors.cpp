#include "errors.h"

#include <cstdio>
#include <new>

#include "io/mesh_io.h"

namespace famc::cli {

int run_command(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& e) {  // names the file (and line) already
    std::fprintf(stderr, "famc: %s\n", e.what());
    return kExitBadInput;
  } catch (const StreamError& e) {
    std::fprintf(stderr, "famc: decode error (%s): %s\n", status_code_name(e.status().code), e.what());
    return kExitDecodeError;
  } catch (const std::invalid_argument& e) {  // the encoder's configuration and mesh checks
    std::fprintf(stderr, "famc: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "famc: out of memory\n");
    return kExitBadInput;
  } catch (const std::runtime_error& e) {  // IoError, and famc_io's writers on a failed write
    std::fprintf(stderr, "famc: %s\n", e.what());
    return kExitIoError;
  }
}

}  // namespace famc::cli
