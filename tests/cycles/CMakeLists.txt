# The external-memory traffic of famc cycles --level 2 against an enumeration of docs/memory.md.
famc_add_test(test_memory_traffic SOURCES test_memory_traffic.cpp LIBS famc_cycles famc_dec LABELS cycles)
target_compile_definitions(test_memory_traffic PRIVATE FAMC_CLI="$<TARGET_FILE:famc>")
add_dependencies(test_memory_traffic famc)

# famc cycles' estimator against the RTL decoder, cycle for cycle (label cycles). Built when the RTL
# is (Verilator and SystemC found).
if(NOT TARGET famc_rtl)
  return()
endif()

famc_unpack_excerpt(cycles_excerpt_frames)
famc_unpack_sequence(horse-gallop cycles_gallop_dir)  # level 2's tiled mesh (empty when absent: skipped)
if(cycles_gallop_dir)
  set(cycles_gallop_frames "${cycles_gallop_dir}/horse-gallop")
else()
  set(cycles_gallop_frames "")
endif()
famc_add_test(test_cycles
  SOURCES test_cycles.cpp
  LIBS famc_cycles famc_rtl famc_hls_fast famc_enc famc_dec famc_io
  LABELS cycles)
target_include_directories(test_cycles PRIVATE ${PROJECT_SOURCE_DIR}/tests/hls ${PROJECT_SOURCE_DIR}/bench)  # tiling.h
target_link_libraries(test_cycles PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(test_cycles PRIVATE -Wno-conversion)
target_compile_definitions(test_cycles PRIVATE
  FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
  FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
  FAMC_EXCERPT_FRAMES="${cycles_excerpt_frames}"
  FAMC_GALLOP_FRAMES="${cycles_gallop_frames}")
