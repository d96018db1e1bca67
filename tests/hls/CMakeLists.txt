# The HLS model (hls/) against the golden C model (label hls): the plain C++ model in both type builds
# (SystemC datatypes, <cstdint>) and the SystemC simulation. Built only when hls/ is (SystemC found).
if(NOT TARGET famc_hls)
  return()
endif()

foreach(variant scdt stdint)
  if(variant STREQUAL "scdt")
    set(lib famc_hls)
  else()
    set(lib famc_hls_fast)
  endif()
  famc_add_test(test_hls_model_${variant}
    SOURCES test_hls_model.cpp
    LIBS ${lib} famc_enc famc_dec famc_vectors
    LABELS hls)
  target_compile_definitions(test_hls_model_${variant} PRIVATE FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
                                                               FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                                               FAMC_HLS_DIR="${PROJECT_SOURCE_DIR}/hls")
  target_link_libraries(test_hls_model_${variant} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(test_hls_model_${variant} PRIVATE -Wno-conversion)
endforeach()

famc_add_test(test_hls_systemc
  SOURCES test_hls_systemc.cpp
  LIBS famc_hls_fast famc_enc famc_dec
  LABELS hls)
target_compile_definitions(test_hls_systemc PRIVATE
  FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
  FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
  FAMC_HLS_SC="$<TARGET_FILE:famc_hls_sc>"
  FAMC_HLS_RUN="$<TARGET_FILE:famc_hls_run>"
  FAMC_CLI="$<TARGET_FILE:famc>"
  FAMC_HLS_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/systemc_work")
target_link_libraries(test_hls_systemc PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_hls_systemc famc_hls_sc famc_hls_run famc)
