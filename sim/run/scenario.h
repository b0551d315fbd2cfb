// Scenario: one run of a compiled scene. It builds the twin (controller, base
// station, body) from the scene's robot, places the scene's ground,
// terrain patches and obstacles in the body's Bullet world, feeds the teleop
// input, keeps each obstacle's outcome (passed, knocked over, displaced),
// and decides when the run ends and with which SPEC status:
//   goal_reached  every goal of the scene is met;
//   stalled       the operator commands growth but the body has not grown
//                 for stall_window_s (stuck against an obstacle, or out of air);
//   estop         the e-stop has been held for estop_end_s;
//   timeout       the duration is over and the scene has unmet goals;
//   completed     the duration is over and the scene has no goals;
//   diverged      a NaN, a blown-up state (the tip far beyond the body's
//                 reach, or faster than kMaxTipSpeedMps), or a step that failed (CVODE
//                 gave up); divergence() says which (the caller exits with
//                 code 3).
//
// Ownership: owns the twin and the Bullet shapes and meshes it adds; keeps a
// reference to the scene, which must outlive it. Units SI. Time advances only
// through step(), one fixed physics step each.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenes/measured_log.h"
#include "scenes/scene.h"
#include "scenes/scoring.h"
#include "sim/profile/step_profiler.h"
#include "sim/twin/twin.h"

namespace vine::sim {

// A tip faster than this has blown up [m/s] (see Scenario::step).
inline constexpr double kMaxTipSpeedMps = 100.0;

struct ScenarioSettings {
  double duration_s = 0.0;         // <= 0: the scene's duration
  double stall_window_s = 8.0;     // no growth for this long while commanded -> stalled
  double stall_min_growth_m = 2e-3;  // "no growth": less than this over the window
  double estop_end_s = 1.0;        // e-stop held this long ends the run
  // The caller may drive the operator (setOperator) and the scene needs no
  // teleop; without one the operator's controls start at rest.
  bool external_operator = false;
  // Measured inputs replayed on the plant (vinesim run --inputs; sim/run/measured_inputs.h): the
  // channels the log gives bypass the regulators and the motor; the controller runs on as usual for
  // the rest. A scene without teleop then starts with the operator's controls at rest.
  std::shared_ptr<const scenes::MeasuredLog> inputs;
};

enum class RunStatus { Running, Completed, GoalReached, Stalled, Timeout, Estop, Diverged };
const char* runStatusName(RunStatus s);  // SPEC spelling; "running" for Running

struct ScenarioState;  // scenario_state.h

class Scenario {
 public:
  // Throws std::invalid_argument when the scene cannot be run (no teleop,
  // a shape sim/ cannot build).
  Scenario(const scenes::Scene& scene, const ScenarioSettings& settings);
  ~Scenario();
  Scenario(const Scenario&) = delete;
  Scenario& operator=(const Scenario&) = delete;

  // One physics step; returns the status after it (Running while it goes on).
  RunStatus step();
  // Times the phases of step() into `profiler`, down to Bullet's (null: off; not owned).
  void setProfiler(StepProfiler* profiler);
  RunStatus status() const { return status_; }
  double duration() const { return duration_s_; }

  const Twin& twin() const { return *twin_; }
  Twin& twin() { return *twin_; }
  // The raw readings fed to the controller at the last step (for --record).
  const controller::ControllerInput& lastReadings() const { return readings_; }

  std::vector<scenes::ObstacleOutcome> outcomes() const;
  // World poses of the scene's dynamic bodies now, in scene order (obstacles, then their parts).
  std::vector<scenes::Pose> dynamicPoses() const;
  double maxGrowthSpeed() const { return max_speed_mps_; }
  double maxSlack() const { return max_slack_m_; }
  bool buckled() const { return buckled_; }
  double initialLength() const { return initial_length_m_; }
  std::string divergence() const { return divergence_; }

  // --- Capture, restore and the operator override (scenario_state.h) ---
  // capture(): the run's whole state (twin, outcomes, stall and e-stop
  // timers, the operator input in force); like Twin::capture it
  // re-synchronises the live run, which then continues bit-identically with
  // any scenario of the same scene restored from it. restore() throws
  // std::invalid_argument when the state visibly belongs to another scene.
  ScenarioState capture();
  void restore(const ScenarioState& state);
  // The operator's controls from the next step on, instead of the scene's
  // teleop; nullopt hands the operator back to the teleop (std::logic_error
  // when the scene has none).
  void setOperator(const std::optional<scenes::OperatorState>& controls);
  const std::optional<scenes::OperatorState>& operatorOverride() const { return operator_; }

 private:
  struct Tracked;  // one dynamic obstacle part and its start pose
  struct PassWindow;  // where on its gate plane an obstacle counts as passed
  void buildEnvironment();
  void buildPassWindows();
  void updateOutcomes();
  RunStatus decide();

  const scenes::Scene& scene_;
  ScenarioSettings settings_;
  double duration_s_;
  std::unique_ptr<Twin> twin_;
  std::vector<std::unique_ptr<Tracked>> tracked_;
  std::vector<PassWindow> windows_;  // one per obstacle
  struct Meshes;
  std::unique_ptr<Meshes> meshes_;
  controller::ControllerInput readings_{};
  std::vector<scenes::ObstacleOutcome> outcomes_;
  RunStatus status_ = RunStatus::Running;
  double max_speed_mps_ = 0.0;
  double max_slack_m_ = 0.0;
  bool buckled_ = false;
  std::string divergence_;
  double initial_length_m_ = 0.0;  // everted length at t = 0 [m]
  Eigen::Vector3d previous_tip_m_ = Eigen::Vector3d::Zero();  // tip position after the last step [m]
  // Stall detection: the grown length at the start of the current window.
  double window_start_s_ = 0.0;
  double window_start_length_m_ = 0.0;
  std::int64_t estop_steps_ = 0;
  std::optional<scenes::OperatorState> operator_;  // set: replaces the teleop
  StepProfiler* profiler_ = nullptr;
};

}  // namespace vine::sim
