add_executable(famc
  famc.cpp
  cabac_roundtrip.cpp
  cmd_compare.cpp
  cmd_decode.cpp
  cmd_efficiency.cpp
  cmd_encode.cpp
  cmd_info.cpp
  cmd_trace.cpp
  cmd_vectors.cpp
  cmd_verify.cpp
  errors.cpp
  progress.cpp
  report.cpp
  stream_file.cpp
)
target_link_libraries(famc PRIVATE famc_codec famc_enc famc_io famc_common famc_vectors CLI11::CLI11)
target_include_directories(famc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
