#include "sim/run/scenario.h"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>

#include <cmath>
#include <stdexcept>
#include <variant>

#include "sim/body/physics_world.h"
#include "sim/run/measured_inputs.h"
#include "sim/run/scenario_state.h"

namespace vine::sim {

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::GoalReached: return "goal_reached";
    case RunStatus::Stalled: return "stalled";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::Estop: return "estop";
    case RunStatus::Diverged: return "diverged";
  }
  return "running";
}

struct Scenario::Tracked {
  std::size_t obstacle = 0;     // index into scene.obstacles
  btRigidBody* body = nullptr;  // owned by the physics world
  btVector3 start_position;
  btVector3 start_up;           // the part's local z in world at the start
  bool knocked_over = false;
  bool displaced = false;
};

// A gate is an infinite plane; crossing it counts as passing the obstacle
// only where the obstacle is: through the hole of an aperture wall, and
// within the obstacle's lateral extent for the others, so that a tip that
// grows around a wall does not pass it. The check is made at the step the tip
// crosses the plane.
struct Scenario::PassWindow {
  bool aperture = false;
  scenes::Pose hole;               // aperture: hole centre, +x through it
  double half_side_m = 0.0;        // aperture: half the square's side
  Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();  // others: horizontal axis in the gate plane
  double lateral_min_m = 0.0;      // others: extent along `lateral`, margin included
  double lateral_max_m = 0.0;
  bool was_past = false;           // tip past the gate at the previous step
};

// Triangle meshes referenced by Bullet's static mesh shapes must outlive them.
struct Scenario::Meshes {
  std::vector<std::unique_ptr<btTriangleMesh>> triangles;
};

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

btTransform btPose(const scenes::Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(p.position_m));
}

SurfaceProperties surfaceOf(const scenes::SurfaceMaterial& m, double body_radius_m) {
  SurfaceProperties s;
  s.friction = m.friction;
  // The scene gives rolling resistance as a coefficient (torque per normal
  // force per rolling radius); Bullet wants a length: coefficient x the
  // radius of what rolls on it, the vine's body.
  s.rolling_friction_m = m.rolling_friction * body_radius_m;
  s.restitution = m.restitution;
  return s;
}

TwinConfig twinConfig(const scenes::Scene& scene) {
  TwinConfig c;
  c.body.robot = scene.robot.body;
  c.body.gravity_mps2 = scene.gravity_mps2;
  c.body.base_position_m = scene.robot_base.position_m;
  c.body.base_orientation = scene.robot_base.orientation;
  c.body.initial_length_m = scenes::initialLength(scene.robot);
  c.controller = scene.robot.controller;
  c.station = scene.robot.station;
  c.physics_step_s = scene.physics_step_s;
  return c;
}

}  // namespace

Scenario::Scenario(const scenes::Scene& scene, const ScenarioSettings& settings)
    : scene_(scene),
      settings_(settings),
      duration_s_(settings.duration_s > 0.0 ? settings.duration_s : scene.duration_s),
      twin_(std::make_unique<Twin>(twinConfig(scene))),
      meshes_(std::make_unique<Meshes>()) {
  if (!scene.teleop && !settings.external_operator && !settings.inputs) {
    throw std::invalid_argument("the scene has no teleop input: give one with --teleop");
  }
  if (!scene.teleop) operator_ = scenes::OperatorState{};
  buildEnvironment();
  buildPassWindows();
  outcomes_.reserve(scene.obstacles.size());
  for (const auto& o : scene.obstacles) {
    scenes::ObstacleOutcome out;
    out.name = o.name;
    outcomes_.push_back(out);
  }
  initial_length_m_ = twin_->body().body().grownLength();
  previous_tip_m_ = twin_->body().body().tipPosition();
  window_start_length_m_ = initial_length_m_;
}

Scenario::~Scenario() = default;

