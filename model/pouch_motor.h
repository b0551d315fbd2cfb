// Pouch-motor actuator law (notes 4.1, Niiyama et al. 2015, with the film's stretch) and the three body-length
// series pouch motors acting on one bent section of body (notes 4.3 / 4.6), including the wall's axial force
// balance: a section carries no more actuator pull than the wall's axial pre-tension p pi R^2 - T_tail.
// Units: contraction eps [-] (shortening / flat length), theta [rad] pouch half-angle, pressures [Pa] gauge,
// forces [N], moments [N m], curvature [1/m]. Value types, no ownership.
// Frames: cross-section plane is (y, z) of the link; actuator i sits at (cos psi_i, sin psi_i).
// Moment and curvature vectors are "toward" vectors: they point toward the centre of curvature (the side that
// shortens); magnitude = moment / curvature.
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/bending_law.h"
#include "model/robot_description.h"

namespace vine::model {

// One pouch of flat length L0 and width w whose two faces inflate to circular arcs of half-angle theta (or a
// series of identical pouches: all carry the same tension and their strains add). The faces are a film of
// thickness t and modulus E that stretches under its membrane tension, which is what bounds the force at small
// contraction (see pouch_motor.cpp):
//   eps(theta) = 1 - sin(theta) / (theta - a),   F(theta) = p w L0 cos(theta) / (theta - a),   a = p L0 / (2 E t).
// For a -> 0 (an inextensible film) this is Niiyama's ideal law eps = 1 - sin(theta)/theta, F = p w L0 cos/theta.
class PouchMotor {
 public:
  // What the law needs of one gauge pressure, solved once and reused for every contraction at that pressure.
  struct Inflation {
    double pressure_pa = 0.0;          // gauge p_a
    double compliance_rad = 0.0;       // a = p L0 / (2 E t)
    double flat_half_angle_rad = 0.0;  // theta_0: sin(theta_0) = theta_0 - a (pi/2: a film this soft balloons)
    double max_contraction = 0.0;      // eps at theta = pi/2 [-]
  };

  PouchMotor(double width_m, double length_m, double film_thickness_m, double film_modulus_pa);

  Inflation inflation(double p_a_pa) const;
  double halfAngle(const Inflation& in, double eps) const;
  double force(const Inflation& in, double eps) const;

  static double idealContraction(double theta_rad);       // 1 - sin(theta)/theta, theta in [0, pi/2]
  static double idealHalfAngle(double eps);                // inverse of idealContraction on [0, 1 - 2/pi]
  static double idealMaxContraction();                     // 1 - 2/pi (theta = pi/2)
  // Film compliance a = p L0 / (2 E t) [rad] at gauge pressure p_a: the film strain at half-angle theta is
  // a / (theta - a).
  double filmCompliance(double p_a_pa) const;
  // Half-angle [rad] at which the inflated pouch has contraction eps (eps <= 0: the flat-length angle theta_0,
  // where sin(theta_0) = theta_0 - a; beyond the maximum: pi/2).
  double halfAngle(double p_a_pa, double eps) const;
  double maxContraction(double p_a_pa) const;              // eps at theta = pi/2: 1 - 1 / (pi/2 - a)
  // Tension [N] at gauge pressure p_a >= 0 and contraction eps (eps < 0 is treated as 0, the flat length);
  // 0 at and beyond the maximum contraction and for p_a <= 0.
  double force(double p_a_pa, double eps) const;
  double blockedForce(double p_a_pa) const;                // force at eps = 0

 private:
  double width_m_;
  double length_m_;
  double film_rigidity_npm_;  // E t [N/m]
};

// What one section of body carries at a given curvature (SteeringActuators::section).
struct SectionLoad {
  Eigen::Vector2d actuator_moment_nm = Eigen::Vector2d::Zero();  // sum F_i (R + r_a) u_i, toward-vector [N m]
  double actuator_tension_n = 0.0;   // sum F_i [N], common mode included
  double axial_contraction = 0.0;    // eps_ax >= 0: the section's axial shortening by wrinkling [-]
  double wall_tension_n = 0.0;       // N_w = p pi R^2 - T_tail - sum F_i >= 0 [N], what sets the body's moment law
  Eigen::Vector2d net_moment_nm = Eigen::Vector2d::Zero();       // actuators - body resistance [N m]
};

class SteeringActuators {
 public:
  explicit SteeringActuators(const RobotDescription& d);

  // The section at curvature kappa_vec [1/m] (toward-vector), actuator gauge pressures p_act_pa, body gauge
  // pressure p_body_pa and tail tension tail_tension_n [N] (the inverted tail inside, which the wall's
  // pre-tension also carries). Law in pouch_motor.cpp.
  SectionLoad section(const Eigen::Vector2d& kappa_vec, const std::array<double, 3>& p_act_pa, double p_body_pa,
                      double tail_tension_n) const;
  // Net bending moment [N m] on the body (actuators minus body resistance), toward-vector. Zero at equilibrium.
  Eigen::Vector2d netMoment(const Eigen::Vector2d& kappa_vec, const std::array<double, 3>& p_act_pa,
                            double p_body_pa, double tail_tension_n) const;
  // Geometric contraction of actuator i at curvature kappa_vec before axial wrinkling:
  // kappa [R + (R + r_a) cos(psi_i - phi)] (negative on the convex side).
  double bendContraction(int i, const Eigen::Vector2d& kappa_vec) const;
  // Geometric upper bound of curvature toward one actuator: eps_max / (2R + r_a) [1/m] (ideal film).
  double maxCurvature() const;
  // The wall's axial pre-tension with no actuator pull: max(0, p pi R^2 - T_tail) [N].
  double wallPretension(double p_body_pa, double tail_tension_n) const;
  const PouchMotor& pouch() const { return pouch_; }
  const BendingLaw& bendingLaw() const { return bending_; }

 private:
  double radius_m_;
  double actuator_radius_m_;
  std::array<Eigen::Vector2d, 3> directions_;
  PouchMotor pouch_;
  BendingLaw bending_;
};

}  // namespace vine::model
