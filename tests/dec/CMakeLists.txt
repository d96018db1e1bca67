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
famc_add_test(test_memory_cap SOURCES test_memory_cap.cpp LIBS famc_vectors famc_dec LABELS codec)
