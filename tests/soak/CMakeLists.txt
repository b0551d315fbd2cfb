# Long runs (soak.cpp): the twin on flat ground under a seeded random
# operator, twice. One simulated minute (about 10 s of CPU a run) is in the
# default suite. The simulated hour (about 10 min of CPU a run) is not a
# ctest: .ci/run runs every test, labelled long or not, and the hour would
# take a third of its 30-minute budget; run it by hand with
#   build/bin/soak --duration 3600
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE vinesim::options vine_sim vine_scenes)
add_test(NAME soak.one_minute COMMAND soak --duration 60)
