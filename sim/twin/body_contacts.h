// body_contacts: the vine body's contact points after the last physics step,
// read from Bullet's contact manifolds, with the forces the solver applied.
//
// One entry per manifold point that involves a vine piece: the piece (links
// 0..links-1, then the tip body), what it touches (static geometry, a dynamic
// environment body by its index in insertion order = scene order, or another
// piece), where, and the force on the piece: the normal impulse and the
// friction impulses of the step divided by the step h. For a piece-piece
// contact the lower piece index is `piece`.
//
// Units: SI, world frame. Value types; reading does not change the world.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vine::sim {

class VineSim;

struct BodyContact {
  int piece = 0;             // vine piece index
  int other_piece = -1;      // the other vine piece, or -1
  int other_dynamic = -1;    // the dynamic environment body, or -1 (both -1: static geometry)
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // on the piece's surface [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, from the other body into the piece
  double normal_force_n = 0.0;                        // >= 0 [N]
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  // normal + friction force on the piece [N]
  double depth_m = 0.0;                               // penetration, >= 0 [m]
};

// h_s: the step the impulses were applied over [s] (> 0).
std::vector<BodyContact> bodyContacts(VineSim& body, double h_s);

}  // namespace vine::sim
