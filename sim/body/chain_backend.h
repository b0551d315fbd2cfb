// ChainBackend: how the discretised vine body is represented in the physics engine, behind one interface so the
// representation can be swapped (maximal-coordinate rigid bodies now; a multibody window later) without touching
// the laws in VineBody. Bullet-free interface; units SI; vectors in the world frame unless stated.
// Pieces: index 0..links()-1 are full links of nominal length l (local +x = tube axis, centre at mid-length),
// index links() is the growing tip body. Joint j connects piece j-1 (or the fixed base for j = 0) to piece j;
// joint links() is the tip's sliding joint.
// Ownership: the backend owns its engine objects; the world it lives in must outlive it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "sim/body/body_state.h"

namespace vine::sim {

struct JointCommand {
  Eigen::Vector3d torque_local_nm = Eigen::Vector3d::Zero();  // on piece j (reaction on j-1), mid-joint frame:
                                                              // x twist, y/z bending
  double bend_stiffness_impl_nm_per_rad = 0.0;                // implicit linearisation (see vine_joint.h)
  double twist_stiffness_impl_nm_per_rad = 0.0;
  double bend_damping_nms_per_rad = 0.0;
  double twist_damping_nms_per_rad = 0.0;
};

// Load a joint's constraint rows carried in the last step (world frame, on the proximal piece): the warm start
// of the next solve. Part of the state: a restored run needs it to continue bit-identically.
struct JointLoad {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
};

// A piece's contacts with the environment in the last step.
struct PieceContact {
  bool static_contact = false;   // touches static environment geometry
  bool dynamic_contact = false;  // touched by a dynamic environment body
  double hold_force_n = 0.0;     // sum over its static contacts of mu x normal force [N]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // force-weighted mean normal of those contacts (unit, or 0)
};

class ChainBackend {
 public:
  virtual ~ChainBackend() = default;

  // Rebuilds every piece from a snapshot (pieces.size() = links + 1), discarding the current ones; joint loads too.
  virtual void build(const BodyState& state) = 0;
  // Removes every piece and joint from the engine.
  virtual void clear() = 0;
  virtual int links() const = 0;
  virtual BodyKinematics kinematics(int piece) const = 0;
  // Relative rotation vector of joint j (x twist, y/z bending), in the joint frame [rad].
  virtual Eigen::Vector3d jointRotation(int joint) const = 0;
  virtual void commandJoint(int joint, const JointCommand& command) = 0;
  virtual JointLoad jointLoad(int joint) const = 0;
  virtual void setGrowthMotor(double speed_mps, double thrust_max_n, double hold_max_n) = 0;
  // Body gauge pressure [Pa], for laws the representation applies itself (contact squeeze, model/squeeze.h).
  virtual void setBodyPressure(double pressure_pa) = 0;
  // The pressure those laws were last applied for [Pa] (it may lag the last setBodyPressure): part of the state.
  virtual double contactPressure() const = 0;
  // Tip segment length s [m] measured from the current poses, and the motor force of the last step [N].
  virtual double tipExtension() const = 0;
  virtual double tipThrust() const = 0;
  // Turns the proximal l of the tip segment into a new full link, born at rest; the tip keeps moving.
  virtual void spawnLinkAtTip() = 0;
  // Inversion (retraction) at the tip: the last full link is removed and the tip body takes its place, as the tip
  // segment (of length l + the measured extension). Needs links() >= 1.
  virtual void removeLinkAtTip() = 0;
  virtual void setFrozen(int piece, bool frozen) = 0;
  virtual bool frozen(int piece) const = 0;
  // Per piece (pieces 0..links()).
  virtual void contacts(std::vector<PieceContact>& out) const = 0;
  // World rotation of joint j's mid frame: local joint torques (JointCommand::torque_local_nm) act along its columns.
  virtual Eigen::Matrix3d jointBasis(int joint) const = 0;
};

}  // namespace vine::sim
