// RobotDescription: the fixed parameters of one vine robot (geometry, materials, actuators, tip cap,
// discretisation defaults), and the two presets of Coad et al., IEEE RAM 2019 (Table 2 and text).
// Units: SI throughout, unit in every field's name suffix. Plain value type, no ownership.
// Invariants (checked by validate()): all lengths/densities/moduli > 0, actuator radius < body radius,
// pressures > 0, the pouch film's compliance at the steering pressure limit below pi/2 - 1 (the pouch can shorten).
#pragma once

#include <array>
#include <string>

namespace vine::model {

// Sheet material of the body and actuator tubes.
struct Material {
  std::string name;
  double density_kgpm3;       // effective density over the nominal thickness (areal density = this x thickness)
  double youngs_modulus_pa;   // effective in-plane (axial) modulus of the sheet, for pre-wrinkle bending (notes 3.2)
};

Material ldpe();         // 920 kg/m3, 0.2 GPa
Material tpuNylon();     // 667 kg/m3 effective (= 100 g/m2 at 0.15 mm), 0.5 GPa effective

// Rigid tip cap pushed along by the tip (archaeology robot's camera cap).
struct TipCap {
  bool present = false;
  double inner_diameter_m = 0.0;   // 0.104 m (paper): slides over the body with one or two actuators inflated
  double length_m = 0.0;           // bullet-shaped cap incl. nose; estimate, not given in the paper
  double mass_kg = 0.0;            // cap + camera + LEDs; estimate (notes 5 use 100 g), weigh the real one
  double wall_thickness_m = 0.003;  // printed shell; estimate, not given in the paper
  double nose_length_m = 0.07;     // rounded nose ahead of the tip, of length_m; estimate (paper photo: a little
                                   // longer than a hemisphere of the outer radius)
};
// Outer radius of the cap [m]: inner radius + wall.
double tipCapOuterRadius(const TipCap& cap);

struct RobotDescription {
  std::string name;
  double body_radius_m = 0.0;                 // R
  double wall_thickness_m = 0.0;              // t
  Material wall_material;                     // body tube material
  double wall_areal_density_kgpm2 = 0.0;      // = wall_material.density_kgpm3 * wall_thickness_m
  double body_length_max_m = 0.0;             // stored body length
  double actuator_radius_m = 0.0;             // r_a (inflated actuator tube radius)
  double actuator_wall_areal_density_kgpm2 = 0.0;  // actuator tube sheet (assumed the body material)
  std::array<double, 3> actuator_angles_rad{};     // psi_i in the cross-section (y, z) plane
  int actuator_count = 3;                     // actuators fitted, 0..3: the first actuator_count of the three
                                              // (0: a plain tube; the actuator fields then go unchecked)
  double pouch_length_m = 0.0;                // L0, heat-seal spacing (not in the paper; 3-5 cm per notes 4.1)
  double actuator_wall_thickness_m = 0.0;     // pouch film thickness t_a (its stretch bounds the blocked force)
  double actuator_film_modulus_pa = 0.0;      // pouch film in-plane modulus E_a
  double pressure_max_pa = 0.0;               // max growth (body) gauge pressure
  double steering_pressure_max_pa = 0.0;      // max actuator gauge pressure
  double tape_mass_per_length_kgpm = 0.0;     // all three double-sided tape strips, per metre of ONE body layer
  double accessory_mass_per_length_kgpm = 0.0;  // camera wire / zipper pocket on the everted body (0: not known)
  TipCap tip_cap;
  double link_length_m = 0.0;                 // nominal discretisation length l (0.02..0.05)
  // Body-length (continuum) values, so that any link_length_m gives the same rod: a joint spanning l gets
  // value / l (jointBendingDamping / jointTorsionStiffness). Robot files give them per joint at their link length.
  double bending_damping_nm2s_per_rad = 0.0;  // damping moment per curvature rate [N m^2 s/rad]
  double torsional_rigidity_nm2_per_rad = 0.0;  // twisting moment per twist per length, GJ [N m^2/rad]
};

RobotDescription competitionRobot();
RobotDescription archaeologyRobot();

// Empty if the description is usable, otherwise a description of the first problem found.
std::string validate(const RobotDescription& d);

// Mass per metre of everted robot [kg/m]: two layers (outer wall + inverted tail) of body tube, of the three
// actuator tubes and of the tape, plus accessories. Excludes the tip cap.
double evertedMassPerLength(const RobotDescription& d);

// Flat (lay-flat) width of an actuator tube [m]: half its circumference, pi r_a.
double pouchWidth(const RobotDescription& d);

// Joint constants rescaled to a link length l [m] (value at link_length_m times link_length_m / l).
// Per-joint constants of a chain of links of length link_length_m.
double jointBendingDamping(const RobotDescription& d, double link_length_m);    // [N m s/rad]
double jointTorsionStiffness(const RobotDescription& d, double link_length_m);  // [N m/rad]
// Torsional rigidity GJ [N m^2] of the thin-walled wall: G 2 pi R^3 t with G = E / (2 (1 + nu)), nu = 0.4.
double wallTorsionalRigidity(const RobotDescription& d);

}  // namespace vine::model
