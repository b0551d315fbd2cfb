// The inverted tail's tension along the body (notes 2.3 G2 and 2.6, taken from the tip to any arc length s).
// The tail runs inside the body from the spool to the tip. Where the body turns by d theta, the tail presses on the
// wall with T d theta, so a sliding tail meets capstan friction mu_c T d theta there, and a drag f_L ds along every
// length: dT = +-(mu_c T d theta + f_L ds), the sign against its sliding. Integrated from the base (tension T_b,
// the spool's) to the arc length s where the body has turned by Theta_s:
//   growing (the tail slides tip-ward):      T(s) = T_b e^{mu_c Theta_s} + f_L s
//   inverting (the spool pulls it base-ward): T(s) = (T_b - f_L s)+ e^{-mu_c Theta_s}
// The drag term is the plant's own (G2 and 2.6 at s = L, model/base_station/growth_law.h): it leaves out the
// capstan factor on the drag picked up before a turn, which the exact integral has (at most f_L s (e^{mu_c Theta} - 1)).
// Held (the fold stuck), static friction can carry any distribution between those two, and nothing in the plant
// picks one; the tension is taken as the spool's all along.
// Units: N, m, rad. Pure functions.
#pragma once

namespace vine::model {

enum class TailSlide { kHeld, kGrowing, kInverting };

struct TailFriction {
  double capstan_mu = 0.0;  // mu_c: tail on the wall it turns around [-]
  double drag_npm = 0.0;    // f_L: length-proportional drag [N/m]
};

// Tension [N] at arc length s >= 0 [m] from the base, the body having turned by Theta_s >= 0 [rad] (the sum of the
// joints' |bend angles|) between the base and s, for a base tension T_b [N] (negative: slack, taken as 0).
double tailTensionAt(const TailFriction& friction, TailSlide slide, double base_tension_n, double turning_angle_rad,
                     double arc_length_m);

}  // namespace vine::model
