// BaseStation: the base-station plant (model/base_station/plant.h) integrated by SUNDIALS CVODE
// (BDF, Newton, dense direct linear solver), stepped by the caller in fixed physics steps.
//
// Step API, for the coupling with the controller and the Bullet body (one call order per step):
//   1. setCommands(...)   the controller's latest outputs (zero-order hold between its periods);
//   2. advance(t_next, fb) integrates the plant from the current time to t_next with the body's
//      feedback fb held constant over the step;
//   3. state() / encoderCount() give the growth speed and loads for the body and the sensors.
// CVODE integrates continuously across steps (CVodeSetStopTime at t_next); it is reinitialised only
// at real discontinuities: mode changes found by its root-finding (compressor switch, spool
// start/stop, taut <-> slack) or caused by new inputs at a step start (valve/solenoid switching,
// tip blocked).
// Ownership: every SUNDIALS object is owned by RAII handles inside the implementation (pimpl), so
// this header needs no SUNDIALS include. Not copyable; movable. Units SI, pressures gauge [Pa];
// motor speed and voltage positive = retraction.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "model/base_station/plant.h"
#include "model/base_station/station_params.h"

namespace vine::sim {

// What the body simulation tells the base station each step.
struct BodyFeedback {
  double turning_angle_rad = 0.0;    // total |turning angle| of the body base -> tip (capstan friction)
  double tip_contact_force_n = 0.0;  // obstacle force opposing tip growth [N]
  bool tip_blocked = false;          // the tip cannot advance (stalled against an obstacle)
  double curvature_per_m = 0.0;      // mean body curvature (retraction buckling check) [1/m]
};

struct BaseStationInit {
  double length_m = 0.2;                  // grown length at t = 0, tail taut
  double p_tank_pa = 4.1e5;               // tank gauge pressure at t = 0
  std::array<double, 4> p_volumes_pa{};   // body, act1..3 gauge pressures at t = 0 (regulators settled)
  double t0_s = 0.0;
};

struct BaseStationState {
  double t_s = 0.0;
  double p_body_pa = 0.0;
  std::array<double, 3> p_act_pa{};
  double p_tank_pa = 0.0;
  std::array<double, 4> p_regulator_outlet_pa{};  // gauge, at the regulators (upstream end of the supply tubes)
  std::array<double, 4> supply_flow_kgps{};       // through the supply tubes, regulator -> body, act1..3
  std::array<double, 4> p_setpoint_lagged_pa{};  // regulators' effective set-points
  double length_m = 0.0;
  double growth_speed_mps = 0.0;     // L' (negative when inverting)
  double slack_m = 0.0;
  double tail_tension_n = 0.0;       // at the spool
  double motor_omega_radps = 0.0;    // spool (gearbox output) speed
  double spool_angle_rad = 0.0;
  double paid_out_m = 0.0;
  double spool_radius_m = 0.0;
  double tip_force_cap_n = 0.0;      // A (P - Y_eff)+: cap for the body's growth thrust
  double effective_yield_pa = 0.0;
  bool taut = true;
  int motion = 0;                    // -1 paying out/everting, 0 stuck, +1 winding/inverting
  bool compressor_on = false;
  bool buckled = false;              // retraction would kink the body instead of inverting it
  double compressor_flow_kgps = 0.0;
  double leak_flow_kgps = 0.0;
  double outflow_kgps = 0.0;         // all air lost to atmosphere
  double mass_in_kg = 0.0;           // cumulative compressor delivery since t0
  double mass_out_kg = 0.0;          // cumulative loss to atmosphere since t0
  double stored_mass_kg = 0.0;       // air in tank, supply nodes and volumes
};

struct BaseStationSnapshot;  // base_station_snapshot.h

struct CvodeStats {
  long steps = 0;
  long rhs_evals = 0;
  long err_test_fails = 0;
  long nonlin_iters = 0;
  long jac_evals = 0;
  long root_returns = 0;
  long reinits = 0;
};

// Integrator tolerances (see base_station.cpp for the justification of the defaults).
struct CvodeTolerances {
  double rtol = 1e-6;
  double atol_pa = 0.1;
  double atol_m = 1e-6;
  double atol_rad = 1e-5;
  double atol_radps = 1e-5;
  double atol_kg = 1e-9;
};

class BaseStation {
 public:
  BaseStation(const model::base_station::BaseStationParams& params, const BaseStationInit& init,
              const CvodeTolerances& tol = {});
  ~BaseStation();
  BaseStation(BaseStation&&) noexcept;
  BaseStation& operator=(BaseStation&&) noexcept;
  BaseStation(const BaseStation&) = delete;
  BaseStation& operator=(const BaseStation&) = delete;

  // solenoid_energised = false is the e-stop / power loss: supply cut, all four volumes vented.
  void setCommands(const std::array<double, 4>& p_cmd_pa, double motor_u_v, bool solenoid_energised);
  // Measured inputs replayed from the next advance() on (model/base_station/plant.h Prescription),
  // held until the next call; a default Prescription hands everything back. Prescribed volumes are
  // moved onto p_start_pa now (a CVODE restart when that moves them by more than 1 mPa).
  void prescribe(const model::base_station::Prescription& prescription);
  // Integrate to t_next_s (> current time). Throws std::runtime_error if CVODE fails.
  void advance(double t_next_s, const BodyFeedback& feedback);

  const BaseStationState& state() const;
  std::int64_t encoderCount() const;
  CvodeStats stats() const;
  const model::base_station::BaseStationPlant& plant() const;

  // The whole state (base_station_snapshot.h). capture() also restarts the
  // live integrator at that point, so the live station and one restored from
  // the snapshot continue bit-identically. restore() takes a snapshot of a
  // station with the same parameters and tolerances.
  BaseStationSnapshot capture();
  void restore(const BaseStationSnapshot& snapshot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vine::sim
