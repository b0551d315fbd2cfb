// BaseStationPlant: the base station as an ODE with discrete modes, for an implicit integrator.
// It owns nothing but its parameters; the integrator (sim/base_station) owns the state vector.
//
// Continuous state x (kStateSize values, SI, pressures gauge [Pa]):
//   tank pressure; four regulator-outlet node pressures (supply-tube volume) and four volume
//   pressures (0 body, 1..3 actuators); four lagged regulator set-points; grown length L [m];
//   material paid out ell [m]; spool angle theta [rad]; spool speed omega [rad/s]; cumulative air
//   mass delivered by the compressor and cumulative mass lost to atmosphere [kg] (mass balance).
// Discrete mode: tail taut/slack x motion (-1 paying out / everting, 0 stuck, +1 winding /
// inverting), compressor on/off, buckled. Modes change only in updateMode(), which the integrator
// calls at step starts (inputs changed) and at the roots of rootFunctions().
// Invariant: while taut, ell = 2 L (2 m of material per metre of growth, notes 2.1; the spool is
// full at L = 0); slack = ell - 2 L >= 0.
#pragma once

#include <array>
#include <cstdint>

#include "model/base_station/growth_law.h"
#include "model/base_station/station_params.h"

namespace vine::model::base_station {

enum StateIndex : int {
  kTank = 0,
  kNode0 = 1,    // 1..4: regulator-outlet nodes (body, act1..3)
  kVolume0 = 5,  // 5..8: body, act1..3
  kSetpoint0 = 9,  // 9..12: lagged set-points
  kLength = 13,
  kPaidOut = 14,
  kSpoolAngle = 15,
  kSpoolSpeed = 16,
  kMassIn = 17,
  kMassOut = 18,
  kStateSize = 19
};
using StateVector = std::array<double, kStateSize>;

// How the spool is driven: by the motor at the controller's voltage
// (PlantInputs::motor_u_v) or at a replayed one, held at a replayed speed by
// an ideal speed servo (a rig that logs its spool speed), or by nothing (a
// free reel: only its inertia and friction act). A robot without a motor
// (MotorParams::present false) gets no torque from either voltage.
enum class SpoolDrive { kCommand, kVoltage, kSpeed, kFree };

// Measured inputs replayed in place of the regulators and the motor over one
// step (vinesim run --inputs): a prescribed volume's pressure is p_start_pa
// at the step start (the integrator projects the state onto it) and changes
// at p_rate_papps across the step, whatever its regulator and supply tube
// would do; its regulator outlet follows it, and the two pass no air.
struct Prescription {
  std::array<bool, 4> pressure{};        // body, act1..3: prescribed
  std::array<double, 4> p_start_pa{};    // gauge, at the step start
  std::array<double, 4> p_rate_papps{};  // slope over the step [Pa/s]
  SpoolDrive drive = SpoolDrive::kCommand;
  double motor_u_v = 0.0;                // kVoltage: the motor voltage [V] (+ = retraction)
  double spool_speed_radps = 0.0;        // kSpeed: the servo's target (+ = retraction)
};

// The speed servo of SpoolDrive::kSpeed: torque = inertia / kSpoolServoTimeConstantS x speed error,
// so the spool follows its target within 0.2 ms, and a load torque M shifts it by M x 0.2 ms / inertia.
inline constexpr double kSpoolServoTimeConstantS = 2e-4;

struct PlantInputs {
  std::array<double, 4> p_cmd_pa{};  // regulator set-points, gauge: body, act1..3
  double motor_u_v = 0.0;            // motor voltage (+ = retraction)
  bool solenoid_energised = true;    // false: e-stop / power loss (supply cut, all volumes vented)
  double turning_angle_rad = 0.0;    // Theta from the body simulation
  double tip_contact_n = 0.0;        // obstacle force opposing the tip [N]
  bool tip_blocked = false;          // the tip cannot advance
  double curvature_per_m = 0.0;      // body mean curvature (for the retraction buckling check)
  Prescription prescribed;           // replayed measured inputs (none by default)
};

struct PlantMode {
  bool taut = true;
  int motion = 0;  // -1, 0, +1 (see file comment)
  bool compressor_on = false;
  bool buckled = false;
};

// Everything derived from a state, for reporting and for the tests.
struct PlantOutputs {
  std::array<double, 4> p_volume_pa{};  // gauge: body, act1..3
  std::array<double, 4> p_node_pa{};    // gauge, regulator outlets
  std::array<double, 4> volume_m3{};
  double p_tank_pa = 0.0;
  double growth_speed_mps = 0.0;        // L' (negative when inverting)
  double slack_m = 0.0;
  double tail_tension_n = 0.0;          // at the base (spool)
  double motor_torque_nm = 0.0;         // spool side, before friction
  double spool_radius_m = 0.0;
  double compressor_flow_kgps = 0.0;
  double leak_flow_kgps = 0.0;
  double outflow_kgps = 0.0;            // all flow to atmosphere
  std::array<double, 4> supply_flow_kgps{};  // node -> volume
  double tip_force_cap_n = 0.0;
  double effective_yield_pa = 0.0;
  double stored_mass_kg = 0.0;          // air in tank, nodes and volumes
};

class BaseStationPlant {
 public:
  explicit BaseStationPlant(const BaseStationParams& params);

  const BaseStationParams& params() const { return params_; }

  // Initial state: all volumes at atmosphere (or the given gauge pressures), tail taut at length L0.
  StateVector initialState(double length_m, double p_tank_pa, const std::array<double, 4>& p_volumes_pa) const;

  void derivatives(const StateVector& x, const PlantInputs& in, const PlantMode& mode, StateVector& dx) const;

  static constexpr int kRootCount = 4;
  // Sign changes mark mode transitions: 0 compressor switch, 1-2 motion start/stop and taut->slack,
  // 3 slack->taut.
  void rootFunctions(const StateVector& x, const PlantInputs& in, const PlantMode& mode,
                     std::array<double, kRootCount>& g) const;

  // Apply every transition whose condition holds; may project the state (omega = 0 on stopping,
  // ell = 2 L + offset on going taut). Returns true if the mode or state changed.
  bool updateMode(StateVector& x, const PlantInputs& in, PlantMode& mode) const;

  PlantOutputs outputs(const StateVector& x, const PlantInputs& in, const PlantMode& mode) const;

  static double slack(const StateVector& x) { return x[kPaidOut] - 2.0 * x[kLength]; }

 private:
  struct Flows {
    double compressor, leak, out;
    std::array<double, 4> fill, tube, node_net;
  };
  struct Kinematics {
    double r_s;           // wound spool radius [m]
    double growth_speed;  // L' [m/s]
    double tension;       // base tail tension [N]
    double motor_torque;  // [N m]
    double spool_accel;   // omega' [rad/s^2]
  };
  Flows flows(const StateVector& x, const PlantInputs& in, const PlantMode& mode) const;
  Kinematics kinematics(const StateVector& x, const PlantInputs& in, const PlantMode& mode) const;
  TailLoad tailLoad(const StateVector& x, const PlantInputs& in) const;
  // Torque on the spool from its drive at speed omega (motor, servo or none), before friction.
  double driveTorque(const PlantInputs& in, double omega_radps) const;
  // Regulator set-point of volume v: the command, or gauge 0 for an actuator the robot does not have.
  double setpointCommand(const PlantInputs& in, int v) const;
  double stuckTension(const StateVector& x, const PlantInputs& in) const;

  BaseStationParams params_;
  double area_m2_;
  double tank_volume_m3_;
  std::array<double, 4> node_volume_m3_;
};

}  // namespace vine::model::base_station
