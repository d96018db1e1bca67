# verilator --lint-only -Wall over SOURCES (packages first): fails on any output. The sources'
# directory holds their includes (famc_profile.svh).
list(GET SOURCES 0 first_source)
get_filename_component(source_dir "${first_source}" DIRECTORY)
execute_process(COMMAND ${VERILATOR} --lint-only -Wall -I${source_dir} --top-module famc_dec_top ${SOURCES}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "verilator --lint-only -Wall is not clean (exit ${rc}):\n${out}${err}")
endif()
message(STATUS "verilator --lint-only -Wall: clean on famc_dec_top and every module below it")
