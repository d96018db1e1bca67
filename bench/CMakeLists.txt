# Benchmarks: not part of the test suite (bench/README.md). Run with
#   build/bench/bench_cabac
#   build/bench/bench_codec
#   build/bench/codec_scaling

# Real sequences: famc_bench_unpack(NAME SUBDIR OUTVAR) returns the frame folder SUBDIR inside the
# sequence unpacked by famc_unpack_sequence (cmake/FamcSharedData.cmake, ${CMAKE_BINARY_DIR}/data/NAME),
# empty when the archive is absent (the programs then skip that sequence).
function(famc_bench_unpack name subdir outvar)
  famc_unpack_sequence(${name} dir)
  if(dir)
    set(${outvar} "${dir}/${subdir}" PARENT_SCOPE)
  else()
    message(STATUS "famc bench: the archive of '${name}' is absent, it will be skipped")
    set(${outvar} "" PARENT_SCOPE)
  endif()
endfunction()

famc_bench_unpack(chicken chickenCrossing FAMC_BENCH_CHICKEN_DIR)
famc_bench_unpack(dance pdance FAMC_BENCH_DANCE_DIR)

# bench_cabac replays the bins of the shared sequences, so it links the encoder and the decoder too.
add_executable(bench_cabac bench_cabac.cpp)
target_link_libraries(bench_cabac PRIVATE famc_enc famc_dec famc_io famc_common benchmark::benchmark)
target_compile_definitions(bench_cabac PRIVATE FAMC_BENCH_CHICKEN_DIR="${FAMC_BENCH_CHICKEN_DIR}"
                                               FAMC_BENCH_DANCE_DIR="${FAMC_BENCH_DANCE_DIR}")

add_executable(bench_codec bench_codec.cpp)
target_link_libraries(bench_codec PRIVATE famc_codec famc_enc famc_dec famc_io famc_common benchmark::benchmark)
target_compile_definitions(bench_codec PRIVATE FAMC_BENCH_CHICKEN_DIR="${FAMC_BENCH_CHICKEN_DIR}"
                                               FAMC_BENCH_DANCE_DIR="${FAMC_BENCH_DANCE_DIR}")

add_executable(codec_scaling codec_scaling.cpp)
target_link_libraries(codec_scaling PRIVATE famc_enc famc_dec famc_io famc_common)
target_compile_definitions(codec_scaling PRIVATE FAMC_BENCH_DANCE_DIR="${FAMC_BENCH_DANCE_DIR}")

