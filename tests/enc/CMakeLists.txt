famc_unpack_sequence(chicken CHICKEN_DIR)

famc_add_test(test_motion SOURCES test_motion.cpp LIBS famc_motion LABELS enc)
# Empty when the shared data are absent: the real-data tests then skip.
target_compile_definitions(test_motion PRIVATE FAMC_CHICKEN_DIR="${CHICKEN_DIR}")

# Degenerate and malformed encoder input (one vertex, no faces, duplicate vertices, zero-area faces,
# zero bounding box, huge/tiny/non-finite coordinates, bad indices and vertex counts): a valid
# stream that decodes within the quantisation bound, or std::invalid_argument naming the problem.
# Label robustness: also run under ASan/UBSan by scripts/test.
famc_add_test(test_degenerate
  SOURCES test_degenerate.cpp
  LIBS famc_enc famc_codec
  LABELS robustness)

# The table-driven row rate of the coder3 planner against the rate estimator running the row writer.
famc_add_test(test_row_rate SOURCES test_row_rate.cpp LIBS famc_enc LABELS enc)

# The same stream for any encoder thread count (segments and split trials in parallel).
famc_unpack_excerpt(enc_excerpt_frames)
famc_add_test(test_threads SOURCES test_threads.cpp LIBS famc_enc famc_io LABELS enc)
target_compile_definitions(test_threads PRIVATE FAMC_EXCERPT_FRAMES="${enc_excerpt_frames}")

# Rate-distortion optimised quantisation of a row against an exhaustive search.
famc_add_test(test_rdoq SOURCES test_rdoq.cpp LIBS famc_enc LABELS enc)

# Target-quality encoding (famc encode --kg / --rmse / --max-error).
famc_add_test(test_target_quality SOURCES test_target_quality.cpp LIBS famc_enc famc_codec LABELS enc)

# The triangles coded in canonical order (--reorder-triangles).
famc_add_test(test_triangle_order SOURCES test_triangle_order.cpp LIBS famc_enc famc_codec LABELS enc)
