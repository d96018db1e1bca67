# famc_vectors: the conformance suite: the stress syntax generator, the real-content cuts, the golden
# stage dumps (through the decoder's observer hooks), the suite generator and checker, the readable
# syntax trace, the first-divergence comparison (famc vectors / trace / verify; docs/conformance.md) and
# the entropy coder's efficiency per syntax part (famc efficiency; docs/results.md).
# Not part of the golden decoder: it may use floating point (it drives the encoder).
add_library(famc_vectors STATIC
  boundaries.cpp
  content.cpp
  dump_compression.cpp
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
# Zstandard for famc dump's compact form (dump_compression.h; Debian libzstd-dev, scripts/setup).
find_package(zstd CONFIG QUIET)
if(TARGET zstd::libzstd_shared)
  target_link_libraries(famc_vectors PRIVATE zstd::libzstd_shared)
elseif(TARGET zstd::libzstd_static)
  target_link_libraries(famc_vectors PRIVATE zstd::libzstd_static)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FAMC_ZSTD REQUIRED IMPORTED_TARGET libzstd)
  target_link_libraries(famc_vectors PRIVATE PkgConfig::FAMC_ZSTD)
endif()
