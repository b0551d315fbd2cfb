// Closed-form inflated-beam results used to validate the simulated body (notes 3.4, 5).
// Value functions, no state.
// Units: pressure [Pa], lengths [m], distributed weight w [N/m], forces [N], rigidities [N m^2].
#pragma once

#include "model/robot_description.h"

namespace vine::model {

// Length at which a straight horizontal cantilever reaches the root moment M_lim = pi p R^3 (collapse):
// solve w L^2 / 2 + F_tip L = M_lim  (F_tip: weight of a tip load). F_tip = 0 gives sqrt(2 pi p R^3 / w).
double collapseLengthSelfWeight(double p_pa, double R_m, double w_npm, double tip_force_n = 0.0);
// Same with the wrinkling moment pi p R^3 / 2 (length at which the root starts to wrinkle).
double wrinklingLengthSelfWeight(double p_pa, double R_m, double w_npm, double tip_force_n = 0.0);

// Euler-Engesser axial buckling load with shear and pressure (notes 3.4, Le van & Wielgosz 2005):
// F_cr = (pi^2 EI / Le^2) / (1 + pi^2 EI / (Le^2 (kGS + p A))), and never above p A (the wall goes slack).
double axialBucklingLoad(double EI_nm2, double effective_length_m, double shear_stiffness_n, double p_pa,
                         double R_m);
// Same for a robot body of free length L clamped at the base (Le = 2 L), EI_eff from BendingLaw, kGS with
// k = 0.5, G = E / (2 (1 + 0.4)) (membrane Poisson ratio ~0.4), S = 2 pi R t.
double axialBucklingLoad(const RobotDescription& d, double p_pa, double length_m);
// Load at which an axial load with eccentricity e [m] starts local wrinkling-kinking: M_w / e (notes 3.4).
double eccentricKinkLoad(double p_pa, double R_m, double eccentricity_m);

// Steered length on flat ground: the body-length actuators put the same moment M_a on every straight section, and
// only the floor's Coulomb friction (at most mu w per length) can hold a section straight. A straight section carries
// the same internal moment M_a as its straight neighbours, so dM/ds = Q = 0 there: the body distal of the first
// straight section at s_b has zero net friction force and friction moment M_a about s_b. With |f| <= mu w, the
// largest moment of a zero-net-force distribution over s_b is mu w s_b^2 / 4 (+mu w over the distal half, -mu w over
// the proximal half), so s_b = 2 sqrt(M_a / (mu w)). The research notes (section 5) give sqrt(2 M_a / (mu w)), which
// lets the held straight body carry a shear force: that violates the moment balance above, so it is not used.
// M_a is one actuator's moment on a straight section at actuator pressure p_a: its pull at zero bend contraction,
// F_b(p_a), bounded by what the wall carries, N_0 = p pi R^2 - T_tail (SteeringActuators::section), at lever R + r_a
// about the centreline (the straight body itself carries no moment, BendingLaw::moment(0) = 0). Above the pressure
// where F_b reaches N_0, s_b is flat.
double frictionLimitedSteeredLength(const RobotDescription& d, double p_a_pa, double p_body_pa, double tail_tension_n,
                                    double mu, double w_npm);

}  // namespace vine::model
