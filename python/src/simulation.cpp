#include "python/src/simulation.h"

#include <fmt/format.h>

#include <chrono>

#include "sim/render/camera.h"
#include "sim/twin/twin_state.h"

namespace vine::python {

namespace {

sim::ScenarioSettings settingsFor(double duration_s) {
  sim::ScenarioSettings s;
  s.duration_s = duration_s;
  s.external_operator = true;
  return s;
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const scenes::Scene> scene, double duration_s)
    : scene_(std::move(scene)),
      duration_s_(duration_s > 0.0 ? duration_s : scene_->duration_s),
      scenario_(std::make_unique<sim::Scenario>(*scene_, settingsFor(duration_s))) {}

template <class Continue>
sim::RunStatus Simulation::advance(Continue keep_going) {
  if (!failure_.empty()) throw SimulationFailure("the simulation failed earlier: " + failure_);
  const auto start = std::chrono::steady_clock::now();
  try {
    while (scenario_->status() == sim::RunStatus::Running && keep_going()) scenario_->step();
  } catch (const std::exception& e) {
    failure_ = fmt::format("the simulation failed at t = {:.3f} s: {}", scenario_->twin().time(), e.what());
  }
  timing_.wall_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!failure_.empty()) throw SimulationFailure(failure_);
  return scenario_->status();
}

sim::RunStatus Simulation::step(std::int64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::int64_t taken = 0;
  return advance([&] { return taken++ < n; });
}

sim::RunStatus Simulation::run(std::optional<std::int64_t> until_step) {
  std::lock_guard<std::mutex> lock(mutex_);
  const sim::Twin& twin = scenario_->twin();
  return advance([&] { return !until_step || twin.steps() < *until_step; });
}

std::string Simulation::summaryJson(const std::string& vinesim_version) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim::RunTiming timing = timing_;
  timing.incomplete = scenario_->status() == sim::RunStatus::Running;
  return sim::summaryJson(*scene_, *scenario_, timing, vinesim_version);
}

std::uint64_t Simulation::stateHash() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().stateHash();
}

sim::RunStatus Simulation::status() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->status();
}

double Simulation::time() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().time();
}

std::int64_t Simulation::steps() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().steps();
}

void Simulation::setOperator(const scenes::OperatorState& controls) {
  std::lock_guard<std::mutex> lock(mutex_);
  scenario_->setOperator(controls);
}

std::optional<scenes::OperatorState> Simulation::operatorControls() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->operatorOverride();
}

void Simulation::useTeleop() {
  std::lock_guard<std::mutex> lock(mutex_);
  scenario_->setOperator(std::nullopt);
}

void Simulation::setCommands(const sim::CommandOverride& commands) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string problem = sim::validateOverride(commands, scenario_->twin().controllerConfig().supply_v);
  if (!problem.empty()) throw std::invalid_argument(problem);
  scenario_->twin().setCommandOverride(commands);
}

sim::CommandOverride Simulation::commandOverride() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().commandOverride();
}

std::vector<sim::BodyKinematics> Simulation::pieces() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<sim::BodyKinematics> out;
  for (const auto& p : scenario_->twin().body().body().capture().pieces) out.push_back(p.kinematics);
  return out;
}

Eigen::Vector3d Simulation::tipPosition() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().body().body().tipPosition();
}

Eigen::Vector3d Simulation::tipDirection() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().body().body().tipDirection();
}

double Simulation::grownLength() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().body().body().grownLength();
}

double Simulation::tipThrust() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().body().body().tipThrust();
}

sim::BaseStationState Simulation::station() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().station();
}

std::int64_t Simulation::encoderCount() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().baseStation().encoderCount();
}

controller::ControllerOutput Simulation::command() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->twin().command();
}

controller::ControllerInput Simulation::readings() {
  std::lock_guard<std::mutex> lock(mutex_);
  controller::ControllerInput in = scenario_->lastReadings();
  in.encoder_count = scenario_->twin().baseStation().encoderCount();
  return in;
}

std::vector<sim::BodyContact> Simulation::contacts() {
  std::lock_guard<std::mutex> lock(mutex_);
  return sim::bodyContacts(scenario_->twin().body(), scenario_->twin().physicsStep());
}

std::vector<scenes::ObstacleOutcome> Simulation::outcomes() {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenario_->outcomes();
}

std::string Simulation::identity() const {
  std::string id = scene_->source_path + " (scene '" + scene_->name + "'";
  for (const auto& o : scene_->overrides) id += ", " + o.path + "=" + o.value;
  return id + ")";
}

CapturedRun Simulation::capture() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!failure_.empty()) throw SimulationFailure("the simulation failed earlier: " + failure_);
  CapturedRun c;
  c.state = std::make_shared<const sim::ScenarioState>(scenario_->capture());
  c.scene_identity = identity();
  c.time_s = scenario_->twin().time();
  c.steps = scenario_->twin().steps();
  return c;
}

void Simulation::restore(const CapturedRun& captured) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (captured.scene_identity != identity()) {
    throw std::invalid_argument("the state was captured from " + captured.scene_identity + ", this simulation runs " +
                                identity());
  }
  scenario_->restore(*captured.state);
  failure_.clear();
}

render::Image Simulation::render(const std::string& camera, int width_px, int height_px, bool overlay,
                                 render::Backend backend) {
  std::lock_guard<std::mutex> lock(mutex_);
  render::checkImageSize(width_px, height_px);
  if (!render_base_) render_base_ = sim::renderSceneBase(*scene_);
  const render::RenderScene frame = sim::renderFrame(*render_base_, *scene_, *scenario_, overlay);
  const double aspect = static_cast<double>(width_px) / static_cast<double>(height_px);
  const render::Camera view = render::selectCamera(camera, frame, sim::cameraSpecs(*scene_), aspect);
  if (!renderer_ || renderer_->width() != width_px || renderer_->height() != height_px ||
      renderer_backend_ != backend) {
    renderer_.reset();  // one GL context at a time
    renderer_ = render::makeRenderer(backend, width_px, height_px);
    renderer_backend_ = backend;
  }
  return renderer_->render(frame, view);
}

}  // namespace vine::python
