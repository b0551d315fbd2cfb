# Long runs (soak.cpp): the twin on flat ground under a seeded random
# operator, twice. The hour is labelled long (about 10 min of CPU a run);
# one simulated minute (about 10 s of CPU a run) is in the default suite.
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE vinesim::options vine_sim vine_scenes)
add_test(NAME soak.one_minute COMMAND soak --duration 60)
add_test(NAME soak.one_hour COMMAND soak --duration 3600)
set_tests_properties(soak.one_hour PROPERTIES LABELS long TIMEOUT 36000)
