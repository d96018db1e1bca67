# spec/: the tables of the specification that every tier uses (spec/README.md). famc_spec holds the
# names and texts; the numbers are header-only (famc_spec.h).
add_library(famc_spec STATIC famc_spec_text.cpp)
target_include_directories(famc_spec PUBLIC ${PROJECT_SOURCE_DIR})

# The files generated from the tables are committed (the RTL's package is read by Verilator and yosys
# straight from rtl_sim/, the docs by people); famc_spec_files rewrites them, and the test below fails
# when a committed copy differs from what the tables give.
add_executable(famc_spec_gen famc_spec_gen.cpp)
target_link_libraries(famc_spec_gen PRIVATE famc_spec famc_common)
# famc_pkg.sv is written from its template (a part of the tables in place of each @@name@@ line), with
# the assertion macros of famc_assert.svh at its head.
target_compile_definitions(famc_spec_gen PRIVATE FAMC_PKG_TEMPLATE="${PROJECT_SOURCE_DIR}/rtl_sim/famc_pkg.sv.in"
                                                 FAMC_ASSERT_MACROS="${PROJECT_SOURCE_DIR}/rtl_sim/famc_assert.svh")
set(famc_spec_sv ${PROJECT_SOURCE_DIR}/rtl_sim/famc_spec_pkg.sv)
set(famc_spec_sv-tables ${PROJECT_SOURCE_DIR}/rtl_sim/famc_tables_pkg.sv)
set(famc_spec_sv-pkg ${PROJECT_SOURCE_DIR}/rtl_sim/famc_pkg.sv)
set(famc_spec_hls-tables ${PROJECT_SOURCE_DIR}/hls/famc_hls_tables.h)
set(famc_spec_hls-tokens ${PROJECT_SOURCE_DIR}/hls/famc_hls_token_fields.h)
set(famc_spec_hls-token-layout ${PROJECT_SOURCE_DIR}/hls/famc_hls_token_layout.h)
set(famc_spec_hls-states ${PROJECT_SOURCE_DIR}/hls/famc_hls_parser_states.h)
set(famc_spec_markdown ${PROJECT_SOURCE_DIR}/docs/spec_tables.md)
set(spec_regen_commands "")
foreach(kind sv sv-tables sv-pkg hls-tables hls-tokens hls-token-layout hls-states markdown)
  set(file ${famc_spec_${kind}})
  get_filename_component(name ${file} NAME)
  list(APPEND spec_regen_commands COMMAND famc_spec_gen --${kind} ${file})
  set_property(GLOBAL APPEND PROPERTY FAMC_SPEC_GENERATED_FILES ${file})  # tests/spec: their numbers are not by hand
  add_test(NAME spec_generated_file_current.${name}
           COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:famc_spec_gen> -DFLAG=--${kind} -DCOMMITTED=${file}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
  set_tests_properties(spec_generated_file_current.${name} PROPERTIES LABELS spec_quick)
endforeach()
add_custom_target(famc_spec_files ${spec_regen_commands}
                  COMMENT "famc: regenerating rtl_sim/famc_spec_pkg.sv, famc_tables_pkg.sv, famc_pkg.sv, hls/famc_hls_tables.h, famc_hls_token_fields.h, famc_hls_token_layout.h, famc_hls_parser_states.h and docs/spec_tables.md")