void Scenario::buildEnvironment() {
  PhysicsWorld& world = twin_->body().physicsWorld();
  const double r = scene_.robot.body.body_radius_m;
  const auto& mats = scene_.materials;
  world.addGroundPlane(scene_.ground.height_m, surfaceOf(mats.at(scene_.ground.material), r));
  for (std::size_t oi = 0; oi < scene_.obstacles.size(); ++oi) {
    const scenes::Obstacle& o = scene_.obstacles[oi];
    if (o.patch) {
      // A terrain patch (sand) is a static slab flush with the ground, 1 mm
      // proud so that the body rests on it rather than on the plane below.
      const auto& p = *o.patch;
      const Eigen::Vector3d half = 0.5 * (p.max_m - p.min_m);
      Eigen::Vector3d centre = 0.5 * (p.max_m + p.min_m);
      const double top = scene_.ground.height_m + 1e-3;
      centre.z() = top - half.z();
      world.addStatic(std::make_unique<btBoxShape>(bt(half)), btTransform(btQuaternion::getIdentity(), bt(centre)),
                      surfaceOf(mats.at(p.material), r));
    }
    for (const scenes::Body& b : o.bodies) {
      std::unique_ptr<btCollisionShape> shape;
      if (const auto* box = std::get_if<scenes::BoxShape>(&b.shape)) {
        shape = std::make_unique<btBoxShape>(bt(0.5 * box->size_m));
      } else if (const auto* cyl = std::get_if<scenes::CylinderShape>(&b.shape)) {
        shape = std::make_unique<btCylinderShapeZ>(btVector3(cyl->radius_m, cyl->radius_m, 0.5 * cyl->height_m));
      } else if (const auto* sph = std::get_if<scenes::SphereShape>(&b.shape)) {
        shape = std::make_unique<btSphereShape>(sph->radius_m);
      } else if (std::get_if<scenes::PlaneShape>(&b.shape)) {
        shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
      } else if (const auto* mesh = std::get_if<scenes::MeshShape>(&b.shape)) {
        if (b.isDynamic() || mesh->convex_hull) {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const auto& v : mesh->mesh.vertices_m) hull->addPoint(bt(v), false);
          hull->recalcLocalAabb();
          shape = std::move(hull);
        } else {
          auto tris = std::make_unique<btTriangleMesh>();
          const auto& vs = mesh->mesh.vertices_m;
          for (const auto& t : mesh->mesh.triangles) tris->addTriangle(bt(vs[t[0]]), bt(vs[t[1]]), bt(vs[t[2]]));
          shape = std::make_unique<btBvhTriangleMeshShape>(tris.get(), true);
          meshes_->triangles.push_back(std::move(tris));
        }
      }
      shape->setMargin(std::min(0.002, 0.25 * r));  // Bullet's 4 cm default is link-sized
      const SurfaceProperties surface = surfaceOf(mats.at(b.material), r);
      if (b.isDynamic()) {
        btRigidBody* rb = world.addDynamic(std::move(shape), btPose(b.pose), b.mass_kg, surface);
        auto t = std::make_unique<Tracked>();
        t->obstacle = oi;
        t->body = rb;
        t->start_position = rb->getWorldTransform().getOrigin();
        t->start_up = rb->getWorldTransform().getBasis().getColumn(2);
        tracked_.push_back(std::move(t));
      } else {
        world.addStatic(std::move(shape), btPose(b.pose), surface);
      }
    }
  }
}

