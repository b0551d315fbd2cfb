// BendingLaw: moment-curvature law of the inflated body tube (notes 3.1-3.3), evaluated by curvature so that a
// rigid-link chain gives the same continuum response for any link length (joint angle theta = kappa * l).
// Units: kappa [1/m], p [Pa] body gauge pressure, N [N] the wall's axial tension, moments [N m], stiffness [N m^2].
// Law: linear M = EI_eff kappa up to the wrinkling moment M_w = N R / 2 (EI_eff = E pi R^3 t + N R^2 / 2, notes 3.2),
// then the Comer & Levy wrinkled-membrane law M = N R alpha(gamma) of notes 3.3, rising monotonically toward the
// collapse moment M_c = N R and never exceeding it. M is C1 at the wrinkling onset.
// What sets the law is the wall's axial tension N, not the pressure: the pressure end-load p pi R^2 less what the
// inverted tail and the actuators take (SteeringActuators::section). The p-based functions are the body with
// nothing else inside, N = p pi R^2 (so M_w = pi p R^3 / 2, M_c = pi p R^3).
// A joint loaded above M_c has no equilibrium and kinks: the law saturates (plastic-hinge-like plateau).
// Value type, copies the few constants it needs.
#pragma once

#include "model/robot_description.h"

namespace vine::model {

class BendingLaw {
 public:
  explicit BendingLaw(const RobotDescription& d);

  // Resisting moment magnitude [N m] at curvature kappa >= 0 (negative is treated as |kappa|); 0 for p <= 0.
  double moment(double kappa_per_m, double p_pa) const;
  // Tangent stiffness dM/dkappa [N m^2]; equals EI_eff below wrinkling, tends to 0 toward collapse.
  double stiffness(double kappa_per_m, double p_pa) const;
  // Secant stiffness M/kappa [N m^2] (EI_eff at kappa = 0), e.g. for an implicit joint spring.
  double secantStiffness(double kappa_per_m, double p_pa) const;
  double wrinklingMoment(double p_pa) const;       // pi p R^3 / 2 [N m]
  double collapseMoment(double p_pa) const;        // pi p R^3 [N m]; the kink threshold
  double preWrinkleStiffness(double p_pa) const;   // EI_eff = E pi R^3 t + p pi R^4 / 2 [N m^2] (notes 3.2)
  double wrinklingCurvature(double p_pa) const;    // kappa_w = M_w / EI_eff [1/m]
  // Half-angle [rad] of the wrinkled sector at curvature kappa (0 below onset, -> pi toward collapse).
  double wrinkleHalfAngle(double kappa_per_m, double p_pa) const;

  // The same law for a wall carrying axial tension N [N] (N <= 0: only the film's own rigidity E pi R^3 t).
  double momentAtWallTension(double kappa_per_m, double wall_tension_n) const;
  double collapseMomentAtWallTension(double wall_tension_n) const;  // N R [N m]
  double pressureTension(double p_pa) const;                         // p pi R^2 [N] (0 for p <= 0)

 private:
  double stiffnessOfWall(double wall_tension_n) const;  // EI_eff [N m^2] at wall tension N

  double radius_m_;
  double membrane_rigidity_nm2_;  // E pi R^3 t, the wall's own bending rigidity
};

// alpha(gamma) = M / (pi p R^3) of a wrinkled membrane tube with wrinkled half-angle gamma (notes 3.3);
// 0.5 at gamma = 0, -> 1 as gamma -> pi.
double wrinkledMomentRatio(double gamma_rad);

}  // namespace vine::model
