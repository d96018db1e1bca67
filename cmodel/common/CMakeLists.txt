# famc_common: the coding tools shared by the encoder and the golden decoder, so that the two cannot
# drift: CABAC tables, context models, the arithmetic decoding and encoding engines (writer and rate
# estimator), binarizations. Fixed point only (built with -mgeneral-regs-only on GCC/x86-64).
add_library(famc_common STATIC
  cabac_tables.cpp
  cabac_decoder.cpp
  cabac_decoder_ref.cpp
  cabac_encoder.cpp
  binarization.cpp
  idct.cpp
  skinning_prediction.cpp
  stream_format.cpp
  imesh_v2_coding.cpp
  range_coder.cpp
)
target_include_directories(famc_common PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_common PUBLIC famc_spec)
target_compile_options(famc_common PRIVATE ${FAMC_NO_FLOAT_FLAGS})
