famc_unpack_sequence(chicken CHICKEN_DIR)

famc_add_test(test_motion SOURCES test_motion.cpp LIBS famc_motion LABELS enc)
# Empty when the shared data are absent: the real-data tests then skip.
target_compile_definitions(test_motion PRIVATE FAMC_CHICKEN_DIR="${CHICKEN_DIR}")
