vinesim_add_test(test_body_model
  robot_description_test.cpp
  bending_law_test.cpp
  pouch_motor_test.cpp
  steering_equilibrium_test.cpp
  growth_kinematics_test.cpp
  beam_analytics_test.cpp
  squeeze_test.cpp
  tail_tension_test.cpp)
target_link_libraries(test_body_model PRIVATE vine_model)
