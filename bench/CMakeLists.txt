# lnslab-bench: Google Benchmark microbenchmarks of one LNS iteration (per replan solver), initial solves, SIPP, selection
# and distance tables on the paper's maps. `make bench` runs it and writes JSON and a markdown table.
find_package(benchmark REQUIRED)

add_executable(lnslab-bench
  bench_main.cpp
  bench_scenes.cpp
  distance_bench.cpp
  initial_bench.cpp
  iteration_bench.cpp
  selection_bench.cpp
  sipp_bench.cpp
  ${CMAKE_SOURCE_DIR}/native/file_io.cpp
)
target_link_libraries(lnslab-bench PRIVATE lnslab_core lnslab_warnings benchmark::benchmark)
# steady_clock and file_io from native/; the core's private headers for the strategies' internals.
target_include_directories(lnslab-bench PRIVATE ${CMAKE_SOURCE_DIR}/native ${CMAKE_SOURCE_DIR}/core/src)
target_compile_definitions(lnslab-bench PRIVATE LNSLAB_DEFAULT_MAPS="${LNSLAB_MAPS}"
                                                LNSLAB_PROJECT_MAPS="${CMAKE_SOURCE_DIR}/maps")

# A smoke pass in every test run so the benchmarks cannot rot: bundled scenes only, tiny budgets.
add_test(NAME bench_smoke COMMAND lnslab-bench --benchmark_filter=lnslab- --benchmark_min_time=0.001)

# lnslab-nns-bench: Neural-LNS forward passes (100 candidates) at several widths on the pooled
# grids of empty-32-32 and den520d, on one thread. Not part of `make bench` or the tests: the
# reference widths take seconds per pass.
if(LNSLAB_TORCH)
  add_executable(lnslab-nns-bench nns_forward_bench.cpp)
  target_link_libraries(lnslab-nns-bench PRIVATE lnslab_torch lnslab_core lnslab_warnings benchmark::benchmark)
endif()