void Scenario::buildPassWindows() {
  const Eigen::Vector3d tip = twin_->body().body().tipPosition();
  // Lateral slack: the body's radius plus 5 cm, so a tip brushing the edge of
  // an obstacle still passes it.
  const double margin = scene_.robot.body.body_radius_m + 0.05;
  for (const auto& o : scene_.obstacles) {
    PassWindow w;
    if (o.pass) {
      w.was_past = o.pass->gate.isPast(tip);
      if (o.aperture) {
        w.aperture = true;
        w.hole = o.aperture->center;
        w.half_side_m = 0.5 * o.aperture->side_m;
      } else {
        Eigen::Vector3d lat = Eigen::Vector3d::UnitZ().cross(o.pass->gate.normal);
        if (lat.norm() < 1e-6) lat = Eigen::Vector3d::UnitY();  // a horizontal gate (a shaft): any horizontal axis
        w.lateral = lat.normalized();
        double lo = 1e300;
        double hi = -1e300;
        const auto extend = [&](const Eigen::Vector3d& p) {
          const double d = p.dot(w.lateral);
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        };
        for (const auto& b : o.bodies) {
          double r = 0.0;
          if (const auto* box = std::get_if<scenes::BoxShape>(&b.shape)) r = 0.5 * box->size_m.norm();
          if (const auto* cyl = std::get_if<scenes::CylinderShape>(&b.shape)) r = std::hypot(cyl->radius_m, 0.5 * cyl->height_m);
          if (const auto* sph = std::get_if<scenes::SphereShape>(&b.shape)) r = sph->radius_m;
          if (const auto* mesh = std::get_if<scenes::MeshShape>(&b.shape)) {
            for (const auto& v : mesh->mesh.vertices_m) extend(b.pose.apply(v));
          }
          extend(b.pose.position_m + r * w.lateral);
          extend(b.pose.position_m - r * w.lateral);
        }
        if (o.patch) {
          extend(o.patch->min_m);
          extend(o.patch->max_m);
          extend({o.patch->min_m.x(), o.patch->max_m.y(), 0.0});
          extend({o.patch->max_m.x(), o.patch->min_m.y(), 0.0});
        }
        w.lateral_min_m = lo - margin;
        w.lateral_max_m = hi + margin;
      }
    }
    windows_.push_back(w);
  }
}

RunStatus Scenario::step() {
  if (status_ != RunStatus::Running) return status_;
  timePhase(profiler_, Phase::kTeleop, [&] {
    const int adc = twin_->controllerConfig().adc_max_count;
    const sim::VineBody& body = twin_->body().body();
    const scenes::OperatorView view{body.tipPosition(), body.tipDirection(), scene_.robot_base.orientation};
    readings_ = operator_ ? scenes::toControllerInput(*operator_, adc, view) : scene_.teleop->sample(twin_->time(), adc, view);
  });
  try {
    if (settings_.inputs) {
      twin_->prescribe(measuredPrescription(*settings_.inputs, twin_->time(),
                                            static_cast<double>(twin_->steps() + 1) * twin_->physicsStep()));
    }
    twin_->step(readings_);
  } catch (const std::exception& e) {
    // A failed integration (CVODE gives up on the plant) is a diverged run:
    // the caller keeps the outputs made so far, as for a NaN.
    divergence_ = std::string("the step failed: ") + e.what();
    status_ = RunStatus::Diverged;
    return status_;
  }
  const ScopedPhase checks(profiler_, Phase::kSceneChecks);

  const BaseStationState& s = twin_->station();
  const Eigen::Vector3d tip = twin_->body().body().tipPosition();
  if (!std::isfinite(s.p_body_pa) || !std::isfinite(s.length_m) || !tip.allFinite()) {
    divergence_ = !tip.allFinite() ? "the tip position is not finite"
                                   : "the base station's state is not finite (body pressure or everted length)";
    status_ = RunStatus::Diverged;
    return status_;
  }
  // A tip more than a body length (plus slack) from its base has blown up.
  const double reach = (tip - scene_.robot_base.position_m).norm();
  if (reach > 2.0 * scene_.robot.body.body_length_max_m + 1.0) {
    divergence_ = "tip flew " + std::to_string(reach) + " m from the base";
    status_ = RunStatus::Diverged;
    return status_;
  }
  // So has one that moves faster than anything the robot does (it grows at
  // centimetres per second; a whipping tip stays below metres per second).
  const double tip_speed = (tip - previous_tip_m_).norm() / twin_->physicsStep();
  previous_tip_m_ = tip;
  if (tip_speed > kMaxTipSpeedMps) {
    divergence_ = "the tip moved at " + std::to_string(tip_speed) + " m/s";
    status_ = RunStatus::Diverged;
    return status_;
  }
  max_speed_mps_ = std::max(max_speed_mps_, s.growth_speed_mps);
  max_slack_m_ = std::max(max_slack_m_, s.slack_m);
  buckled_ = buckled_ || s.buckled;
  updateOutcomes();
  status_ = decide();
  return status_;
}

