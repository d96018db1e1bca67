# The famc RTL decoder (rtl_sim/, docs/rtl.md), verilated with Verilator into famc_rtl_run, the
# testbench the tests (tests/rtl, label rtl) and the demo use. Built when Verilator is found; its
# testbench reuses the HLS model's output collector and reports (hls/tb), so it needs hls/ as well.
if(NOT verilator_FOUND OR NOT TARGET famc_hls_fast)
  return()
endif()

# Packages first, then the modules (any order).
set(FAMC_RTL_SOURCES
  famc_spec_pkg.sv famc_tables_pkg.sv famc_pkg.sv
  famc_fifo.sv famc_ram.sv famc_out_reg.sv
  famc_cabac_engine.sv famc_ctx_ram.sv famc_binarizer.sv
  famc_stream_header.sv famc_section_framer.sv famc_imesh_section.sv famc_skinning_section.sv
  famc_segment_header.sv famc_dct_row.sv famc_parser.sv
  famc_delta.sv
  famc_cos_rom.sv famc_dequant.sv famc_idct.sv famc_dequant_idct.sv
  famc_skin_pred.sv famc_recon.sv
  famc_dec_top.sv)
list(TRANSFORM FAMC_RTL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(FAMC_RTL_SOURCES ${FAMC_RTL_SOURCES} PARENT_SCOPE)

# -Wall: the sources are lint-clean (tests/rtl checks it); --assert: the SystemVerilog assertions run.
set(FAMC_VERILATOR_ARGS -Wall --assert -O3 --x-assign fast --x-initial fast)

# The configurations: famc_dec_top's parameters (-G) per configuration; each is verilated into its
# own library famc_rtl_<name>, and famc_rtl (tb/, make_decoder) knows them all. "standard" is the
# HLS model's architecture (cycle-exact with famc_hls_run); "minimal" has every FIFO of depth 1.
set(FAMC_RTL_CONFIGS standard minimal)
set(FAMC_RTL_standard_PARAMS "")
set(FAMC_RTL_standard_DESCRIPTION "FIFO depths standard, 8 IDCT lanes")
set(FAMC_RTL_standard_TRACE ON)
set(FAMC_RTL_minimal_PARAMS -GDEPTH_BYTES=1 -GDEPTH_PARSE=1 -GDEPTH_LEVELS=1 -GDEPTH_SAMPLES=1 -GDEPTH_OUT=1)
set(FAMC_RTL_minimal_DESCRIPTION "every FIFO of depth 1, 8 IDCT lanes")
set(FAMC_RTL_minimal_TRACE OFF)

# scripts/rtl_coverage: the standard configuration with line and toggle coverage (configuration "coverage").
option(FAMC_RTL_COVERAGE "Also verilate the RTL with --coverage (scripts/rtl_coverage)" OFF)
if(FAMC_RTL_COVERAGE)
  list(APPEND FAMC_RTL_CONFIGS coverage)
  set(FAMC_RTL_coverage_PARAMS "")
  set(FAMC_RTL_coverage_DESCRIPTION "FIFO depths standard, 8 IDCT lanes, line and toggle coverage")
  set(FAMC_RTL_coverage_TRACE OFF)
  set(FAMC_RTL_coverage_COVERAGE ON)
endif()

# A decoder of your own behind the same harness (docs/rtl.md, "Your own RTL"): its sources and top
# module, with famc_dec_top's ports, become the configuration "user" (no probes: output, status and
# cycles only).
set(FAMC_RTL_USER_SOURCES "" CACHE STRING "SystemVerilog sources of your own decoder (a list), for famc_rtl_run --config user")
set(FAMC_RTL_USER_TOP "famc_dec_top" CACHE STRING "its top module (famc_dec_top's ports)")
if(FAMC_RTL_USER_SOURCES)
  list(APPEND FAMC_RTL_CONFIGS user)
  set(FAMC_RTL_user_PARAMS "")
  set(FAMC_RTL_user_DESCRIPTION "${FAMC_RTL_USER_TOP} from FAMC_RTL_USER_SOURCES")
  set(FAMC_RTL_user_TRACE ON)
  set(FAMC_RTL_user_PROBES OFF)
  set(FAMC_RTL_user_SOURCES ${FAMC_RTL_USER_SOURCES})
  set(FAMC_RTL_user_TOP ${FAMC_RTL_USER_TOP})
endif()

set(registry_decls "")
set(registry_names "")
set(registry_makes "")
foreach(cfg IN LISTS FAMC_RTL_CONFIGS)
  set(FAMC_RTL_CFG ${cfg})
  set(FAMC_RTL_PREFIX famc_${cfg})
  set(FAMC_RTL_DESCRIPTION "${FAMC_RTL_${cfg}_DESCRIPTION}")
  set(FAMC_RTL_PROBES true)
  set(cfg_sources ${FAMC_RTL_SOURCES})
  set(cfg_top famc_dec_top)
  set(cfg_lint_args ${FAMC_VERILATOR_ARGS})
  if(DEFINED FAMC_RTL_${cfg}_PROBES AND NOT FAMC_RTL_${cfg}_PROBES)
    set(FAMC_RTL_PROBES false)
    set(cfg_sources ${FAMC_RTL_${cfg}_SOURCES})
    set(cfg_top ${FAMC_RTL_${cfg}_TOP})
    set(cfg_lint_args --assert -O3 --x-assign fast --x-initial fast)  # your code, your lint rules
  endif()
  if(FAMC_RTL_${cfg}_TRACE)
    set(FAMC_RTL_TRACE true)
    set(trace_arg TRACE_FST)
  else()
    set(FAMC_RTL_TRACE false)
    set(trace_arg "")
  endif()
  set(coverage_arg "")
  if(FAMC_RTL_${cfg}_COVERAGE)
    set(coverage_arg COVERAGE)
  endif()
  configure_file(tb/famc_rtl_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_config_${cfg}.cpp @ONLY)
  add_library(famc_rtl_${cfg} STATIC ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_config_${cfg}.cpp)
  target_include_directories(famc_rtl_${cfg} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tb)
  target_link_libraries(famc_rtl_${cfg} PUBLIC famc_hls_fast famc_dec)
  target_compile_options(famc_rtl_${cfg} PRIVATE -Wno-conversion -Wno-shadow -Wno-unused-parameter)
  verilate(famc_rtl_${cfg}
    SOURCES ${cfg_sources}
    PREFIX V${FAMC_RTL_PREFIX}
    TOP_MODULE ${cfg_top}
    ${trace_arg} ${coverage_arg}
    VERILATOR_ARGS ${cfg_lint_args} ${FAMC_RTL_${cfg}_PARAMS}
    OPT_FAST -O2
    OPT_SLOW -O1)
  string(APPEND registry_decls "std::unique_ptr<Decoder> make_decoder_${cfg}();\n")
  string(APPEND registry_names "\"${cfg}\", ")
  string(APPEND registry_makes "  if (name == \"${cfg}\") return make_decoder_${cfg}();\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_configs.cpp.tmp
"// Generated by rtl_sim/CMakeLists.txt: the RTL configurations of this build.
#include \"famc_rtl_decoder.h\"

namespace famc_rtl {

${registry_decls}
std::vector<std::string> configuration_names() { return {${registry_names}}; }

std::unique_ptr<Decoder> make_decoder(const std::string& name) {
${registry_makes}  return nullptr;
}

}  // namespace famc_rtl
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_configs.cpp.tmp ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_configs.cpp COPYONLY)

# famc_rtl: every configuration behind make_decoder (tb/famc_rtl_decoder.h).
add_library(famc_rtl STATIC ${CMAKE_CURRENT_BINARY_DIR}/famc_rtl_configs.cpp)
target_include_directories(famc_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tb)
foreach(cfg IN LISTS FAMC_RTL_CONFIGS)
  target_link_libraries(famc_rtl PUBLIC famc_rtl_${cfg})
endforeach()

add_executable(famc_rtl_run tb/famc_rtl_run.cpp)
target_link_libraries(famc_rtl_run PRIVATE famc_rtl famc_vectors)
