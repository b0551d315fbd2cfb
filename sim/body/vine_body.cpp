#include "sim/body/vine_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vine::sim {

namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); }
Eigen::Quaterniond quat(const std::array<double, 4>& xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

// Curvature toward-vector [1/m] of a joint from its rotation vector: a rotation about +z turns the axis toward +y,
// one about +y turns it toward -z (right-hand rule), and theta = kappa l.
Eigen::Vector2d curvatureOf(const Eigen::Vector3d& rotation, double l) {
  return Eigen::Vector2d(rotation.z(), -rotation.y()) / l;
}

// Torque on the distal piece [N m] about the joint axes (x twist, y, z) that drives bending toward m (y, z).
Eigen::Vector3d torqueOf(double twist_nm, const Eigen::Vector2d& toward_nm) {
  return Eigen::Vector3d(twist_nm, -toward_nm.y(), toward_nm.x());
}

// How often [steps] the tangent stiffness of the steering law is re-estimated, and the margin it gets in
// between: the implicit joint spring is stable for any k_impl >= tangent / 2 (vine_joint.h), so a factor 2 over
// a slightly stale tangent keeps a wide margin.
constexpr std::int64_t kTangentRefreshSteps = 8;
constexpr double kTangentMargin = 2.0;

}  // namespace

VineBody::VineBody(ChainBackend& chain, const model::RobotDescription& robot, const FreezeSettings& freeze,
                   double initial_length_m, const Eigen::Vector3d& base_position_m,
                   const Eigen::Quaterniond& base_orientation)
    : chain_(chain),
      robot_(robot),
      freeze_(freeze),
      actuators_(robot),
      bending_(robot),
      growth_(robot.link_length_m, initial_length_m),
      link_length_m_(robot.link_length_m),
      bend_damping_nms_(model::jointBendingDamping(robot, robot.link_length_m)),
      twist_stiffness_nm_(model::jointTorsionStiffness(robot, robot.link_length_m)) {
  const std::string problem = model::validate(robot);
  if (!problem.empty()) throw std::invalid_argument("VineBody: " + problem);
  BodyState s;
  s.links = growth_.links();
  s.tip_segment_m = growth_.tipSegmentLength();
  const Eigen::Matrix3d r = base_orientation.toRotationMatrix();
  const Eigen::Vector3d axis = r.col(0);
  auto at = [&](double centre_arclength_m) {
    PieceState p;
    const Eigen::Vector3d c = base_position_m + axis * centre_arclength_m;
    p.kinematics.position_m = {c.x(), c.y(), c.z()};
    p.kinematics.orientation_xyzw = {base_orientation.x(), base_orientation.y(), base_orientation.z(),
                                     base_orientation.w()};
    return p;
  };
  for (int i = 0; i < s.links; ++i) s.pieces.push_back(at((i + 0.5) * link_length_m_));
  s.pieces.push_back(at(growth_.grownLength() - 0.5 * link_length_m_));
  restore(s);
}

double VineBody::thrustLimit() const {
  const double end_load =
      std::max(0.0, inputs_.body_pressure_pa) * std::numbers::pi * robot_.body_radius_m * robot_.body_radius_m;
  return std::max(0.0, end_load - tip_tail_tension_n_);
}

void VineBody::updateTailTension(const BodyInputs& in) {
  const int n = chain_.links();
  tail_tension_n_.resize(static_cast<std::size_t>(n + 1));
  rotation_.resize(static_cast<std::size_t>(n + 1));
  // The body's turning between the base and joint j: the bend angles of the joints before it. The tip's sliding
  // joint (j = n) turns the tail too, but the plant's Theta (Twin::senseBody) sums the link joints only, and the
  // tip's tension is the one the plant balances, so it is left out here as there.
  double turned = 0.0;
  for (int j = 0; j <= n; ++j) {
    tail_tension_n_[static_cast<std::size_t>(j)] =
        model::tailTensionAt(in.tail_friction, in.tail_slide, in.tail_tension_n, turned, j * link_length_m_);
    rotation_[static_cast<std::size_t>(j)] = chain_.jointRotation(j);
    if (j < n) turned += curvatureOf(rotation_[static_cast<std::size_t>(j)], link_length_m_).norm() * link_length_m_;
  }
  tip_tail_tension_n_ =
      model::tailTensionAt(in.tail_friction, in.tail_slide, in.tail_tension_n, turned, growth_.grownLength());
}

