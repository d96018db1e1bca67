# famc_mpeg: the reader of the MPEG-4 AFX reference software's FAMC streams (docs/mpeg_reference.md),
# beside the famc decoder: it shares famc_common's CABAC engine and binarizations. The reference
# reconstruction is float, so this library is not built with famc_common's no-float flags; it is
# built without floating-point contraction, so that its float results are the reference decoder's.
add_library(famc_mpeg STATIC
  ref_stream.cpp
  ref_reconstruct.cpp
  ref_writer.cpp
  vrml_key_frame.cpp
)
target_include_directories(famc_mpeg PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_mpeg PUBLIC famc_common)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(ref_reconstruct.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
