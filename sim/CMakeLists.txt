# vine_sim: the only target that sees Bullet (and SUNDIALS, for the base
# station). The render library and the CLI live below it. Each concept group
# lists its sources in its own fragment.
set(VINE_SIM_SOURCES build_info.cpp twin/twin.cpp twin/twin_state.cpp twin/command_override.cpp twin/body_contacts.cpp twin/trajectory_csv.cpp run/scenario.cpp run/measured_inputs.cpp run/summary.cpp run/render_adapter.cpp
  run/render_record.cpp run/bench_run.cpp run/bench_report.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/body.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/base_station.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/profile.cmake OPTIONAL)
add_library(vine_sim STATIC ${VINE_SIM_SOURCES})
target_include_directories(vine_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vine_sim
  PUBLIC vine_model vine_controller vine_scenes vine_render
  PRIVATE vinesim::options vinesim::dep_bullet vinesim::dep_sundials fmt::fmt nlohmann_json::nlohmann_json)

# vine_batch: what `regress` and `sweep` share (run/metrics, run/batch_run,
# run/sweep_table, run/regress_check), for the CLI and the Python module: a
# run to the end with its metrics, the thread pool, results rows, verdicts.
add_library(vine_batch STATIC run/metrics.cpp run/batch_run.cpp run/sweep_table.cpp run/regress_check.cpp)
target_include_directories(vine_batch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vine_batch
  PUBLIC vine_sim vine_scenes nlohmann_json::nlohmann_json
  PRIVATE vinesim::options fmt::fmt Threads::Threads)

# vine_fit: `vinesim fit`: twin runs against measured logs, and the Ceres
# least-squares fit over them (sim/fit/).
add_library(vine_fit STATIC fit/log_run.cpp fit/fitter.cpp)
target_include_directories(vine_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vine_fit
  PUBLIC vine_sim vine_batch vine_scenes
  PRIVATE vinesim::options vinesim::dep_ceres vinesim::dep_bullet Threads::Threads)

add_subdirectory(render)
add_subdirectory(cli)