double VineBody::holdingTension() const {
  return 0.5 * std::max(0.0, inputs_.body_pressure_pa) * std::numbers::pi * robot_.body_radius_m *
         robot_.body_radius_m;
}

Eigen::Vector3d VineBody::netJointMoment(int joint, const Eigen::Vector3d& rotation, const BodyInputs& in) const {
  const Eigen::Vector2d m = actuators_.netMoment(curvatureOf(rotation, link_length_m_), in.actuator_pressure_pa,
                                                 in.body_pressure_pa, tailTension(joint));
  return torqueOf(-twist_stiffness_nm_ * rotation.x(), m);
}

void VineBody::prepare(const BodyInputs& inputs, double h_s) {
  inputs_ = inputs;
  updateTailTension(inputs);
  const double thrust = thrustLimit();
  // Hold: the tail can restrain the tip with the stall tail tension p A / 2 (notes 1, Coad 2020).
  const double hold = holdingTension();
  // Retracting, the fold inverts only under the tail's pull, so the motor holds the tip back with up to the larger of
  // the holding tension and the tail tension that arrives at the tip. A fully retracted body stops at zero length.
  double speed = inputs.growth_speed_mps;
  if (speed < 0.0 && growth_.links() == 0) speed = std::max(speed, -std::max(0.0, chain_.tipExtension()) / h_s);
  const double pull = speed < 0.0 ? std::max(hold, tip_tail_tension_n_) : hold;
  chain_.setGrowthMotor(speed, thrust, pull);
  chain_.setBodyPressure(inputs.body_pressure_pa);
  const auto& pa = inputs.actuator_pressure_pa;
  const bool steering = !(pa[0] == pa[1] && pa[1] == pa[2]);
  // The bending law is concave, so its tangent never exceeds EI_eff; the actuators' tangent is estimated.
  const double body_tangent = bending_.preWrinkleStiffness(inputs.body_pressure_pa);
  const bool refresh = steps_ % kTangentRefreshSteps == 0;
  const int n = chain_.links();
  if (static_cast<int>(tangent_.size()) != n + 1) tangent_.assign(static_cast<std::size_t>(n + 1), 0.0);
  for (int j = 0; j <= n; ++j) {
    const bool a_frozen = j == 0 || chain_.frozen(j - 1);
    if (a_frozen && chain_.frozen(j)) continue;
    const Eigen::Vector3d& rot = rotation_[static_cast<std::size_t>(j)];
    const Eigen::Vector2d kappa = curvatureOf(rot, link_length_m_);
    const double tension = tailTension(j);
    const Eigen::Vector2d m = actuators_.netMoment(kappa, pa, inputs.body_pressure_pa, tension);
    double& tangent = tangent_[static_cast<std::size_t>(j)];
    if (!steering) {
      tangent = body_tangent;
    } else if (refresh || tangent == 0.0) {
      // Frobenius norm of the 2x2 Jacobian d m / d kappa (>= its spectral norm), by one-sided differences in
      // both directions along both axes (the law has kinks at the pouch force cap).
      const double d = 1e-3 + 1e-2 * kappa.norm();
      double frob2 = 0.0;
      for (int axis = 0; axis < 2; ++axis) {
        double col2 = 0.0;
        for (double sign : {1.0, -1.0}) {
          Eigen::Vector2d k2 = kappa;
          k2[axis] += sign * d;
          col2 = std::max(col2, (actuators_.netMoment(k2, pa, inputs.body_pressure_pa, tension) - m)
                                        .squaredNorm());
        }
        frob2 += col2;
      }
      tangent = kTangentMargin * std::max(std::sqrt(frob2) / d, body_tangent);
    }
    JointCommand c;
    c.torque_local_nm = torqueOf(-twist_stiffness_nm_ * rot.x(), m);
    c.bend_stiffness_impl_nm_per_rad = tangent / link_length_m_;
    c.twist_stiffness_impl_nm_per_rad = twist_stiffness_nm_;
    c.bend_damping_nms_per_rad = bend_damping_nms_;
    c.twist_damping_nms_per_rad = bend_damping_nms_;
    chain_.commandJoint(j, c);
  }
}

