# Every test is in one tier: quick (what `bash scripts/test --quick` runs: at most 5 minutes on 2
# cores after a build) or slow (synthesis, the real sequences and the long sweeps); CI's
# `bash scripts/test` runs both. A test's one label is AREA_TIER (codec_quick, rtl_slow, ...), so that
# `ctest -L codec` selects an area and `ctest -L _quick` a tier (ctest matches labels by regular
# expression; one label, because gtest_discover_tests of CMake 3.25 cannot give a test a list of
# labels). famc_slow_cases lists, per GoogleTest executable, the gtest filter of its slow cases (* for
# all of them); its other cases are quick. Tests that are not GoogleTest executables write their
# AREA_TIER label themselves.
set(famc_slow_cases
  # the real sequences of ../shared/data, whole (minutes of encoding each)
  "test_codec_real=*"
  "test_imesh_v2=Shared/ImeshV2Real.*"
  "test_cycles=Cycles.TwentyRandomConfigurationsTakeTheRtlsCycles:CyclesLevel2.*:CyclesLevel2Axi.*:CyclesMemory.EveryStream*:CyclesMemory.Random*"
  # every stream of the suite through the X-randomised RTL under 20 seeds
  "test_rtl_xrand=RtlXrand.Every*"
  # every truncated prefix, the bit flips and every stream's phases through the RTL: quick in the
  # standard configuration
  "test_rtl=Ci/RtlConfig.EveryTruncatedPrefixEndsLikeTheHlsModel/minimal:Ci/RtlConfig.EveryTruncatedPrefixEndsLikeTheHlsModel/fast:Ci/RtlConfig.BitFlipsAndByteReplacementsEndLikeTheHlsModel/minimal:Ci/RtlConfig.BitFlipsAndByteReplacementsEndLikeTheHlsModel/fast:Ci/RtlConfig.EveryPhaseAndFrameTakesFamcCyclesCycles/minimal:Ci/RtlConfig.EveryPhaseAndFrameTakesFamcCyclesCycles/fast")

# famc_add_test(NAME SOURCES ... LIBS ... LABELS AREA): one GoogleTest executable, registered with ctest.
function(famc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  list(LENGTH T_LABELS n_labels)
  if(NOT n_labels EQUAL 1)
    message(FATAL_ERROR "famc_add_test(${name}): give exactly one LABELS area (its tier is added)")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  # The committed test corpus (test_corpus.h).
  target_compile_definitions(${name} PRIVATE FAMC_CORPUS_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                             FAMC_CORPUS_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")
  set(slow "")
  foreach(entry ${famc_slow_cases})
    if(entry MATCHES "^${name}=(.*)$")
      set(slow ${CMAKE_MATCH_1})
    endif()
  endforeach()
  if(slow STREQUAL "")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABELS}_quick)
  elseif(slow STREQUAL "*")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABELS}_slow)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow}" PROPERTIES LABELS ${T_LABELS}_slow)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow}" PROPERTIES LABELS ${T_LABELS}_quick)
  endif()
endfunction()

foreach(dir spec common dec enc io codec cli vectors hls rtl cycles formal mpeg)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The decoder is fixed point only: the flags famc_common and famc_dec are built with must reject a
# floating-point operation, and accept the same function in fixed point (float_probe/check.cmake).
if(FAMC_NO_FLOAT_FLAGS)
  add_test(NAME decoder_flags_reject_floating_point
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${FAMC_NO_FLOAT_FLAGS}"
                   -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/float_probe -DOUT=${CMAKE_CURRENT_BINARY_DIR}/float_probe
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/float_probe/check.cmake)
  set_tests_properties(decoder_flags_reject_floating_point PROPERTIES LABELS codec_quick)
endif()

# Every test is in exactly one tier (tiers_check.cmake: the quick and slow lists against the whole).
add_test(NAME every_test_has_one_tier
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DDIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tiers_check.cmake)
set_tests_properties(every_test_has_one_tier PROPERTIES LABELS spec_quick)
