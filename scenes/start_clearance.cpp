#include "scenes/start_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "scenes/schema.h"

namespace vine::scenes {

namespace {

using Eigen::Vector3d;

// Signed distance of a point (body frame) to a box of half extents h:
// negative inside.
double boxDistance(const Vector3d& p, const Vector3d& h) {
  const Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double cylinderDistance(const Vector3d& p, double radius, double half_height) {
  const Eigen::Vector2d q(std::hypot(p.x(), p.y()) - radius, std::abs(p.z()) - half_height);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Distance of p to triangle abc (closest point by Voronoi regions of the
// triangle, Ericson, Real-Time Collision Detection, 5.1.5).
double triangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

// Distance of a point (body frame) to a solid body: negative inside.
double solidDistance(const Body& body, const Vector3d& p) {
  if (const auto* box = std::get_if<BoxShape>(&body.shape)) return boxDistance(p, 0.5 * box->size_m);
  if (const auto* cyl = std::get_if<CylinderShape>(&body.shape)) {
    return cylinderDistance(p, cyl->radius_m, 0.5 * cyl->height_m);
  }
  if (const auto* sph = std::get_if<SphereShape>(&body.shape)) return p.norm() - sph->radius_m;
  return p.z();  // a plane
}

// Distance of the nearest of `points` (body frame) to the mesh's triangles
// when it is below `horizon`, else a value >= horizon. A triangle whose
// bounding box lies farther than the horizon from the points' bounding box
// along some axis is farther than that from every point, and is passed over
// with one box test instead of a distance per point: a 9300-triangle cave
// costs 9300 box tests, not 9300 distances for each of some 30 points.
double meshDistance(const TriangleMesh& mesh, const std::vector<Vector3d>& points, double horizon) {
  Eigen::AlignedBox3d near;
  for (const Vector3d& p : points) near.extend(p);
  near.min().array() -= horizon;
  near.max().array() += horizon;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices_m[t[0]];
    const Vector3d& b = mesh.vertices_m[t[1]];
    const Vector3d& c = mesh.vertices_m[t[2]];
    const Eigen::AlignedBox3d box(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
    if (!near.intersects(box)) continue;
    for (const Vector3d& p : points) best = std::min(best, triangleDistance(p, a, b, c));
  }
  return best;
}

// Distance of the nearest world point to a body (signed for solids,
// unsigned for a triangle mesh), exact below `horizon`.
double nearestDistance(const Body& body, const std::vector<Vector3d>& world_m, double horizon) {
  std::vector<Vector3d> local;
  for (const Vector3d& p : world_m) local.push_back(body.pose.orientation.conjugate() * (p - body.pose.position_m));
  if (const auto* mesh = std::get_if<MeshShape>(&body.shape)) return meshDistance(mesh->mesh, local, horizon);
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3d& p : local) best = std::min(best, solidDistance(body, p));
  return best;
}

SourceMark obstacleMark(const Node* list, const std::string& name) {
  if (list == nullptr || !list->isSequence()) return {};
  for (const Node& item : list->items) {
    const Node* n = item.find("name");
    if (n == nullptr || !n->isScalar() || n->text != name) continue;
    const Node* pose = item.find("pose");
    return pose != nullptr ? pose->mark : item.mark;
  }
  return {};
}

}  // namespace

void checkStartClearance(const Scene& scene, const Node* obstacle_list, const Node* robot_block, Diagnostics& diags) {
  const double r = scene.robot.body.body_radius_m;
  const double length = initialLength(scene.robot);
  const Vector3d base = scene.robot_base.position_m;
  const Vector3d axis = scene.robot_base.orientation * Vector3d::UnitX();
  // Points along the stub's axis, at most r/4 apart: the distance of the
  // axis is then found to within r/8, well inside the r/2 allowed.
  const int n = std::max(2, static_cast<int>(std::ceil(length / (0.25 * r))) + 1);
  std::vector<Vector3d> axis_points;
  for (int i = 0; i < n; ++i) axis_points.push_back(base + axis * (length * i / (n - 1)));
  const std::string stub = "the robot's first " + num(length) + " m of body (radius " + num(r) + " m) out of the base";

  double ground_clearance = std::numeric_limits<double>::infinity();
  for (const Vector3d& p : axis_points) ground_clearance = std::min(ground_clearance, p.z() - scene.ground.height_m);
  if (ground_clearance < 0.5 * r) {
    const Node* b = robot_block != nullptr ? robot_block->find("base") : nullptr;
    diags.error(b != nullptr ? b->mark : SourceMark{scene.source_path, 1, 1},
                "robot base: " + stub + " " +
                    (ground_clearance < 0.0 ? "starts below the ground (its axis " + num(-ground_clearance) + " m under it"
                                            : "sinks into the ground (its axis " + num(ground_clearance) + " m above it") +
                    "; at least " + num(0.5 * r) + " m above it needed)");
  }
  for (const Obstacle& o : scene.obstacles) {
    for (const Body& body : o.bodies) {
      const double nearest = nearestDistance(body, axis_points, 0.5 * r);
      if (!(nearest < 0.5 * r)) continue;
      SourceMark at = obstacleMark(obstacle_list, o.name);
      if (at.file.empty()) at = SourceMark{scene.source_path, 1, 1};
      const std::string part = body.name == o.name ? "" : " (part '" + body.name + "')";
      diags.error(at, "obstacle '" + o.name + "'" + part + " overlaps the robot's start: " + stub +
                          (nearest < 0.0 ? " starts inside it"
                                         : " comes within " + num(nearest) + " m of it; at least " + num(0.5 * r) +
                                               " m needed"));
      break;  // one message per obstacle
    }
  }
}

}  // namespace vine::scenes
