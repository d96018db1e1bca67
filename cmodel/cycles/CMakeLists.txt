# famc_cycles: the architecture configurations of the hardware decoder and the cycle-cost estimator
# (famc cycles; docs/cycles.md), exact against the RTL decoder.
add_library(famc_cycles STATIC
  arch_config.cpp
  cycle_model.cpp
  memory_traffic.cpp
  needs.cpp
  parallel_estimate.cpp
  parser_steps.cpp
  pipeline.cpp
  word_queue.cpp
)
target_include_directories(famc_cycles PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_cycles PUBLIC famc_dec famc_codec)
