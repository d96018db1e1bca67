# The conformance suite (vectors/, docs/conformance.md): regenerating it is byte-identical, the golden
# decoder reproduces every committed output md5 and stage dump, every reachable context is coded with
# both bin values, verify names an injected difference, and the CLI's vectors / trace / verify.
famc_unpack_excerpt(vectors_excerpt_frames)
famc_unpack_sequence(chicken vectors_chicken_dir)
famc_unpack_sequence(cow vectors_cow_dir)
famc_unpack_sequence(dance vectors_dance_dir)
famc_unpack_sequence(horse-gallop vectors_gallop_dir)
famc_unpack_sequence(horse-collapse vectors_collapse_dir)
set(vectors_data_ready 0)
if(vectors_chicken_dir AND vectors_cow_dir AND vectors_dance_dir AND vectors_gallop_dir AND vectors_collapse_dir)
  set(vectors_data_ready 1)
endif()

famc_add_test(test_vectors
  SOURCES test_vectors.cpp test_verify.cpp
  LIBS famc_vectors famc_codec
  LABELS vectors)
target_compile_definitions(test_vectors PRIVATE
  FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
  FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
  FAMC_DATA_DIR="${CMAKE_BINARY_DIR}/data"
  FAMC_DATA_READY=${vectors_data_ready}
  FAMC_CLI="$<TARGET_FILE:famc>")
add_dependencies(test_vectors famc)

# The entropy coder's efficiency per syntax part (vectors/efficiency.h, famc efficiency).
famc_add_test(test_efficiency
  SOURCES test_efficiency.cpp
  LIBS famc_vectors famc_codec
  LABELS vectors)
target_compile_definitions(test_efficiency PRIVATE
  FAMC_EXCERPT_FRAMES="${vectors_excerpt_frames}"
  FAMC_CLI="$<TARGET_FILE:famc>")
add_dependencies(test_efficiency famc)
