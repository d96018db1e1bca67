# test_mpeg_ref: the reader of the MPEG-4 AFX reference software's streams (cmodel/mpeg) on the
# reference streams of ref_streams/ (made by the reference encoder, with the reference decoder's float32
# output: bench/mpeg_ref/make_vectors.sh): both reconstructions against that output, the syntax
# trace, the command line, and truncated / bit-flipped streams.
famc_add_test(test_mpeg_ref SOURCES test_mpeg_ref.cpp LIBS famc_mpeg LABELS mpeg)
target_compile_definitions(test_mpeg_ref PRIVATE FAMC_CLI="$<TARGET_FILE:famc>"
                                                 FAMC_MPEG_REF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/ref_streams")
add_dependencies(test_mpeg_ref famc)
