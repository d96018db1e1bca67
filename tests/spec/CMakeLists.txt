# spec/: the tables are consistent, and the tables the docs quote agree with them (label spec).
famc_add_test(test_spec SOURCES test_spec.cpp LIBS famc_spec LABELS spec)
get_property(famc_spec_generated GLOBAL PROPERTY FAMC_SPEC_GENERATED_FILES)  # spec/CMakeLists.txt
string(REPLACE ";" "|" famc_spec_generated "${famc_spec_generated}")
target_compile_definitions(test_spec PRIVATE FAMC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
                                               FAMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               "FAMC_SPEC_GENERATED=\"${famc_spec_generated}\"")
