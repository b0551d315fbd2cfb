#include "model/robot_description.h"

#include <cmath>
#include <numbers>

namespace vine::model {

Material ldpe() {
  // LDPE film: density 920 kg/m3 (notes 1); modulus ~0.2 GPa (notes 3.2, typical of blown LDPE film).
  return Material{"LDPE", 920.0, 0.2e9};
}

Material tpuNylon() {
  // TPU-coated ripstop nylon, 0.15 mm. A woven, coated fabric is specified by its areal density: notes 1 assume
  // ~100 g/m2 (coated 70D ripstop is typically 90-130 g/m2), i.e. an effective density of 100e-3 / 0.15e-3.
  // Effective axial modulus 0.5 GPa: middle of the 0.2-1 GPa range of notes 3.2 (weigh and pull-test).
  return Material{"TPU-coated ripstop nylon", 100e-3 / 0.15e-3, 0.5e9};
}

namespace {

// Double-sided tape MD 9000 (paper): not characterised there. Estimate: 12 mm wide film tape of ~100 g/m2,
// i.e. 1.2 g/m per strip, three strips.
constexpr double kTapeMassPerLengthKgpm = 3.0 * 0.012 * 0.100;

// Defaults shared by both robots.
RobotDescription common() {
  RobotDescription d;
  d.actuator_angles_rad = {0.0, 2.0 * std::numbers::pi / 3.0, 4.0 * std::numbers::pi / 3.0};
  d.tape_mass_per_length_kgpm = kTapeMassPerLengthKgpm;
  d.link_length_m = 0.025;
  return d;
}

}  // namespace

RobotDescription competitionRobot() {
  RobotDescription d = common();
  d.name = "competition";
  d.body_radius_m = 0.05 / 2.0;       // Table 2: main body tube diameter 5 cm
  d.wall_thickness_m = 0.005e-2;      // Table 2: 0.005 cm LDPE
  d.wall_material = ldpe();
  d.wall_areal_density_kgpm2 = d.wall_material.density_kgpm3 * d.wall_thickness_m;
  d.body_length_max_m = 10.0;         // Table 2
  d.actuator_radius_m = 0.025 / 2.0;  // Table 2: actuator tube diameter 2.5 cm
  d.actuator_wall_areal_density_kgpm2 = d.wall_areal_density_kgpm2;  // assumed same LDPE tubing
  d.actuator_wall_thickness_m = d.wall_thickness_m;
  d.actuator_film_modulus_pa = d.wall_material.youngs_modulus_pa;
  d.pouch_length_m = 0.03;            // not in the paper; notes 4.1 start value
  d.pressure_max_pa = 14e3;           // Table 2
  d.steering_pressure_max_pa = 14e3;  // Table 2 and text
  // Damping: notes 3.6 range 1e-3..1e-1 N m s/rad per joint; the body is overdamped in practice. Fit.
  d.bending_damping_nm2s_per_rad = 1e-2 * 0.025;  // 1e-2 N m s/rad per 2.5 cm joint
  d.torsional_rigidity_nm2_per_rad = wallTorsionalRigidity(d);
  return d;
}

RobotDescription archaeologyRobot() {
  RobotDescription d = common();
  d.name = "archaeology";
  d.body_radius_m = 0.075 / 2.0;      // Table 2: 7.5 cm
  d.wall_thickness_m = 0.015e-2;      // Table 2: 0.015 cm TPU-nylon
  d.wall_material = tpuNylon();
  d.wall_areal_density_kgpm2 = d.wall_material.density_kgpm3 * d.wall_thickness_m;
  d.body_length_max_m = 7.5;          // Table 2
  d.actuator_radius_m = 0.037 / 2.0;  // Table 2: 3.7 cm
  // The paper does not say what the actuator tubes are made of; notes 1 assume the body fabric.
  d.actuator_wall_areal_density_kgpm2 = d.wall_areal_density_kgpm2;
  d.actuator_wall_thickness_m = d.wall_thickness_m;
  d.actuator_film_modulus_pa = d.wall_material.youngs_modulus_pa;
  d.pouch_length_m = 0.05;
  d.pressure_max_pa = 21e3;           // Table 2
  d.steering_pressure_max_pa = 21e3;  // Table 2 and text
  d.tip_cap.present = true;
  d.tip_cap.inner_diameter_m = 0.104;  // paper, camera cap section
  d.tip_cap.length_m = 0.12;           // estimate: bullet nose + sleeve holding camera and LED strip
  d.tip_cap.mass_kg = 0.10;            // estimate (notes 5 use a 100 g tip load); weigh it
  d.bending_damping_nm2s_per_rad = 5e-2 * 0.025;  // 5e-2 N m s/rad per 2.5 cm joint
  d.torsional_rigidity_nm2_per_rad = wallTorsionalRigidity(d);
  return d;
}

double tipCapOuterRadius(const TipCap& cap) { return 0.5 * cap.inner_diameter_m + cap.wall_thickness_m; }

std::string validate(const RobotDescription& d) {
  if (!(d.body_radius_m > 0.0)) return "body_radius_m must be > 0";
  if (!(d.wall_thickness_m > 0.0)) return "wall_thickness_m must be > 0";
  if (!(d.wall_material.density_kgpm3 > 0.0)) return "wall_material.density_kgpm3 must be > 0";
  if (!(d.wall_material.youngs_modulus_pa > 0.0)) return "wall_material.youngs_modulus_pa must be > 0";
  if (!(d.wall_areal_density_kgpm2 > 0.0)) return "wall_areal_density_kgpm2 must be > 0";
  if (!(d.body_length_max_m > 0.0)) return "body_length_max_m must be > 0";
  if (d.actuator_count < 0 || d.actuator_count > 3) return "actuator_count must be 0..3";
  if (d.actuator_count > 0) {
    if (!(d.actuator_radius_m > 0.0) || !(d.actuator_radius_m < d.body_radius_m))
      return "actuator_radius_m must be in (0, body_radius_m)";
    if (!(d.actuator_wall_areal_density_kgpm2 >= 0.0)) return "actuator_wall_areal_density_kgpm2 must be >= 0";
    if (!(d.pouch_length_m > 0.0)) return "pouch_length_m must be > 0";
    if (!(d.actuator_wall_thickness_m > 0.0)) return "actuator_wall_thickness_m must be > 0";
    if (!(d.actuator_film_modulus_pa > 0.0)) return "actuator_film_modulus_pa must be > 0";
    // The pouch film's compliance a = p L0 / (2 E t) at the steering limit must leave room to shorten
    // (model/pouch_motor.h: no contraction at all once a >= pi/2 - 1).
    if (!(d.steering_pressure_max_pa * d.pouch_length_m /
              (2.0 * d.actuator_film_modulus_pa * d.actuator_wall_thickness_m) < std::numbers::pi / 2.0 - 1.0))
      return "the pouch film is too compliant for the steering pressure (p L0 / (2 E t) must be < pi/2 - 1)";
  }
  if (!(d.pressure_max_pa > 0.0)) return "pressure_max_pa must be > 0";
  if (!(d.steering_pressure_max_pa > 0.0)) return "steering_pressure_max_pa must be > 0";
  if (!(d.tape_mass_per_length_kgpm >= 0.0)) return "tape_mass_per_length_kgpm must be >= 0";
  if (!(d.accessory_mass_per_length_kgpm >= 0.0)) return "accessory_mass_per_length_kgpm must be >= 0";
  if (d.tip_cap.present) {
    if (!(d.tip_cap.inner_diameter_m > 2.0 * d.body_radius_m)) return "tip_cap.inner_diameter_m must exceed 2R";
    if (!(d.tip_cap.length_m > 0.0)) return "tip_cap.length_m must be > 0";
    if (!(d.tip_cap.mass_kg > 0.0)) return "tip_cap.mass_kg must be > 0";
    if (!(d.tip_cap.wall_thickness_m > 0.0)) return "tip_cap.wall_thickness_m must be > 0";
    if (!(d.tip_cap.nose_length_m > 0.0) || !(d.tip_cap.nose_length_m <= d.tip_cap.length_m))
      return "tip_cap.nose_length_m must be in (0, tip_cap.length_m]";
  }
  if (!(d.link_length_m > 0.0)) return "link_length_m must be > 0";
  if (!(d.bending_damping_nm2s_per_rad >= 0.0)) return "bending_damping_nm2s_per_rad must be >= 0";
  if (!(d.torsional_rigidity_nm2_per_rad >= 0.0)) return "torsional_rigidity_nm2_per_rad must be >= 0";
  return {};
}

double evertedMassPerLength(const RobotDescription& d) {
  // Each metre of everted robot holds two layers of everything that is on the tube: the outer wall and the
  // inverted tail inside it (notes 1, 2.1). The tail carries its actuators and tape with it.
  constexpr double kLayers = 2.0;
  const double body = 2.0 * std::numbers::pi * d.body_radius_m * d.wall_areal_density_kgpm2;
  const double actuators = d.actuator_count * 2.0 * std::numbers::pi * d.actuator_radius_m * d.actuator_wall_areal_density_kgpm2;
  return kLayers * (body + actuators + d.tape_mass_per_length_kgpm) + d.accessory_mass_per_length_kgpm;
}

// Why the wall's own shear rigidity and not the notes 3.6 guess 0.1 pi P R^3 per joint: that guess is
// 0.0017 N m^2 as a rigidity for the competition body, 200x below G 2 pi R^3 t = 0.35 N m^2 of its LDPE wall,
// and with it a tip lifted by steering rolled over sideways at 1 kPa of actuator pressure (the bent plane has
// almost nothing holding it upright). A closed thin tube resists twist through wall shear whether inflated or
// not; the pressure only sets when it wrinkles. For the woven archaeology fabric the isotropic G overstates the
// bias-shear stiffness: measure it (robot files may set torsion_stiffness_nm_per_rad per joint).
double wallTorsionalRigidity(const RobotDescription& d) {
  constexpr double kPoisson = 0.4;  // polymer film / coated fabric, assumption (as in beam_analytics.cpp)
  const double shear_modulus_pa = d.wall_material.youngs_modulus_pa / (2.0 * (1.0 + kPoisson));
  return shear_modulus_pa * 2.0 * std::numbers::pi * std::pow(d.body_radius_m, 3) * d.wall_thickness_m;
}

double pouchWidth(const RobotDescription& d) { return std::numbers::pi * d.actuator_radius_m; }

double jointBendingDamping(const RobotDescription& d, double link_length_m) {
  return d.bending_damping_nm2s_per_rad / link_length_m;
}

double jointTorsionStiffness(const RobotDescription& d, double link_length_m) {
  return d.torsional_rigidity_nm2_per_rad / link_length_m;
}

}  // namespace vine::model
