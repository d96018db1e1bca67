add_executable(famc
  famc.cpp
  cabac_roundtrip.cpp
  cmd_compare.cpp
  cmd_decode.cpp
  cmd_encode.cpp
  cmd_info.cpp
  errors.cpp
  progress.cpp
  report.cpp
  stream_file.cpp
)
target_link_libraries(famc PRIVATE famc_codec famc_enc famc_io famc_common CLI11::CLI11)
target_include_directories(famc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
