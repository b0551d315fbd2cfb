# Measured inputs, plain tubes and `vinesim fit` (issue: a twin of the user's
# own robot): the measured-input log and fit file parsers, the passive reel,
# the replay of a run's logged pressures, and parameter recovery.
vinesim_add_test(test_fit
  ../scenes/test_util.cpp
  measured_log_test.cpp
  fit_file_test.cpp
  plain_tube_test.cpp
  replay_test.cpp
  fit_test.cpp)
target_link_libraries(test_fit PRIVATE vine_fit vine_sim vine_scenes fmt::fmt)
target_compile_definitions(test_fit PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