void VineBody::finish(double h_s) {
  // Growing or holding, the measured tip segment is booked with a floor just above 0, so solver jitter right after a
  // spawn (s ~ 0) cannot make the bookkeeping remove the link that was just born; only inversion removes links.
  const bool inverting = inputs_.growth_speed_mps < 0.0;
  const double s_measured = inverting ? chain_.tipExtension() : std::max(chain_.tipExtension(), 1e-6 * link_length_m_);
  const model::GrowthKinematics::Step g = growth_.grow(s_measured - growth_.tipSegmentLength());
  for (int k = 0; k < g.links_spawned; ++k) chain_.spawnLinkAtTip();
  for (int k = 0; k < g.links_removed; ++k) chain_.removeLinkAtTip();
  const std::size_t pieces = static_cast<std::size_t>(chain_.links() + 1);
  rest_time_s_.resize(pieces, 0.0);
  rest_anchor_.resize(pieces, RestAnchor{});
  hold_force_n_.resize(pieces, 0.0);
  hold_normal_.resize(pieces, Eigen::Vector3d::Zero());
  if (freeze_.enabled) updateFreezing(h_s);
  ++steps_;
}

double VineBody::steeredReach(int piece, double hold_n) const {
  const Eigen::Vector3d m = netJointMoment(piece, chain_.jointRotation(piece), inputs_);
  const double moment = std::hypot(m.y(), m.z());
  const double friction_npm = hold_n / link_length_m_;
  if (friction_npm <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(freeze_.min_distance_from_tip_m, 2.0 * std::sqrt(moment / friction_npm));
}

bool VineBody::loadsExceedHold(int i, const Hold& hold, const Eigen::Vector3d& normal) const {
  const int n = chain_.links();
  const auto frozenPiece = [&](int piece) { return piece < 0 || chain_.frozen(piece); };  // -1: the fixed base
  const BodyKinematics k = chain_.kinematics(i);
  const Eigen::Vector3d centre = vec(k.position_m);
  const Eigen::Quaterniond q = quat(k.orientation_xyzw);
  const Eigen::Vector3d half = 0.5 * link_length_m_ * (q * Eigen::Vector3d::UnitX());
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  bool boundary = false;
  // Joint i (piece i is its B, at its proximal end) and joint i + 1 (piece i is its A, at its distal end). The law's
  // torque acts +on B and -on A; a joint's carried load (JointLoad) is on A, its reaction on B. A joint between two
  // static pieces is inside the frozen stretch: it has no constraint load, but its law still acts on the piece.
  for (int j : {i, i + 1}) {
    if (j > n) continue;
    const bool piece_is_b = j == i;
    const double sign = piece_is_b ? 1.0 : -1.0;
    // Both joints' laws load the piece. A joint inside the stretch is held rigid, and its law is the moment the bent
    // body carries through it, so a stretch frozen in a uniform bend passes its neighbour's moment on unbalanced
    // (without it, every boundary of a bent stretch read its neighbour's whole moment as a load: measured, 1e-4 to
    // 5e-3 N m in the course at 85 s). Its constraint rows are gone, so only the law.
    moment += sign * chain_.jointBasis(j) * netJointMoment(j, chain_.jointRotation(j), inputs_);
    if (frozenPiece(j - 1) && frozenPiece(j)) continue;
    boundary = true;
    const JointLoad load = chain_.jointLoad(j);
    const Eigen::Vector3d f = -sign * load.force_n;
    force += f;
    moment += -sign * load.torque_nm + (centre + (piece_is_b ? -half : half) - centre).cross(f);
  }
  if (!boundary) return false;
  const Eigen::Vector3d tangential = force - force.dot(normal) * normal;
  // A piece standing on its end (its axis along the normal) has no axial direction in the contact plane.
  const Eigen::Vector3d in_plane = half - half.dot(normal) * normal;
  const Eigen::Vector3d axis = in_plane.norm() > 1e-9 ? Eigen::Vector3d(in_plane.normalized()) : Eigen::Vector3d::Zero();
  const double axial = std::abs(tangential.dot(axis));
  const double lateral = (tangential - tangential.dot(axis) * axis).norm();
  return axial > hold.axial_n || lateral > hold.lateral_n ||
         std::abs(moment.dot(normal)) > 0.25 * hold.lateral_n * hold.length_m;
}

void VineBody::updateFreezing(double h_s) {
  chain_.contacts(contacts_);
  const int n = chain_.links();
  auto speed = [&](int piece) { return vec(chain_.kinematics(piece).linear_velocity_mps).norm(); };
  // Decide every wake against this step's state first, then wake: waking one piece changes its neighbours' joints.
  // A frozen piece's timer counts how long its loads have exceeded its hold: a joint that has just been enabled
  // (its neighbour woke) starts its rows cold, and its first solve is a transient, not a load (waking on it woke
  // the next piece, and so on down the whole stretch: measured).
  // Axially the tube is stiff (its wall is in tension), so an axial load at a frozen stretch's boundary is shared by
  // the friction of the whole stretch (mu N summed over its contiguous frozen pieces); laterally it bends, so a load
  // across it and a moment are held near the boundary, by the friction of the stretch's pieces within hold_window_m
  // of it and its couple mu N L / 4 over the length L they span. Per piece in every direction would not do: the
  // loads of a rigid chain lying on a frictional floor are statically indeterminate, and the solver's split between
  // the joint rows and each link's friction says nothing about what the body can carry (measured: a straight 3 m
  // body at rest, unactuated, had the net axial joint force on its lying links at 1.0-1.2 x mu N, and 5 of its 60
  // freezable links stayed frozen; with the stretch's hold axially, 60). Judged across by the boundary piece's own
  // friction (0.004 N, couple 3e-5 N m), the course's stretches woke as they formed (1-12 % of the still pieces 1-3 m
  // from the base frozen at 85-90 s; with the window, 98-100 %). The whole stretch's friction across the body held
  // stretches frozen while the operator steered (BodySim.FreezingKeepsTipTrajectory's tip 1.42 % of its travel off
  // the unfrozen path; with the window, 0.16 %).
  const int reach = std::max(1, static_cast<int>(std::lround(freeze_.hold_window_m / link_length_m_)));
  std::vector<Hold>& holds = holds_;
  holds.assign(static_cast<std::size_t>(n) + 1, Hold{});
  for (int a = 0; a < n;) {
    if (!chain_.frozen(a)) {
      ++a;
      continue;
    }
    int b = a;
    double hold = 0.0;
    while (b < n && chain_.frozen(b)) hold += hold_force_n_[static_cast<std::size_t>(b++)];
    for (int k = a; k < b; ++k) {
      Hold& h = holds[static_cast<std::size_t>(k)];
      h.axial_n = hold;
      const int from = std::max(a, k - reach + 1);
      const int to = std::min(b, k + reach);
      for (int q = from; q < to; ++q) h.lateral_n += hold_force_n_[static_cast<std::size_t>(q)];
      h.length_m = (to - from) * link_length_m_;
    }
    a = b;
  }
  std::vector<int> wake;
  for (int i = 0; i < n; ++i) {
    if (!chain_.frozen(i)) continue;
    double& overloaded = rest_time_s_[static_cast<std::size_t>(i)];
    const std::size_t p = static_cast<std::size_t>(i);
    const bool over = loadsExceedHold(i, holds[p], hold_normal_[p]);
    overloaded = over ? overloaded + h_s : 0.0;
    // Retraction brings the tip back toward frozen links: the tip's steerable reach is never frozen.
    const bool near_tip = growth_.grownLength() - (i + 1) * link_length_m_ < steeredReach(i, hold_force_n_[p]);
    bool w = near_tip || contacts_[static_cast<std::size_t>(i)].dynamic_contact ||
             overloaded >= freeze_.overload_time_s;
    for (int nb : {i - 1, i + 1}) {
      if (nb >= 0 && nb <= n && !chain_.frozen(nb) && speed(nb) > freeze_.wake_speed_mps) w = true;
    }
    if (w) wake.push_back(i);
  }
  for (int i : wake) {
    chain_.setFrozen(i, false);
    rest_time_s_[static_cast<std::size_t>(i)] = 0.0;
  }
  const double length = growth_.grownLength();
  // The mean of mu N over the window around each piece, and the window's mean normal weighted by it (running sums;
  // frozen pieces count what held them).
  const int half = static_cast<int>(std::lround(0.5 * freeze_.hold_window_m / link_length_m_));
  std::vector<double>& local_hold = local_hold_n_;
  std::vector<Eigen::Vector3d>& local_normal = local_normal_;
  local_hold.assign(static_cast<std::size_t>(n), 0.0);
  local_normal.assign(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  const auto hold_of = [&](int k) {
    const std::size_t q = static_cast<std::size_t>(k);
    return chain_.frozen(k) ? hold_force_n_[q] : contacts_[q].hold_force_n;
  };
  const auto normal_of = [&](int k) {
    const std::size_t q = static_cast<std::size_t>(k);
    return Eigen::Vector3d(hold_of(k) * (chain_.frozen(k) ? hold_normal_[q] : contacts_[q].normal));
  };
  double window = 0.0;
  Eigen::Vector3d window_normal = Eigen::Vector3d::Zero();
  for (int k = 0; k < std::min(n, half); ++k) {
    window += hold_of(k);
    window_normal += normal_of(k);
  }
  for (int i = 0; i < n; ++i) {
    if (i + half < n) {
      window += hold_of(i + half);
      window_normal += normal_of(i + half);
    }
    if (i - half - 1 >= 0) {
      window -= hold_of(i - half - 1);
      window_normal -= normal_of(i - half - 1);
    }
    const int count = std::min(n - 1, i + half) - std::max(0, i - half) + 1;
    const std::size_t p = static_cast<std::size_t>(i);
    local_hold[p] = std::max(0.0, window / count);
    if (window_normal.norm() > 1e-12) local_normal[p] = window_normal.normalized();
  }
  for (int i = 0; i < n; ++i) {
    if (chain_.frozen(i)) continue;
    const std::size_t p = static_cast<std::size_t>(i);
    double& rest = rest_time_s_[p];
    const BodyKinematics k = chain_.kinematics(i);
    const bool far = length - (i + 1) * link_length_m_ >= steeredReach(i, local_hold[p]);
    const bool calm = vec(k.linear_velocity_mps).norm() < freeze_.rest_peak_speed_mps &&
                      vec(k.angular_velocity_radps).norm() < freeze_.rest_peak_angular_speed_radps;
    const PieceContact& c = contacts_[p];
    if (!(far && calm && c.static_contact && local_hold[p] > 0.0 && local_normal[p].norm() > 0.0)) {
      rest = 0.0;
      continue;
    }
    RestAnchor& anchor = rest_anchor_[p];
    if (rest > 0.0) {
      const double moved = (vec(k.position_m) - vec(anchor.position_m)).norm();
      const double turned = quat(k.orientation_xyzw).angularDistance(quat(anchor.orientation_xyzw));
      if (moved > freeze_.rest_speed_mps * freeze_.rest_time_s ||
          turned > freeze_.rest_angular_speed_radps * freeze_.rest_time_s) {
        rest = 0.0;  // it moved: a new window from here
      }
    }
    if (rest == 0.0) anchor = RestAnchor{k.position_m, k.orientation_xyzw};
    rest += h_s;
    if (rest >= freeze_.rest_time_s) {
      hold_force_n_[p] = local_hold[p];
      hold_normal_[p] = local_normal[p];
      rest = 0.0;  // from now on the overload timer
      chain_.setFrozen(i, true);
    }
  }
}

int VineBody::frozenLinks() const {
  int count = 0;
  for (int i = 0; i < chain_.links(); ++i) count += chain_.frozen(i) ? 1 : 0;
  return count;
}

BodyState VineBody::capture() const {
  BodyState s;
  s.steps = steps_;
  s.links = growth_.links();
  s.tip_segment_m = growth_.tipSegmentLength();
  s.contact_pressure_pa = chain_.contactPressure();
  for (int i = 0; i <= chain_.links(); ++i) {
    PieceState p;
    p.kinematics = chain_.kinematics(i);
    p.frozen = chain_.frozen(i);
    const std::size_t k = static_cast<std::size_t>(i);
    p.rest_time_s = k < rest_time_s_.size() ? rest_time_s_[k] : 0.0;
    p.rest_anchor = k < rest_anchor_.size() ? rest_anchor_[k] : RestAnchor{};
    p.hold_force_n = k < hold_force_n_.size() ? hold_force_n_[k] : 0.0;
    const Eigen::Vector3d nrm = k < hold_normal_.size() ? hold_normal_[k] : Eigen::Vector3d::Zero();
    p.hold_normal = {nrm.x(), nrm.y(), nrm.z()};
    const JointLoad load = chain_.jointLoad(i);
    p.joint_force_n = {load.force_n.x(), load.force_n.y(), load.force_n.z()};
    p.joint_torque_nm = {load.torque_nm.x(), load.torque_nm.y(), load.torque_nm.z()};
    s.pieces.push_back(p);
  }
  return s;
}

void VineBody::restore(const BodyState& s) {
  if (static_cast<int>(s.pieces.size()) != s.links + 1) throw std::invalid_argument("BodyState: pieces != links+1");
  growth_ = model::GrowthKinematics(link_length_m_, s.links * link_length_m_ + s.tip_segment_m);
  if (growth_.links() != s.links) throw std::invalid_argument("BodyState: inconsistent growth bookkeeping");
  steps_ = s.steps;
  rest_time_s_.clear();
  rest_anchor_.clear();
  hold_force_n_.clear();
  hold_normal_.clear();
  for (const PieceState& p : s.pieces) {
    rest_time_s_.push_back(p.rest_time_s);
    rest_anchor_.push_back(p.rest_anchor);
    hold_force_n_.push_back(p.hold_force_n);
    hold_normal_.push_back(vec(p.hold_normal));
  }
  tangent_.clear();
  chain_.build(s);
}

Eigen::Vector3d VineBody::piecePosition(int piece) const { return vec(chain_.kinematics(piece).position_m); }

Eigen::Vector3d VineBody::tipDirection() const {
  const auto& q = chain_.kinematics(chain_.links()).orientation_xyzw;
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix().col(0);
}

Eigen::Vector3d VineBody::tipPosition() const {
  return piecePosition(chain_.links()) + 0.5 * link_length_m_ * tipDirection();
}

Eigen::Vector2d VineBody::jointCurvature(int joint) const {
  return curvatureOf(chain_.jointRotation(joint), link_length_m_);
}

}  // namespace vine::sim
