# test_cli: runs the built famc tool on a small synthetic animation (every subcommand, the exit codes,
# no output left behind on error).
famc_add_test(test_cli SOURCES test_cli.cpp LIBS famc_io nlohmann_json::nlohmann_json LABELS codec)
target_compile_definitions(test_cli PRIVATE FAMC_CLI="$<TARGET_FILE:famc>"
                                           FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
                                           FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                           FAMC_RIGGED_FIGURE="${PROJECT_SOURCE_DIR}/data/rigged-figure/RiggedFigure.glb")
add_dependencies(test_cli famc)
