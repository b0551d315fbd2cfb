vinesim_add_test(test_controller
  allocation_counter.cpp
  controller_test.cpp
  growth_test.cpp
  joystick_test.cpp
  motor_pi_test.cpp
  steering_allocation_test.cpp
  controller_state_test.cpp)
target_link_libraries(test_controller PRIVATE vine_controller)
