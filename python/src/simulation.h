// Simulation: one run of a scene as the Python module drives it, with no
// Python in it (the binding, simulation_binding.cpp, converts arguments and
// releases the GIL). It is the CLI's run with the loop in the caller's hands:
// the same Scenario (the twin, the scene, the teleop), the same summary
// (sim/run/summary.h) and state hash, the same renderer.
//
// Operator: the scene's teleop drives it until setOperator() is given
// controls; then those hold until the next call (or useTeleop()). A scene
// without teleop starts with the controls at rest. The controls are part of
// the captured state. setCommands() bypasses
// the controller on the given channels (sim/twin/command_override.h).
//
// Threads: every method takes the object's own lock, so a Simulation may be
// shared between threads (calls are serialised); separate Simulations share
// nothing and run in parallel (sim/run/batch_run.cpp explains why that is
// safe). Units SI. Ownership: shares the scene with its Python Scene object
// (the Scenario keeps a reference into it); owns the Scenario and the
// renderer it keeps for repeated frames of one size.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "sim/base_station/base_station.h"
#include "sim/body/body_state.h"
#include "sim/render/image.h"
#include "sim/render/renderer.h"
#include "sim/run/render_adapter.h"
#include "sim/run/scenario.h"
#include "sim/run/scenario_state.h"
#include "sim/run/summary.h"
#include "sim/twin/body_contacts.h"
#include "sim/twin/command_override.h"

namespace vine::python {

// A step threw (CVODE failed): the run cannot go on. vinesim.SimulationError.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A captured run and the scene it belongs to (restore checks it).
struct CapturedRun {
  std::shared_ptr<const sim::ScenarioState> state;
  std::string scene_identity;  // scene file, name and overrides
  double time_s = 0.0;         // [s]
  std::int64_t steps = 0;
};

class Simulation {
 public:
  // duration_s <= 0: the scene's duration (the CLI's --duration otherwise).
  Simulation(std::shared_ptr<const scenes::Scene> scene, double duration_s);

  // Up to n physics steps, fewer when the run ends; returns the status.
  sim::RunStatus step(std::int64_t n);
  // Until the run ends, or until `until_step` steps have been taken.
  sim::RunStatus run(std::optional<std::int64_t> until_step);
  // summary.json's text for the run so far ("incomplete": true while it runs).
  std::string summaryJson(const std::string& vinesim_version);
  std::uint64_t stateHash();

  sim::RunStatus status();
  double time();
  std::int64_t steps();
  double physicsStep() const { return scene_->physics_step_s; }
  double duration() const { return duration_s_; }
  const scenes::Scene& scene() const { return *scene_; }

  // Operator input (the controls as fractions of travel, see scenes/teleop.h).
  void setOperator(const scenes::OperatorState& controls);
  std::optional<scenes::OperatorState> operatorControls();  // none: the teleop drives
  void useTeleop();                                        // std::logic_error without a teleop
  // Throws std::invalid_argument naming a value the base station cannot take.
  void setCommands(const sim::CommandOverride& commands);
  sim::CommandOverride commandOverride();

  std::vector<sim::BodyKinematics> pieces();  // links, then the tip body
  Eigen::Vector3d tipPosition();
  Eigen::Vector3d tipDirection();
  double grownLength();
  double tipThrust();  // the growth motor's force on the tip at the last step [N]
  sim::BaseStationState station();
  std::int64_t encoderCount();
  controller::ControllerOutput command();
  controller::ControllerInput readings();
  std::vector<sim::BodyContact> contacts();
  std::vector<scenes::ObstacleOutcome> outcomes();

  CapturedRun capture();
  // std::invalid_argument when the state belongs to another scene.
  void restore(const CapturedRun& captured);

  render::Image render(const std::string& camera, int width_px, int height_px, bool overlay,
                       render::Backend backend);

 private:
  template <class Continue>
  sim::RunStatus advance(Continue keep_going);
  std::string identity() const;

  std::shared_ptr<const scenes::Scene> scene_;
  double duration_s_;
  std::unique_ptr<sim::Scenario> scenario_;
  sim::RunTiming timing_;  // wall time spent stepping, as the CLI reports it
  std::string failure_;    // set when a step threw
  std::optional<sim::RenderSceneBase> render_base_;
  std::unique_ptr<render::Renderer> renderer_;
  render::Backend renderer_backend_ = render::Backend::OSMesa;
  std::mutex mutex_;
};

}  // namespace vine::python
