# Robot parameters and laws of the vine body (issue 3): no Bullet.
list(APPEND VINE_MODEL_SOURCES
  robot_description.cpp
  bending_law.cpp
  pouch_motor.cpp
  steering_equilibrium.cpp
  growth_kinematics.cpp
  beam_analytics.cpp
  squeeze.cpp
  tail_tension.cpp)
