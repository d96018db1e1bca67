# verilator --lint-only -Wall over SOURCES (packages first) at every hardware level: fails on any output. The
# sources' directory holds their includes (famc_profile.svh).
list(GET SOURCES 0 first_source)
get_filename_component(source_dir "${first_source}" DIRECTORY)
# Every hardware level of spec/profile.def (famc_dec_top's LEVEL), as the generated package counts them.
file(READ "${source_dir}/famc_profile.svh" profile_svh)
if(NOT profile_svh MATCHES "localparam int unsigned NUM_LEVELS = ([1-9][0-9]*)")
  message(FATAL_ERROR "famc_profile.svh names no hardware level (NUM_LEVELS)")
endif()
set(num_levels ${CMAKE_MATCH_1})
foreach(level RANGE 1 ${num_levels})
  execute_process(COMMAND ${VERILATOR} --lint-only -Wall -I${source_dir} --top-module famc_dec_top -GLEVEL=${level}
                          ${SOURCES}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "verilator --lint-only -Wall at LEVEL ${level} is not clean (exit ${rc}):\n${out}${err}")
  endif()
endforeach()
message(STATUS "verilator --lint-only -Wall: clean on famc_dec_top and every module below it at levels 1 .. ${num_levels}")
