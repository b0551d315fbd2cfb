add_executable(vinesim main.cpp demo_controller.cpp run_command.cpp render_command.cpp regress_command.cpp sweep_command.cpp bench_command.cpp fit_command.cpp gnuplot.cpp)
target_compile_definitions(vinesim PRIVATE VINESIM_VERSION="${PROJECT_VERSION}" VINESIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(vinesim PRIVATE vinesim::options vine_sim vine_batch vine_fit vine_scenes vine_render
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
