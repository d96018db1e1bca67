# Writes OUTPUT (a header defining FAMC_GIT_REVISION) from `git describe` of SOURCE_DIR, at build time,
# and touches it only when the revision changed, so that a rebuild recompiles version.cpp alone.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown")  # not a git checkout (e.g. an exported tarball)
endif()
set(text "#define FAMC_GIT_REVISION \"${revision}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE "${OUTPUT}" "${text}")
endif()
