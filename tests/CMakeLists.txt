# famc_add_test(NAME SOURCES ... LIBS ... [LABELS ...]): one GoogleTest executable, registered with ctest.
function(famc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(dir spec common dec enc io codec cli vectors hls rtl cycles formal)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The decoder is fixed point only: the flags famc_common and famc_dec are built with must reject a
# floating-point operation (the test passes when the probe fails to compile).
if(FAMC_NO_FLOAT_FLAGS)
  add_test(NAME decoder_flags_reject_floating_point
           COMMAND ${CMAKE_CXX_COMPILER} ${FAMC_NO_FLOAT_FLAGS} -O2 -c ${CMAKE_CURRENT_SOURCE_DIR}/no_float_probe.cpp
                   -o ${CMAKE_CURRENT_BINARY_DIR}/no_float_probe.o)
  set_tests_properties(decoder_flags_reject_floating_point PROPERTIES WILL_FAIL TRUE LABELS codec)
endif()