void Scenario::setProfiler(StepProfiler* profiler) {
  profiler_ = profiler;
  twin_->setProfiler(profiler);
}

void Scenario::updateOutcomes() {
  const Eigen::Vector3d tip = twin_->body().body().tipPosition();
  const double t = twin_->time();
  for (std::size_t i = 0; i < scene_.obstacles.size(); ++i) {
    const auto& o = scene_.obstacles[i];
    auto& out = outcomes_[i];
    if (!o.pass) continue;
    PassWindow& w = windows_[i];
    const bool past = o.pass->gate.isPast(tip);
    if (past && !w.was_past && !out.passed) {
      bool inside = false;
      if (w.aperture) {
        const Eigen::Vector3d local = w.hole.orientation.conjugate() * (tip - w.hole.position_m);
        inside = std::abs(local.y()) <= w.half_side_m && std::abs(local.z()) <= w.half_side_m;
      } else {
        const double d = tip.dot(w.lateral);
        inside = d >= w.lateral_min_m && d <= w.lateral_max_m;
      }
      if (inside) {
        out.passed = true;
        out.time_s = t;
      }
    }
    w.was_past = past;
  }
  for (auto& tr : tracked_) {
    const auto& o = scene_.obstacles[tr->obstacle];
    const btTransform& x = tr->body->getWorldTransform();
    const double cos_tilt = std::clamp(x.getBasis().getColumn(2).dot(tr->start_up), -1.0, 1.0);
    tr->knocked_over = tr->knocked_over || std::acos(cos_tilt) > o.knocked_over_tilt_rad;
    const btVector3 moved = x.getOrigin() - tr->start_position;
    const double horizontal = std::hypot(moved.x(), moved.y());
    tr->displaced = tr->displaced || horizontal > o.displaced_threshold_m;
  }
}

