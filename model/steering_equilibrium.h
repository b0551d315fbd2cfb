// Static steering equilibrium without gravity or external loads: the body curvature vector [1/m] (toward-vector
// in the cross-section (y, z) plane) at which SteeringActuators::moment balances BendingLaw::moment, i.e.
// SteeringActuators::netMoment = 0. Pure function of the description, pressures [Pa] and the tail tension [N].
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/robot_description.h"

namespace vine::model {

Eigen::Vector2d equilibriumCurvature(const RobotDescription& d, const std::array<double, 3>& p_act_pa,
                                     double p_body_pa, double tail_tension_n);

}  // namespace vine::model
