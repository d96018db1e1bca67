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

add_executable(famc_rtl_run tb/famc_rtl_run.cpp)
target_include_directories(famc_rtl_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tb)
target_link_libraries(famc_rtl_run PRIVATE famc_hls_fast famc_vectors)
target_compile_options(famc_rtl_run PRIVATE -Wno-conversion -Wno-shadow -Wno-unused-parameter)
verilate(famc_rtl_run
  SOURCES ${FAMC_RTL_SOURCES}
  PREFIX Vfamc_dec_top
  TOP_MODULE famc_dec_top
  TRACE_FST
  VERILATOR_ARGS ${FAMC_VERILATOR_ARGS}
  OPT_FAST -O2
  OPT_SLOW -O1)
