# The formal proofs of the RTL's assertions (scripts/formal, docs/robustness.md "Formal proofs"),
# label formal: each proof (a bounded check from the reset, an induction and PDR), and each deliberate bug
# (a mutant of the RTL) shown to make its proof fail. Skipped when yosys is absent (scripts/setup
# installs it). Tier slow: about 3 minutes on 2 cores.
find_program(FAMC_YOSYS yosys)
if(NOT FAMC_YOSYS)
  return()
endif()

# the proofs and the mutants, as the script lists them
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/formal --list OUTPUT_VARIABLE formal_list)
string(REGEX MATCH "proofs: ([^\n]*)" _ "${formal_list}")
separate_arguments(formal_proofs UNIX_COMMAND "${CMAKE_MATCH_1}")
string(REGEX MATCH "mutants: ([^\n]*)" _ "${formal_list}")
separate_arguments(formal_mutants UNIX_COMMAND "${CMAKE_MATCH_1}")

foreach(proof ${formal_proofs})
  add_test(NAME formal_${proof}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/formal --out ${CMAKE_CURRENT_BINARY_DIR}/${proof} ${proof})
  set_tests_properties(formal_${proof} PROPERTIES LABELS formal_slow TIMEOUT 900)
endforeach()

foreach(mutant ${formal_mutants})
  add_test(NAME formal_catches_${mutant}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/formal --out ${CMAKE_CURRENT_BINARY_DIR}/break --break ${mutant})
  set_tests_properties(formal_catches_${mutant} PROPERTIES LABELS formal_slow TIMEOUT 300)
endforeach()
