# Benchmarks (Google Benchmark). Never run by ctest: speed is measured here,
# as ratios against a baseline built into the same binary or measured in the
# same run. bench/run_all.sh runs them all and writes bench/results/<host>.json.
find_package(benchmark REQUIRED)

add_executable(bench_controller controller_bench.cpp)
target_link_libraries(bench_controller PRIVATE vine_controller benchmark::benchmark vinesim::options)

add_executable(bench_scenario scenario_bench.cpp)
target_link_libraries(bench_scenario PRIVATE vine_sim vine_scenes vinesim::dep_bullet benchmark::benchmark vinesim::options)
target_compile_definitions(bench_scenario PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(${CMAKE_CURRENT_SOURCE_DIR}/body.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/base_station.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/python.cmake OPTIONAL)

# The cost of the step profiler of `vinesim bench` (issue 18), off and on.
add_executable(bench_profiler profiler_bench.cpp)
target_link_libraries(bench_profiler PRIVATE vine_sim vine_scenes benchmark::benchmark vinesim::options)
target_compile_definitions(bench_profiler PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The cost of `vinesim fit` on the worked example (docs/fit-example.md).
add_executable(bench_fit fit_bench.cpp)
target_link_libraries(bench_fit PRIVATE vine_fit vine_sim vine_scenes benchmark::benchmark vinesim::options)
target_compile_definitions(bench_fit PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
