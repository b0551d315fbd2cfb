# Step profiling and the bare-chain baseline (issue 18): the phase timer handed down the step, Bullet's world
# with its phases timed, and the bare Bullet chain shared by bench/ and `vinesim bench`.
list(APPEND VINE_SIM_SOURCES
  profile/step_profiler.cpp
  profile/profiled_world.cpp
  profile/bare_chain.cpp)
