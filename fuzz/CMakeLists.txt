# libFuzzer targets (clang only; configured by scripts/fuzz with -DFAMC_FUZZ=ON): every decoder-side
# parser of famc under AddressSanitizer and UndefinedBehaviorSanitizer.
#   fuzz_decoder      the golden C model decoder (decode_stream, plain and observed) on arbitrary bytes
#   fuzz_parallel_decode  the segment-parallel decode against the sequential one
#   fuzz_stream_info  the container walk (read_stream_info) and the header parser
#   fuzz_mesh_reader  the OBJ, OFF, PC2 and glTF readers (the first byte picks the format)
#   fuzz_hls_differential  the HLS model against the C model: same status, same positions
#   fuzz_mpeg_ref     the reader of the MPEG-4 AFX reference software's streams, and its reconstructions
#   fuzz_imesh_v2     the version 2 I mesh parser on arbitrary bytes, and its writer on arbitrary soups
foreach(target fuzz_decoder fuzz_parallel_decode fuzz_stream_info fuzz_mesh_reader)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_decoder PRIVATE famc_codec famc_dec)
target_link_libraries(fuzz_parallel_decode PRIVATE famc_codec famc_dec)
target_link_libraries(fuzz_stream_info PRIVATE famc_codec)
target_link_libraries(fuzz_mesh_reader PRIVATE famc_io)
add_executable(fuzz_mpeg_ref fuzz_mpeg_ref.cpp)
target_link_options(fuzz_mpeg_ref PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_mpeg_ref PRIVATE famc_mpeg)
add_executable(fuzz_imesh_v2 fuzz_imesh_v2.cpp)
target_link_options(fuzz_imesh_v2 PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_imesh_v2 PRIVATE famc_enc famc_dec)
if(TARGET famc_hls_fast)
  add_executable(fuzz_hls_differential fuzz_hls_differential.cpp)
  target_link_options(fuzz_hls_differential PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_hls_differential PRIVATE famc_hls_fast famc_dec)
endif()
