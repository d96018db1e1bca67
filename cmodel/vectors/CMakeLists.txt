# famc_vectors: the conformance suite: the stress syntax generator, the real-content cuts, the golden
# stage dumps (through the decoder's observer hooks), the suite generator and checker, the readable
# syntax trace, the first-divergence comparison (famc vectors / trace / verify; docs/conformance.md) and
# the entropy coder's efficiency per syntax part (famc efficiency; docs/results.md).
# Not part of the golden decoder: it may use floating point (it drives the encoder).
add_library(famc_vectors STATIC
  boundaries.cpp
  content.cpp
  dumps.cpp
  efficiency.cpp
  error_site.cpp
  errors.cpp
  stress.cpp
  suite.cpp
  trace.cpp
  verify.cpp
)
target_include_directories(famc_vectors PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_vectors PUBLIC famc_enc famc_dec famc_io nlohmann_json::nlohmann_json)
