# cmodel/dec: the golden decoder on the frozen streams of bitstream version 1, on damaged streams
# (label robustness: also run under ASan/UBSan by scripts/test), and under a memory cap.
famc_add_test(test_stream_robustness
  SOURCES test_stream_robustness.cpp
  LIBS famc_enc famc_dec
  LABELS robustness)

famc_unpack_excerpt(excerpt_frames)
famc_add_test(test_frozen
  SOURCES test_frozen.cpp
  LIBS famc_enc famc_dec famc_io
  LABELS codec)
target_compile_definitions(test_frozen PRIVATE FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
                                               FAMC_EXCERPT_FRAMES="${excerpt_frames}")

# The golden decoder's memory under an address-space cap (docs/bitstream.md, "Decoder memory").
famc_add_test(test_memory_cap SOURCES test_memory_cap.cpp LIBS famc_vectors famc_codec famc_dec LABELS codec)

# One decoding path (issue 11): the golden decoder's sources built a second time with every function
# instrumented (-finstrument-functions; GCC and Clang), so that test_one_path counts the functions the
# plain and the observed decode call. Left out of the instrumentation: the observation hooks
# (dec/trace.h, dec/decoder_observer.h) and the standard library.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(probe_sources "")
  foreach(lib famc_common famc_dec)
    get_target_property(lib_sources ${lib} SOURCES)
    get_target_property(lib_dir ${lib} SOURCE_DIR)
    list(TRANSFORM lib_sources PREPEND "${lib_dir}/")
    list(APPEND probe_sources ${lib_sources})
  endforeach()
  add_library(famc_dec_probe STATIC ${probe_sources})
  target_include_directories(famc_dec_probe PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
  target_link_libraries(famc_dec_probe PUBLIC famc_spec famc_dec_fast)
  target_compile_options(famc_dec_probe PRIVATE -finstrument-functions
                         -finstrument-functions-exclude-file-list=/usr/include,dec/trace.h,dec/decoder_observer.h)
  famc_add_test(test_one_path SOURCES test_one_path.cpp LIBS famc_dec_probe ${CMAKE_DL_LIBS} LABELS codec)
  target_compile_definitions(test_one_path PRIVATE FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                                   FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")
endif()