# side_by_side: the famc command's decode and encode times against the MPEG reference software's
# (recorded figures, or --reference DIR to run a build of it). Run: build/bench/side_by_side
add_executable(side_by_side side_by_side.cpp)
add_dependencies(side_by_side famc)
target_compile_definitions(side_by_side PRIVATE FAMC_BIN="$<TARGET_FILE:famc>" FAMC_DATA_DIR="${CMAKE_BINARY_DIR}/data"
                                                FAMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# rd_eval: rate-distortion of famc against each frame on its own with Draco and with meshoptimizer's
# vertex codec + zstd, on all five shared sequences (plain program, prints Markdown tables; see
# docs/results.md). Needs libdraco-dev, libmeshoptimizer-dev and libzstd-dev; without one of them the
# target is skipped (nothing else depends on it).
famc_bench_unpack(cow pcow FAMC_BENCH_COW_DIR)
famc_bench_unpack(horse-gallop horse-gallop FAMC_BENCH_HORSE_GALLOP_DIR)
famc_bench_unpack(horse-collapse horse-collapse FAMC_BENCH_HORSE_COLLAPSE_DIR)
find_package(draco CONFIG QUIET)
find_package(meshoptimizer CONFIG QUIET)
find_package(zstd CONFIG QUIET)
set(famc_rd_missing "")
if(TARGET draco::draco)
  set(famc_rd_draco draco::draco)
elseif(TARGET draco::draco_static)
  set(famc_rd_draco draco::draco_static)
else()
  list(APPEND famc_rd_missing libdraco-dev)
endif()
if(NOT TARGET meshoptimizer::meshoptimizer)
  list(APPEND famc_rd_missing libmeshoptimizer-dev)
endif()
if(TARGET zstd::libzstd_shared)
  set(famc_rd_zstd zstd::libzstd_shared)
elseif(TARGET zstd::libzstd_static)
  set(famc_rd_zstd zstd::libzstd_static)
else()
  pkg_check_modules(FAMC_RD_ZSTD QUIET IMPORTED_TARGET libzstd)
  if(FAMC_RD_ZSTD_FOUND)
    set(famc_rd_zstd PkgConfig::FAMC_RD_ZSTD)
  else()
    list(APPEND famc_rd_missing libzstd-dev)
  endif()
endif()
if(famc_rd_missing)
  list(JOIN famc_rd_missing ", " famc_rd_missing_text)
  message(STATUS "famc: rd_eval is not built: missing ${famc_rd_missing_text} (Debian packages)")
else()
  add_executable(rd_eval rd_eval.cpp)
  target_link_libraries(rd_eval PRIVATE famc_enc famc_codec famc_io famc_common CLI11::CLI11
                                        ${famc_rd_draco} meshoptimizer::meshoptimizer ${famc_rd_zstd})
  target_compile_definitions(rd_eval PRIVATE FAMC_RD_DATA_DIR="${CMAKE_BINARY_DIR}/data")
endif()

# table1: the paper's Table 1 on the shared sequences (savings of coder1/2/3 against nary at identical
# reconstruction, averaged over Q = 4..14). Run: cmake --build build --target run_table1
add_executable(table1 table1.cpp)
target_link_libraries(table1 PRIVATE famc_enc famc_codec)
add_custom_target(run_table1
  COMMAND table1 chicken=${FAMC_BENCH_CHICKEN_DIR} cow=${FAMC_BENCH_COW_DIR} dance=${FAMC_BENCH_DANCE_DIR}
          horse-gallop=${FAMC_BENCH_HORSE_GALLOP_DIR} horse-collapse=${FAMC_BENCH_HORSE_COLLAPSE_DIR}
  DEPENDS table1 USES_TERMINAL)

# coder_efficiency: the M coder's coded bits against the ideal adaptive code length per syntax part,
# for coder3 streams of the shared sequences (docs/results.md). Run: cmake --build build --target run_coder_efficiency
add_executable(coder_efficiency coder_efficiency.cpp)
target_link_libraries(coder_efficiency PRIVATE famc_vectors famc_enc famc_io)
add_custom_target(run_coder_efficiency
  COMMAND coder_efficiency chicken=${FAMC_BENCH_CHICKEN_DIR} cow=${FAMC_BENCH_COW_DIR} dance=${FAMC_BENCH_DANCE_DIR}
          horse-gallop=${FAMC_BENCH_HORSE_GALLOP_DIR} horse-collapse=${FAMC_BENCH_HORSE_COLLAPSE_DIR}
  DEPENDS coder_efficiency USES_TERMINAL)

# bench_cycles: famc cycles' estimator against the RTL simulation (the speed ratio), and the estimate
# of a 42 000-vertex stream (plain program, prints Markdown tables). Built when the RTL is.
if(TARGET famc_rtl)
  famc_unpack_excerpt(FAMC_BENCH_EXCERPT_FRAMES)
  add_executable(bench_cycles bench_cycles.cpp)
  target_link_libraries(bench_cycles PRIVATE famc_cycles famc_rtl famc_vectors famc_enc famc_dec famc_io famc_common)
  target_compile_definitions(bench_cycles PRIVATE FAMC_BENCH_EXCERPT_FRAMES="${FAMC_BENCH_EXCERPT_FRAMES}"
                                                  FAMC_BENCH_DANCE_DIR="${FAMC_BENCH_DANCE_DIR}"
                                                  FAMC_BENCH_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")
endif()
