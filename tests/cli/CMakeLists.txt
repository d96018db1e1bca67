# test_cli: runs the built famc tool on a small synthetic animation (every subcommand, the exit codes,
# outputs that never replace an input or an old output, the JSON documents, the inputs' warnings) and
# checks that docs/cli.md describes every command and option.
famc_add_test(test_cli SOURCES test_cli.cpp LIBS famc_io nlohmann_json::nlohmann_json LABELS codec)
target_compile_definitions(test_cli PRIVATE FAMC_CLI="$<TARGET_FILE:famc>"
                                           FAMC_FROZEN_DIR="${PROJECT_SOURCE_DIR}/tests/codec/frozen"
                                           FAMC_VECTORS_DIR="${PROJECT_SOURCE_DIR}/vectors"
                                           FAMC_RIGGED_FIGURE="${PROJECT_SOURCE_DIR}/data/rigged-figure/RiggedFigure.glb"
                                           FAMC_DOCS_CLI="${PROJECT_SOURCE_DIR}/docs/cli.md")
add_dependencies(test_cli famc)