std::vector<scenes::ObstacleOutcome> Scenario::outcomes() const {
  std::vector<scenes::ObstacleOutcome> out = outcomes_;
  for (auto& o : out) {
    o.knocked_over = 0;
    o.displaced = 0;
  }
  for (const auto& tr : tracked_) {
    auto& o = out[tr->obstacle];
    if (tr->knocked_over) {
      ++o.knocked_over;
    } else if (tr->displaced) {
      ++o.displaced;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& pass = scene_.obstacles[i].pass;
    if (pass && pass->max_knocked_over >= 0 && out[i].knocked_over > pass->max_knocked_over) out[i].passed = false;
    // The base never moves: an everting robot leaves its body behind, so
    // the whole body never passes an obstacle (the paper's half points).
    out[i].whole_body_passed = false;
  }
  return out;
}

std::vector<scenes::Pose> Scenario::dynamicPoses() const {
  std::vector<scenes::Pose> poses;
  poses.reserve(tracked_.size());
  for (const auto& tr : tracked_) {
    const btTransform& x = tr->body->getWorldTransform();
    const btQuaternion q = x.getRotation();
    scenes::Pose p;
    p.position_m = {x.getOrigin().x(), x.getOrigin().y(), x.getOrigin().z()};
    p.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
    poses.push_back(p);
  }
  return poses;
}

RunStatus Scenario::decide() {
  const double t = twin_->time();
  const VineBody& body = twin_->body().body();
  // Goals.
  if (!scene_.goals.empty()) {
    bool all = true;
    for (const auto& g : scene_.goals) {
      bool met = false;
      if (const auto* gate = std::get_if<scenes::GoalTipPastGate>(&g.condition)) {
        met = gate->gate.isPast(body.tipPosition());
      } else if (const auto* len = std::get_if<scenes::GoalGrownLength>(&g.condition)) {
        met = body.grownLength() >= len->length_m;
      } else if (const auto* h = std::get_if<scenes::GoalTipHeight>(&g.condition)) {
        met = body.tipPosition().z() >= h->height_m;
      }
      all = all && met;
    }
    if (all) return RunStatus::GoalReached;
  }
  // E-stop held.
  estop_steps_ = readings_.estop ? estop_steps_ + 1 : 0;
  if (static_cast<double>(estop_steps_) * twin_->physicsStep() >= settings_.estop_end_s) return RunStatus::Estop;
  // Stall: growth commanded (knob, slider, grow) but no growth over a window.
  const bool commanded = readings_.r_p > 0 && readings_.r_m > 0 && readings_.direction < 0 && !readings_.estop;
  if (!commanded) {
    window_start_s_ = t;
    window_start_length_m_ = body.grownLength();
  } else if (t - window_start_s_ >= settings_.stall_window_s) {
    if (body.grownLength() - window_start_length_m_ < settings_.stall_min_growth_m) return RunStatus::Stalled;
    window_start_s_ = t;
    window_start_length_m_ = body.grownLength();
  }
  if (t >= duration_s_ - 0.5 * twin_->physicsStep()) {
    return scene_.goals.empty() ? RunStatus::Completed : RunStatus::Timeout;
  }
  return RunStatus::Running;
}

// --- Capture, restore and the operator override (scenario_state.h) ---

ScenarioState Scenario::capture() {
  ScenarioState s;
  s.twin = twin_->capture();
  s.readings = readings_;
  s.operator_input = operator_;
  s.outcomes = outcomes_;
  for (const PassWindow& w : windows_) s.gate_was_past.push_back(w.was_past);
  for (const auto& t : tracked_) {
    s.parts.push_back({t->knocked_over, t->displaced, t->body->getActivationState(), t->body->getDeactivationTime()});
  }
  s.status = status_;
  s.max_growth_speed_mps = max_speed_mps_;
  s.max_slack_m = max_slack_m_;
  s.buckled = buckled_;
  s.divergence = divergence_;
  s.stall_window_start_s = window_start_s_;
  s.stall_window_start_length_m = window_start_length_m_;
  s.estop_steps = estop_steps_;
  return s;
}

void Scenario::restore(const ScenarioState& s) {
  if (s.outcomes.size() != outcomes_.size() || s.gate_was_past.size() != windows_.size() ||
      s.parts.size() != tracked_.size()) {
    throw std::invalid_argument("the state belongs to a scene with other obstacles than '" + scene_.name + "'");
  }
  if (!s.operator_input && !scene_.teleop) {
    throw std::invalid_argument("the state replays a teleop, and scene '" + scene_.name + "' has none");
  }
  twin_->restore(s.twin);
  previous_tip_m_ = twin_->body().body().tipPosition();  // the runaway check's reference is the restored tip
  readings_ = s.readings;
  operator_ = s.operator_input;
  outcomes_ = s.outcomes;
  for (std::size_t i = 0; i < windows_.size(); ++i) windows_[i].was_past = s.gate_was_past[i];
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    tracked_[i]->knocked_over = s.parts[i].knocked_over;
    tracked_[i]->displaced = s.parts[i].displaced;
    tracked_[i]->body->forceActivationState(s.parts[i].activation_state);
    tracked_[i]->body->setDeactivationTime(s.parts[i].deactivation_time_s);
  }
  status_ = s.status;
  max_speed_mps_ = s.max_growth_speed_mps;
  max_slack_m_ = s.max_slack_m;
  buckled_ = s.buckled;
  divergence_ = s.divergence;
  window_start_s_ = s.stall_window_start_s;
  window_start_length_m_ = s.stall_window_start_length_m;
  estop_steps_ = s.estop_steps;
}

void Scenario::setOperator(const std::optional<scenes::OperatorState>& controls) {
  if (!controls && !scene_.teleop) throw std::logic_error("scene '" + scene_.name + "' has no teleop to hand back to");
  operator_ = controls;
}

}  // namespace vine::sim
