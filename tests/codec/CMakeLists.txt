# cmodel/codec: the codec library against the encoder, on synthetic and real sequences.
famc_add_test(test_codec SOURCES test_codec.cpp LIBS famc_codec famc_enc LABELS codec)
# The segment-parallel decode against decode_stream on the suite, the frozen streams and damage.
famc_add_test(test_parallel_decode SOURCES test_parallel_decode.cpp LIBS famc_codec famc_vectors LABELS codec)
target_compile_definitions(test_parallel_decode PRIVATE FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                                        FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")
# famc decode's output files (codec/output_files.h) against the io writers, byte for byte.
famc_add_test(test_output_files SOURCES test_output_files.cpp LIBS famc_codec famc_enc LABELS codec)
target_compile_definitions(test_output_files PRIVATE FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen")

famc_unpack_sequence(chicken chicken_dir)
famc_unpack_sequence(cow cow_dir)
famc_unpack_sequence(dance dance_dir)
famc_unpack_sequence(horse-gallop gallop_dir)
famc_unpack_sequence(horse-collapse collapse_dir)

famc_add_test(test_codec_synthetic
  SOURCES test_codec_synthetic.cpp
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

# The version 2 I mesh: crafted and random meshes, the excerpt, truncation, bit flips, frozen version 2
# streams; its ImeshV2Real cases (the shared sequences) are slow.
famc_unpack_excerpt(v2_excerpt_frames)
famc_add_test(test_imesh_v2 SOURCES test_imesh_v2.cpp LIBS famc_enc famc_codec LABELS codec)
target_compile_definitions(test_imesh_v2 PRIVATE ${real_defs} FAMC_EXCERPT_FRAMES="${v2_excerpt_frames}"
                                                 FAMC_FROZEN_V2_DIR="${CMAKE_CURRENT_SOURCE_DIR}/frozen_v2")
# The fast reconstruction kernels (dec/recon_kernel.h) against the reference kernels: random inputs and
# every vector and frozen stream.
famc_add_test(test_recon_kernels SOURCES test_recon_kernels.cpp LIBS famc_dec LABELS codec)
target_compile_definitions(test_recon_kernels PRIVATE FAMC_FROZEN_V2_DIR="${CMAKE_CURRENT_SOURCE_DIR}/frozen_v2")
