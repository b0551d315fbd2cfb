# Stepping from Python (issue 15): the vinesim module in an embedded
# interpreter against the CLI's C++ stepping loop, the same run in the same
# process, ratio python_over_cli.
if(VINESIM_BUILD_PYTHON)
  add_executable(bench_python ${CMAKE_CURRENT_SOURCE_DIR}/python_bench.cpp)
  target_link_libraries(bench_python PRIVATE vine_sim vine_scenes pybind11::embed benchmark::benchmark fmt::fmt vinesim::options)
  target_compile_definitions(bench_python PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             VINESIM_PYTHON_DIR="${VINESIM_PYTHON_DIR}")
  add_dependencies(bench_python vinesim_python)
endif()
