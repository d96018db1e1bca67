# Regenerates one file from the tables (GEN FLAG OUT) and compares it with the committed COMMITTED.
execute_process(COMMAND ${GEN} ${FLAG} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "famc_spec_gen ${FLAG} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} is not what spec/*.def give: run `cmake --build <build> --target famc_spec_files` "
                      "and commit the result (generated: ${OUT})")
endif()
