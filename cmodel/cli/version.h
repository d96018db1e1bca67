// What `famc --version` prints and every --json document carries: the famc release, the git revision
// it was built from, and the bitstream version and profile it reads and writes.
#pragma once

namespace famc::cli {

const char* famc_version();   // the release, e.g. "0.1.0" (CMake's project version)
const char* git_revision();   // `git describe --always --dirty` at build time, or "unknown"
constexpr const char* kProfileName = "famc-v1";

}  // namespace famc::cli
