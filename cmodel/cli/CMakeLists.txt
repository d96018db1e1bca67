add_executable(famc
  famc.cpp
  cabac_roundtrip.cpp
  cmd_compare.cpp
  cmd_cycles.cpp
  cmd_decode.cpp
  cmd_dump.cpp
  cmd_efficiency.cpp
  cmd_encode.cpp
  cmd_info.cpp
  cmd_trace.cpp
  cmd_vectors.cpp
  cmd_verify.cpp
  console.cpp
  errors.cpp
  json_report.cpp
  mesh_input.cpp
  mpeg_ref.cpp
  outputs.cpp
  progress.cpp
  report.cpp
  stream_file.cpp
  version.cpp
)
target_link_libraries(famc PRIVATE famc_codec famc_enc famc_io famc_common famc_vectors famc_cycles famc_mpeg CLI11::CLI11
                                   nlohmann_json::nlohmann_json)
target_include_directories(famc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# famc --version: the release from project(), the git revision from `git describe` at build time
# (git_revision.cmake rewrites git_revision.h only when the revision changes).
target_compile_definitions(famc PRIVATE FAMC_VERSION="${PROJECT_VERSION}")
add_custom_target(famc_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
  COMMENT "famc: git revision")
add_dependencies(famc famc_git_revision)
