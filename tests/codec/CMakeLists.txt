# test_cli: runs the built famc tool on a small synthetic animation (every subcommand, the exit codes,
# no output left behind on error). test_codec: the codec library against the encoder.
famc_add_test(test_cli SOURCES test_cli.cpp LIBS famc_io LABELS codec)
target_compile_definitions(test_cli PRIVATE FAMC_CLI="$<TARGET_FILE:famc>"
                                           FAMC_FROZEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/frozen")
add_dependencies(test_cli famc)

famc_add_test(test_codec SOURCES test_codec.cpp LIBS famc_codec famc_enc LABELS codec)

# The encoder against the golden decoder on synthetic and real sequences, frozen streams, and stream
# robustness (label robustness: also run under ASan/UBSan by scripts/test).
famc_unpack_sequence(chicken chicken_dir)
famc_unpack_sequence(cow cow_dir)
famc_unpack_sequence(dance dance_dir)
famc_unpack_sequence(horse-gallop gallop_dir)
famc_unpack_sequence(horse-collapse collapse_dir)

famc_add_test(test_codec_synthetic
  SOURCES test_codec_synthetic.cpp test_idct.cpp
  LIBS famc_enc famc_dec
  LABELS codec)

# The folders of frame files inside the archives (empty when absent: the tests then skip).
set(real_defs "")
foreach(pair "CHICKEN;chicken_dir;chickenCrossing" "COW;cow_dir;pcow" "DANCE;dance_dir;pdance"
             "GALLOP;gallop_dir;horse-gallop" "COLLAPSE;collapse_dir;horse-collapse")
  list(GET pair 0 macro)
  list(GET pair 1 var)
  list(GET pair 2 sub)
  if(${var})
    list(APPEND real_defs "FAMC_${macro}_FRAMES=\"${${var}}/${sub}\"")
  else()
    list(APPEND real_defs "FAMC_${macro}_FRAMES=\"\"")
  endif()
endforeach()
famc_add_test(test_codec_real
  SOURCES test_codec_real.cpp
  LIBS famc_enc famc_codec
  LABELS codec)
target_compile_definitions(test_codec_real PRIVATE ${real_defs})

famc_add_test(test_stream_robustness
  SOURCES test_stream_robustness.cpp
  LIBS famc_enc famc_dec
  LABELS robustness)

# Degenerate and malformed encoder input (one vertex, no faces, duplicate vertices, zero-area faces,
# zero bounding box, huge/tiny/non-finite coordinates, bad indices and vertex counts): a valid
# stream that decodes within the quantisation bound, or std::invalid_argument naming the problem.
# Label robustness: also run under ASan/UBSan by scripts/test.
famc_add_test(test_degenerate
  SOURCES test_degenerate.cpp
  LIBS famc_enc famc_codec
  LABELS robustness)

famc_unpack_excerpt(excerpt_frames)
famc_add_test(test_frozen
  SOURCES test_frozen.cpp
  LIBS famc_enc famc_dec famc_io
  LABELS codec)
target_compile_definitions(test_frozen PRIVATE FAMC_FROZEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/frozen"
                                               FAMC_EXCERPT_FRAMES="${excerpt_frames}")

# The golden decoder's memory under an address-space cap (docs/bitstream.md, "Decoder memory").
famc_add_test(test_memory_cap SOURCES test_memory_cap.cpp LIBS famc_vectors famc_dec LABELS codec)
