// BaseStationParams: every constant of the base-station plant (pneumatics, compressor and tank,
// supply tubing, e-stop vent, gearmotor, encoder, spool, growth law), one plain value struct,
// plus the presets for the paper's two robots. SI units; the field name or comment gives the unit.
//
// Provenance: values from the paper (Coad et al., RAM, Table 2 and text) are marked "paper"; every
// other value is named in station_params.cpp with its source (research notes section) or reason.
// Sign convention (shared with controller/): motor voltage and spool speed positive = retraction
// (winding in); growth is negative spool speed.
#pragma once

#include <string>

#include "model/robot_description.h"

namespace vine::model::base_station {

struct GasParams {
  double r_specific_jpkgk;  // specific gas constant of air [J/(kg K)]
  double temperature_k;     // isothermal gas temperature [K]
  double p_atm_pa;          // ambient absolute pressure [Pa]
  double viscosity_pas;     // dynamic viscosity of air [Pa s]
};

// ISO 6358 flow element: m_dot = C rho0 p_u phi(p_d / p_u, b).
struct OrificeParams {
  double sonic_conductance_m3pspa;  // C [m^3/(s Pa)]
  double critical_ratio;            // b [-]
};

struct TubeParams {
  double length_m;        // supply tube from regulator outlet to the volume
  double diameter_m;      // inner diameter
  double dead_volume_m3;  // regulator outlet cavity + fittings (added to the tube's own volume)
};

struct CompressorParams {
  double free_air_flow_m3ps;   // delivery at zero tank gauge pressure [m^3/s free air]
  double flow_drop_at_cutout;  // fractional fall of delivery at the cut-out pressure [-]
  double tank_volume_m3;
  double cut_in_pa;   // gauge; compressor switches on at or below this
  double cut_out_pa;  // gauge; compressor switches off at or above this
};

struct RegulatorParams {
  double time_constant_s;       // first-order lag of the effective set-point [s]
  double proportional_band_pa;  // valve opening saturates at this pressure error [Pa]
  OrificeParams fill;           // tank -> outlet valve
  OrificeParams exhaust;        // outlet -> atmosphere relief valve
};

struct MotorParams {
  double supply_v;            // driver supply [V]
  double resistance_ohm;      // winding resistance R_m
  double torque_constant_nmpa;  // k_t (motor side) [N m/A]; k_e = k_t in SI [V s/rad]
  double gear_ratio;          // N: motor revolutions per spool revolution
  double coulomb_nm;          // gearing Coulomb friction, spool side [N m]
  double viscous_nmspr;       // viscous friction, spool side [N m s/rad]
  double inertia_kgm2;        // spool + N^2 rotor inertia, spool side [kg m^2]
  bool fast_decay_driver;     // true: L298-type fast-decay PWM with negligible inductance (see motor_spool.h)
  int encoder_counts_per_motor_rev;  // after quadrature decoding [count]
  // false: no motor, a passive reel: no drive torque; friction and inertia above are the reel's own,
  // the encoder reads the reel.
  bool present = true;
};

struct SpoolParams {
  double hub_radius_m;      // r_0
  double tube_thickness_m;  // wound thickness per turn of the flattened body (+ actuators, tape)
  double string_thickness_m;  // wound thickness per turn of the retraction string
  double string_length_m;   // string tied to the hub, wound first (innermost)
  double tube_length_m;     // flattened body stored on the spool at zero grown length
};

struct GrowthParams {
  double yield_pa;            // Y0: tip eversion yield pressure
  double fluidity_mpspa;      // phi: growth speed per pressure excess [m/(s Pa)]
  double capstan_mu;          // mu_c: tail-on-wall capstan coefficient [-]
  double tail_drag_npm;       // f_L: length-proportional tail drag [N/m]
  double inversion_loss_n;    // F_inv: tension beyond P A / 2 needed to invert [N]
};

struct BaseStationParams {
  std::string name;
  GasParams gas;
  RobotDescription robot;      // body and actuator geometry (model/robot_description.h)
  double base_volume_m3;       // pressure vessel holding the spool (part of the body volume)
  double actuator_line_volume_m3;    // actuator volume at zero grown length
  double actuator_half_inflation_pa; // gauge pressure at which the pouches are half inflated
  CompressorParams compressor;
  RegulatorParams regulator;
  TubeParams body_tube;
  TubeParams actuator_tube;
  OrificeParams leak;          // body leak to atmosphere (C = 0: no leak)
  OrificeParams vent;          // e-stop vent path per volume (solenoid de-energised)
  MotorParams motor;
  SpoolParams spool;
  GrowthParams growth;
};

BaseStationParams competitionStation();
BaseStationParams archaeologyStation();
// The archaeology station as deployed: "too long and narrow pressure tubing" (paper,
// archaeology deployment report) between the regulators and the body.
BaseStationParams archaeologyNarrowTubingStation();

// ISO 6358 conductance of a sharp-edged orifice of diameter d and discharge coefficient cd.
OrificeParams orificeOfDiameter(double diameter_m, double discharge_coefficient, const GasParams& gas);

// Empty if the parameters are usable, else the first problem found.
std::string validate(const BaseStationParams& p);

}  // namespace vine::model::base_station
