# famc_motion: the encoder's motion model (segmentation, affine fits, skinning weights).
# famc_enc: the software encoder. Encoder only, so both may use floating point; the reconstruction
# uses famc_common's fixed-point code, the decoder's own.
add_library(famc_motion
  affine_fit.cpp
  parallel.cpp
  segmentation.cpp
  skinning.cpp
)
target_include_directories(famc_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(famc_motion PUBLIC Eigen3::Eigen Threads::Threads)

add_library(famc_enc
  dct_forward.cpp
  dct_array_encoder.cpp
  motion_model.cpp
  rate_distortion.cpp
  rdoq.cpp
  row_rate.cpp
  section_writer.cpp
  imesh_writer_v2.cpp
  segment_encoder.cpp
  target_quality.cpp
  encoder.cpp
)
target_link_libraries(famc_enc PUBLIC famc_motion famc_common famc_io famc_codec)
