# The RTL decoder (rtl_sim/) against the HLS model and the golden C model, and its sources' lint
# (label rtl). Built when the RTL is (Verilator and SystemC found); the memory model's test always.

# The testbench's AXI4 memory model (rtl_sim/tb/famc_axi_mem.h, plain C++) against C++ masters.
famc_add_test(test_axi_mem SOURCES test_axi_mem.cpp LABELS rtl)
target_include_directories(test_axi_mem PRIVATE ${PROJECT_SOURCE_DIR}/rtl_sim/tb)

if(NOT TARGET famc_rtl)
  return()
endif()

famc_unpack_excerpt(rtl_excerpt_frames)
famc_add_test(test_rtl
  SOURCES test_rtl.cpp
  LIBS famc_rtl famc_hls_fast famc_enc famc_dec famc_vectors famc_io
  LABELS rtl)
target_include_directories(test_rtl PRIVATE ${PROJECT_SOURCE_DIR}/tests/hls)
target_link_libraries(test_rtl PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(test_rtl PRIVATE -Wno-conversion)
target_compile_definitions(test_rtl PRIVATE
  FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
  FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
  FAMC_EXCERPT_FRAMES="${rtl_excerpt_frames}"
  FAMC_RTL_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
  FAMC_CLI="$<TARGET_FILE:famc>"
  FAMC_RTL_RUN="$<TARGET_FILE:famc_rtl_run>"
  FAMC_RTL_FUZZ="$<TARGET_FILE:famc_rtl_fuzz>")
add_dependencies(test_rtl famc famc_rtl_run famc_rtl_fuzz)

# The RTL with the memory model on its m_axi_* port, and famc_rtl_run's --mem-* options.
famc_add_test(test_rtl_memory SOURCES test_rtl_memory.cpp LIBS famc_rtl famc_hls_fast famc_enc famc_dec LABELS rtl)
target_include_directories(test_rtl_memory PRIVATE ${PROJECT_SOURCE_DIR}/tests/hls)
target_compile_options(test_rtl_memory PRIVATE -Wno-conversion)
target_compile_definitions(test_rtl_memory PRIVATE FAMC_RTL_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
                                                   FAMC_RTL_RUN="$<TARGET_FILE:famc_rtl_run>")
add_dependencies(test_rtl_memory famc_rtl_run)

# The X-randomised build against the one started from zeros (rtl_sim/CMakeLists.txt, FAMC_RTL_XRAND;
# scripts/test turns it on), with its control: a never-reset register verilated with the same flags.
if(FAMC_RTL_XRAND)
  famc_add_test(test_rtl_xrand
    SOURCES test_rtl_xrand.cpp
    LIBS famc_rtl famc_hls_fast famc_dec
    LABELS rtl)
  target_include_directories(test_rtl_xrand PRIVATE ${PROJECT_SOURCE_DIR}/tests/hls)
  target_compile_options(test_rtl_xrand PRIVATE -Wno-conversion)
  verilate(test_rtl_xrand
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/xrand_probe.sv
    PREFIX Vxrand_probe
    TOP_MODULE xrand_probe
    VERILATOR_ARGS -Wall ${FAMC_RTL_XRAND_ARGS})
endif()

# verilator --lint-only -Wall on every source and the probes bound into them, as the design's own check:
# no warning at all (the waivers are in the sources, each with its reason; docs/rtl.md lists them).
add_test(NAME rtl_lint_clean
         COMMAND ${CMAKE_COMMAND} -DVERILATOR=${VERILATOR_BIN} "-DSOURCES=${FAMC_RTL_SOURCES};${FAMC_RTL_PROBE_SOURCES}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/lint.cmake)
set_tests_properties(rtl_lint_clean PROPERTIES LABELS rtl_quick)

# Every module and the top synthesise with yosys (scripts/synth --check: generic synth, the memories
# as black boxes). Skipped when yosys is absent (scripts/setup installs it).
find_program(FAMC_YOSYS yosys)
if(FAMC_YOSYS)
  add_test(NAME rtl_every_module_synthesises
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/synth --check --out ${CMAKE_CURRENT_BINARY_DIR}/synth_check)
  set_tests_properties(rtl_every_module_synthesises PROPERTIES LABELS rtl_slow TIMEOUT 3000)
endif()
