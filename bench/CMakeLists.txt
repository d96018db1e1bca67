# Benchmarks (Google Benchmark): not part of the test suite. Run with
#   build/bench/bench_cabac
add_executable(bench_cabac bench_cabac.cpp)
target_link_libraries(bench_cabac PRIVATE famc_common benchmark::benchmark)
