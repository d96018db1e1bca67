# The famc RTL decoder (rtl_sim/, docs/rtl.md), verilated with Verilator into famc_rtl_run, the
# testbench the tests (tests/rtl, label rtl) and the demo use. Built when Verilator is found; its
# testbench reuses the HLS model's output collector and reports (hls/tb), so it needs hls/ as well.
if(NOT verilator_FOUND OR NOT TARGET famc_hls_fast)
  return()
endif()

# The assertion macros and the packages first, then the modules (any order).
set(FAMC_RTL_SOURCES
  famc_assert.svh famc_spec_pkg.sv famc_tables_pkg.sv famc_pkg.sv
  famc_fifo.sv famc_ram.sv famc_out_reg.sv
  famc_bypass_bin.sv famc_cabac_engine.sv famc_ctx_ram.sv famc_elem_step.sv famc_binarizer.sv
  famc_stream_header.sv famc_section_framer.sv famc_imesh_section.sv famc_skinning_section.sv
  famc_segment_header.sv famc_dct_row.sv famc_parser.sv
  famc_delta.sv
  famc_dequant.sv famc_idct.sv famc_dequant_idct.sv
  famc_skin_pred.sv famc_recon.sv
  famc_axi_rd_stream.sv famc_axi_wr_stream.sv famc_rr_pick.sv famc_axi_port.sv
  famc_dec_top.sv famc_dec_fixed.sv)
