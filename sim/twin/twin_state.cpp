// Twin::capture / restore (twin_state.h), kept apart from the step loop in
// twin.cpp.
#include "sim/twin/twin_state.h"

#include <stdexcept>
#include <string>

#include "sim/body/physics_world.h"
#include "sim/twin/twin.h"

namespace vine::sim {

TwinState Twin::capture() {
  TwinState s;
  s.steps = steps_;
  s.physics_step_s = h_s_;
  s.body = body_.capture();
  s.station = station_.capture();
  s.controller = controller_.state();
  s.command = command_;
  s.feedback = feedback_;
  s.command_override = override_;
  return s;
}

void Twin::restore(const TwinState& s) {
  if (s.physics_step_s != h_s_) {
    throw std::invalid_argument("twin: the state was captured at a physics step of " +
                                std::to_string(s.physics_step_s) + " s, this twin steps " + std::to_string(h_s_) +
                                " s");
  }
  const std::size_t dynamic = body_.physicsWorld().dynamicBodies().size();
  if (s.body.environment.size() != dynamic) {
    throw std::invalid_argument("twin: the state has " + std::to_string(s.body.environment.size()) +
                                " dynamic environment bodies, this twin's world " + std::to_string(dynamic));
  }
  body_.restore(s.body);
  station_.restore(s.station);
  controller_.restore(s.controller);
  steps_ = s.steps;
  command_ = s.command;
  feedback_ = s.feedback;
  override_ = s.command_override;
}

}  // namespace vine::sim
