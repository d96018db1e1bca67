# decoder_flags_reject_floating_point: the fixed-point decoder's compile flags (FLAGS) compile an
# integer-only file (the control) and reject the same function written with a double, with the
# compiler's SSE message (any other compile error would not show that the flags reject floats).
# cmake -DCXX=... -DFLAGS="..." -DSRC=<this folder> -DOUT=<scratch folder> -P check.cmake
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${CXX} ${flags} -O2 -c ${SRC}/integer_only.cpp -o ${OUT}/integer_only.o
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the control integer_only.cpp does not compile with '${FLAGS}':\n${err}")
endif()
execute_process(COMMAND ${CXX} ${flags} -O2 -c ${SRC}/uses_float.cpp -o ${OUT}/uses_float.o
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "uses_float.cpp compiles with '${FLAGS}': the decoder's flags accept floating point")
endif()
if(NOT err MATCHES "SSE")
  message(FATAL_ERROR "uses_float.cpp fails with '${FLAGS}', but not for its floating point:\n${err}")
endif()
message(STATUS "the control compiles; the floating-point probe is rejected: ${err}")
