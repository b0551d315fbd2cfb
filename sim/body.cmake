# The everting vine body in Bullet (issue 3).
list(APPEND VINE_SIM_SOURCES
  body/bullet_shared_state.cpp
  body/physics_world.cpp
  body/vine_joint.cpp
  body/warm_start_solver.cpp
  body/rigid_chain.cpp
  body/body_state.cpp
  body/vine_body.cpp
  body/vine_sim.cpp)