list(TRANSFORM FAMC_RTL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(FAMC_RTL_SOURCES ${FAMC_RTL_SOURCES} PARENT_SCOPE)
# The testbench's probes (probes/, docs/rtl.md "Probes"): modules bound into the design's modules that
# read their signals for the dumps, the counters and the phases; the phase probe first (they use it).
set(FAMC_RTL_PROBE_SOURCES
  famc_phase_probe.sv famc_fifo_probe.sv famc_parser_probe.sv famc_binarizer_probe.sv famc_delta_probe.sv
  famc_dequant_idct_probe.sv famc_recon_probe.sv famc_syntax_probe.sv)
list(TRANSFORM FAMC_RTL_PROBE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/probes/)
set(FAMC_RTL_PROBE_SOURCES ${FAMC_RTL_PROBE_SOURCES} PARENT_SCOPE)

# -Wall: the sources are lint-clean (tests/rtl checks it); --assert: the SystemVerilog assertions run.
set(FAMC_VERILATOR_ARGS -Wall --assert -O3 --x-assign fast --x-initial fast)

# The hardware: famc_dec_top's parameters, the most of each knob (cmodel/cycles/arch_config.h); a run
# chooses its configuration within them through the cfg_*_i inputs (famc_rtl_run --config, tests).
set(FAMC_RTL_HW_BYPASS_BINS 3 CACHE STRING "RTL hardware: the most bypass bins per cycle (0 .. 3)")
set(FAMC_RTL_HW_IDCT_LANES 32 CACHE STRING "RTL hardware: IDCT multiply-accumulate lanes (a power of two <= 64)")
set(FAMC_RTL_HW_DEPTH_BYTES 16 CACHE STRING "RTL hardware: input FIFO depth")
set(FAMC_RTL_HW_DEPTH_PARSE 64 CACHE STRING "RTL hardware: parser -> delta FIFO depth")
set(FAMC_RTL_HW_DEPTH_LEVELS 128 CACHE STRING "RTL hardware: delta -> dequant_idct FIFO depth")
set(FAMC_RTL_HW_DEPTH_SAMPLES 128 CACHE STRING "RTL hardware: dequant_idct -> recon FIFO depth")
set(FAMC_RTL_HW_DEPTH_OUT 16 CACHE STRING "RTL hardware: output FIFO depth")
set(FAMC_RTL_HW_PARAMS
  -GBYPASS_BINS=${FAMC_RTL_HW_BYPASS_BINS} -GIDCT_LANES=${FAMC_RTL_HW_IDCT_LANES}
  -GDEPTH_BYTES=${FAMC_RTL_HW_DEPTH_BYTES} -GDEPTH_PARSE=${FAMC_RTL_HW_DEPTH_PARSE}
  -GDEPTH_LEVELS=${FAMC_RTL_HW_DEPTH_LEVELS} -GDEPTH_SAMPLES=${FAMC_RTL_HW_DEPTH_SAMPLES}
  -GDEPTH_OUT=${FAMC_RTL_HW_DEPTH_OUT})
set(hw_description "up to ${FAMC_RTL_HW_BYPASS_BINS} bypass bins per cycle, ${FAMC_RTL_HW_IDCT_LANES} IDCT lanes, FIFO depths ${FAMC_RTL_HW_DEPTH_BYTES} ${FAMC_RTL_HW_DEPTH_PARSE} ${FAMC_RTL_HW_DEPTH_LEVELS} ${FAMC_RTL_HW_DEPTH_SAMPLES} ${FAMC_RTL_HW_DEPTH_OUT}")

# The builds: each is verilated into its own library famc_rtl_<name>, and famc_rtl (tb/,
# make_decoder) knows them all. "famc" is the decoder of rtl_sim/ with FST tracing.
set(FAMC_RTL_BUILDS famc)
set(FAMC_RTL_famc_DESCRIPTION "${hw_description}")
set(FAMC_RTL_famc_TRACE ON)

# The same decoder at hardware level 2 of spec/profile.def (famc_dec_top's LEVEL; docs/rtl.md, "Levels"):
# every counter sized for a million vertices and the per-vertex memories on chip, also sized so
# (VERTICES_ON_CHIP; build "level2", no tracing; its tests: tests/cycles, CyclesLevel2, which
# famc cycles --level 2 models cycle for cycle). scripts/test turns it on.
option(FAMC_RTL_LEVEL2 "Also verilate the RTL at hardware level 2 (level2, level2_axi, level2_axi128)" OFF)
# The level-2 decoder with its per-vertex state in the external memory behind the AXI4 port
# (docs/memory.md; build "level2_axi", 64-bit port, answered by the testbench's memory model
# tb/famc_axi_mem.h): alone for the demo, with the others under FAMC_RTL_LEVEL2.
option(FAMC_RTL_LEVEL2_AXI "Also verilate the level-2 decoder with external memory (level2_axi)" OFF)
if(FAMC_RTL_LEVEL2)
  list(APPEND FAMC_RTL_BUILDS level2)
  set(FAMC_RTL_level2_DESCRIPTION "${hw_description}, per-vertex memories on chip")
  set(FAMC_RTL_level2_TRACE OFF)
  set(FAMC_RTL_level2_LEVEL 2)
  set(FAMC_RTL_level2_PARAMS -GVERTICES_ON_CHIP=1'b1)
endif()
if(FAMC_RTL_LEVEL2 OR FAMC_RTL_LEVEL2_AXI)
  list(APPEND FAMC_RTL_BUILDS level2_axi)
  set(FAMC_RTL_level2_axi_DESCRIPTION "${hw_description}, per-vertex state in external memory (AXI4, 64 bits)")
  set(FAMC_RTL_level2_axi_TRACE OFF)
  set(FAMC_RTL_level2_axi_LEVEL 2)
  set(FAMC_RTL_level2_axi_PARAMS -GVERTICES_ON_CHIP=1'b0 -GMEM_DATA_W=64)
endif()
if(FAMC_RTL_LEVEL2)  # the same with a 128-bit port
  list(APPEND FAMC_RTL_BUILDS level2_axi128)
  set(FAMC_RTL_level2_axi128_DESCRIPTION "${hw_description}, per-vertex state in external memory (AXI4, 128 bits)")
  set(FAMC_RTL_level2_axi128_TRACE OFF)
  set(FAMC_RTL_level2_axi128_LEVEL 2)
  set(FAMC_RTL_level2_axi128_PARAMS -GVERTICES_ON_CHIP=1'b0 -GMEM_DATA_W=128)
endif()

# scripts/rtl_coverage: the same decoder with line and toggle coverage (build "coverage").
option(FAMC_RTL_COVERAGE "Also verilate the RTL with --coverage (scripts/rtl_coverage)" OFF)
if(FAMC_RTL_COVERAGE)
  list(APPEND FAMC_RTL_BUILDS coverage)
  set(FAMC_RTL_coverage_DESCRIPTION "${hw_description}, line and toggle coverage")
  set(FAMC_RTL_coverage_TRACE OFF)
  set(FAMC_RTL_coverage_COVERAGE ON)
endif()

# The same decoder with every X random (build "xrand"; docs/robustness.md, "X-randomised RTL"):
# registers and memories start from seeded random values and each X assignment draws one, so that a
# register read before it is written or a missing reset changes the output or the cycles
# (famc_rtl_run --build xrand --x-seed S; tests/rtl/test_rtl_xrand.cpp). scripts/test turns it on.
option(FAMC_RTL_XRAND "Also verilate the RTL with --x-assign unique --x-initial unique" OFF)
set(FAMC_RTL_XRAND_ARGS --x-assign unique --x-initial unique)
set(FAMC_RTL_XRAND_ARGS ${FAMC_RTL_XRAND_ARGS} PARENT_SCOPE)
if(FAMC_RTL_XRAND)
  list(APPEND FAMC_RTL_BUILDS xrand)
  set(FAMC_RTL_xrand_DESCRIPTION "${hw_description}, X random (--x-assign unique --x-initial unique)")
  set(FAMC_RTL_xrand_TRACE OFF)
  set(FAMC_RTL_xrand_XRAND ON)
endif()

# A decoder of your own behind the same harness (docs/rtl.md, "Your own RTL"): its sources and top
# module, with famc_dec_top's ports less the cfg_*_i inputs (famc_dec_fixed's), become the build
# "user" (no probes: output, status and cycles only; the standard configuration).
set(FAMC_RTL_USER_SOURCES "" CACHE STRING "SystemVerilog sources of your own decoder (a list), for famc_rtl_run --build user")
set(FAMC_RTL_USER_TOP "famc_dec_fixed" CACHE STRING "its top module (famc_dec_fixed's ports)")
if(FAMC_RTL_USER_SOURCES)
  list(APPEND FAMC_RTL_BUILDS user)
  set(FAMC_RTL_user_DESCRIPTION "${FAMC_RTL_USER_TOP} from FAMC_RTL_USER_SOURCES")
  set(FAMC_RTL_user_TRACE ON)
  set(FAMC_RTL_user_PROBES OFF)
  set(FAMC_RTL_user_SOURCES ${FAMC_RTL_USER_SOURCES})
  set(FAMC_RTL_user_TOP ${FAMC_RTL_USER_TOP})
endif()

set(registry_decls "")
set(registry_names "")
set(registry_makes "")
foreach(build IN LISTS FAMC_RTL_BUILDS)
  set(FAMC_RTL_BUILD ${build})
  set(FAMC_RTL_PREFIX famc_${build})
  set(FAMC_RTL_DESCRIPTION "${FAMC_RTL_${build}_DESCRIPTION}")
  set(FAMC_RTL_PROBES true)
  set(build_sources ${FAMC_RTL_SOURCES} ${FAMC_RTL_PROBE_SOURCES})
  set(build_top famc_dec_top)
  set(build_args ${FAMC_VERILATOR_ARGS} ${FAMC_RTL_HW_PARAMS})
  set(FAMC_RTL_LEVEL famc::profile::decoder_level::rtl)  # famc_dec_top's default LEVEL
  if(DEFINED FAMC_RTL_${build}_LEVEL)
    list(APPEND build_args -GLEVEL=${FAMC_RTL_${build}_LEVEL})
    set(FAMC_RTL_LEVEL ${FAMC_RTL_${build}_LEVEL})
  endif()
  list(APPEND build_args ${FAMC_RTL_${build}_PARAMS})
  # VERTICES_ON_CHIP as the build has it (its PARAMS, else the level's vertex_memory): the testbench
  # checks that an on-chip build leaves the m_axi_* port idle
  set(FAMC_RTL_VERTICES_ON_CHIP
      "famc::profile::level(${FAMC_RTL_LEVEL}).vertex_memory == famc::profile::VertexMemory::on_chip")
  if("${FAMC_RTL_${build}_PARAMS}" MATCHES "VERTICES_ON_CHIP=1'b([01])")
    set(FAMC_RTL_VERTICES_ON_CHIP false)
    if(CMAKE_MATCH_1)
      set(FAMC_RTL_VERTICES_ON_CHIP true)
    endif()
  endif()
  if(DEFINED FAMC_RTL_${build}_PROBES AND NOT FAMC_RTL_${build}_PROBES)
    set(FAMC_RTL_PROBES false)
    set(build_sources ${FAMC_RTL_${build}_SOURCES})
    set(build_top ${FAMC_RTL_${build}_TOP})
    set(build_args --assert -O3 --x-assign fast --x-initial fast)  # your code, your lint rules
  endif()
  if(FAMC_RTL_${build}_XRAND)
    list(REMOVE_ITEM build_args --x-assign --x-initial fast)
    list(APPEND build_args ${FAMC_RTL_XRAND_ARGS})
  endif()
  if(FAMC_RTL_${build}_TRACE)
    set(FAMC_RTL_TRACE true)
    set(trace_arg TRACE_FST)
  else()
    set(FAMC_RTL_TRACE false)
    set(trace_arg "")
  endif()
  set(coverage_arg "")
  if(FAMC_RTL_${build}_COVERAGE)
    set(coverage_arg COVERAGE)
  endif()
  if(NOT FAMC_RTL_PROBES)  # the hardware is the standard configuration's
    foreach(knob BYPASS_BINS IDCT_LANES DEPTH_BYTES DEPTH_PARSE DEPTH_LEVELS DEPTH_SAMPLES DEPTH_OUT)
      set(saved_${knob} ${FAMC_RTL_HW_${knob}})
    endforeach()
    set(FAMC_RTL_HW_BYPASS_BINS 0)
    set(FAMC_RTL_HW_IDCT_LANES 8)
    set(FAMC_RTL_HW_DEPTH_BYTES 4)
    set(FAMC_RTL_HW_DEPTH_PARSE 32)
    set(FAMC_RTL_HW_DEPTH_LEVELS 64)
    set(FAMC_RTL_HW_DEPTH_SAMPLES 64)
    set(FAMC_RTL_HW_DEPTH_OUT 4)
  endif()
  configure_file(tb/famc_rtl_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_config_${build}.cpp @ONLY)
  if(NOT FAMC_RTL_PROBES)
    foreach(knob BYPASS_BINS IDCT_LANES DEPTH_BYTES DEPTH_PARSE DEPTH_LEVELS DEPTH_SAMPLES DEPTH_OUT)
      set(FAMC_RTL_HW_${knob} ${saved_${knob}})
    endforeach()
  endif()
  add_library(famc_rtl_${build} STATIC ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_config_${build}.cpp)
  target_include_directories(famc_rtl_${build} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tb)
  target_link_libraries(famc_rtl_${build} PUBLIC famc_hls_fast famc_dec famc_cycles)
  target_compile_options(famc_rtl_${build} PRIVATE -Wno-conversion -Wno-shadow -Wno-unused-parameter)
  # Verilator's list of what an earlier run read (its V<prefix>.cmake) can name a source that is gone, on
  # which the configure step fails: the list is dropped then, and the build verilates afresh.
  set(verilated_list ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/famc_rtl_${build}.dir/V${FAMC_RTL_PREFIX}.dir/V${FAMC_RTL_PREFIX}.cmake)
  if(EXISTS ${verilated_list})
    file(STRINGS ${verilated_list} verilated_deps REGEX "^set\\(V${FAMC_RTL_PREFIX}_DEPS ")
    string(REGEX MATCHALL "\"[^\"]+\"" verilated_deps "${verilated_deps}")
    foreach(dep IN LISTS verilated_deps)
      string(REPLACE "\"" "" dep ${dep})
      if(NOT EXISTS ${dep})
        file(REMOVE ${verilated_list})
        break()
      endif()
    endforeach()
  endif()
  verilate(famc_rtl_${build}
    SOURCES ${build_sources}
    PREFIX V${FAMC_RTL_PREFIX}
    TOP_MODULE ${build_top}
    ${trace_arg} ${coverage_arg}
    VERILATOR_ARGS ${build_args}
    OPT_FAST -O2
    OPT_SLOW -O1)
  string(APPEND registry_decls "std::unique_ptr<Decoder> make_decoder_${build}();\n")
  string(APPEND registry_names "\"${build}\", ")
  string(APPEND registry_makes "  if (name == \"${build}\") return make_decoder_${build}();\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_builds.cpp.tmp
"// Generated by rtl_sim/CMakeLists.txt: the RTL builds of this build tree.
#include \"famc_rtl_decoder.h\"

namespace famc_rtl {

${registry_decls}
std::vector<std::string> build_names() { return {${registry_names}}; }

std::unique_ptr<Decoder> make_decoder(const std::string& name) {
${registry_makes}  return nullptr;
}

}  // namespace famc_rtl
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_builds.cpp.tmp ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_builds.cpp COPYONLY)

# famc_rtl: every build behind make_decoder (tb/famc_rtl_decoder.h).
add_library(famc_rtl STATIC ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_builds.cpp)
target_include_directories(famc_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tb)
foreach(build IN LISTS FAMC_RTL_BUILDS)
  target_link_libraries(famc_rtl PUBLIC famc_rtl_${build})
endforeach()

add_executable(famc_rtl_run tb/famc_rtl_run.cpp)
target_link_libraries(famc_rtl_run PRIVATE famc_rtl famc_vectors)

# famc_rtl_fuzz: the long differential run of the RTL against the C model and the HLS model on mutated
# streams (scripts/fuzz --rtl SECONDS; docs/robustness.md, "RTL differential run"). It shares the
# tests' helpers (tests/hls/hls_test_util.h: the C model's decode, expected_code, first_divergence).
add_executable(famc_rtl_fuzz tb/famc_rtl_fuzz.cpp)
target_link_libraries(famc_rtl_fuzz PRIVATE famc_rtl famc_hls_fast famc_dec famc_enc)
target_include_directories(famc_rtl_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests/hls ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(famc_rtl_fuzz PRIVATE FAMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FAMC_CORPUS_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                           FAMC_CORPUS_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")
target_link_libraries(famc_rtl_fuzz PRIVATE nlohmann_json::nlohmann_json)
