#include "sim/render/scene_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vine::render {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kBodySides = 24;      // ring vertices of the main tube
constexpr int kActuatorSides = 10;  // ring vertices of an actuator tube
constexpr double kTurnPerSampleRad = 6.0 * kPi / 180.0;
constexpr int kMaxSubsamples = 8;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void requireFinitePose(const RenderPose& p, const std::string& what) {
  if (!finite(p.position_m) || !p.orientation.coeffs().allFinite() || p.orientation.norm() < 1e-9) {
    throw std::invalid_argument(what + ": pose is not finite or its quaternion is zero");
  }
}

void requirePositive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(what + " must be positive and finite");
}

// A unit vector orthogonal to n.
Eigen::Vector3d anyOrthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(a).normalized();
}

// Point on the centripetal Catmull-Rom segment p1 -> p2 at fraction s in [0, 1]
// (Barry-Goldman pyramid; knot spacing = sqrt of the chord length).
Eigen::Vector3d catmullRom(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                           const Eigen::Vector3d& p3, double s) {
  const auto knot = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::max(std::sqrt((b - a).norm()), 1e-6);
  };
  const double t0 = 0.0;
  const double t1 = t0 + knot(p0, p1);
  const double t2 = t1 + knot(p1, p2);
  const double t3 = t2 + knot(p2, p3);
  const double t = t1 + s * (t2 - t1);
  const Eigen::Vector3d a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
  const Eigen::Vector3d a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
  const Eigen::Vector3d a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
  const Eigen::Vector3d b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
  const Eigen::Vector3d b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
  return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return 0.0;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// A ring of `sides` vertices around centre in the plane (u, v); returns the first index.
std::uint32_t addRing(MeshBuffer& out, const Eigen::Vector3d& centre, const Eigen::Vector3d& u,
                      const Eigen::Vector3d& v, double radius, int sides, const Rgb& colour) {
  const auto first = static_cast<std::uint32_t>(out.vertexCount());
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * kPi * k / sides;
    const Eigen::Vector3d n = std::cos(a) * u + std::sin(a) * v;
    out.addVertex(centre + radius * n, n, colour);
  }
  return first;
}

// Quads between consecutive rings of equal size.
void stitchRings(MeshBuffer& out, std::uint32_t a, std::uint32_t b, int sides) {
  const auto n = static_cast<std::uint32_t>(sides);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t k1 = (k + 1) % n;
    out.addTriangle(a + k, b + k, b + k1);
    out.addTriangle(a + k, b + k1, a + k1);
  }
}

// A flat disc closing a tube end, facing `n`.
void addDisc(MeshBuffer& out, const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
             const Eigen::Vector3d& n, double radius, int sides, const Rgb& colour) {
  const std::uint32_t c = out.addVertex(centre, n, colour);
  const auto first = static_cast<std::uint32_t>(out.vertexCount());
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * kPi * k / sides;
    out.addVertex(centre + radius * (std::cos(a) * u + std::sin(a) * v), n, colour);
  }
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::uint32_t k = 0; k < s; ++k) out.addTriangle(c, first + k, first + (k + 1) % s);
}

// A surface of revolution about `axis` through `origin`: profile points
// (axial offset, radius, axial normal component, radial normal component).
struct ProfilePoint {
  double x, r, nx, nr;
};
void addRevolution(MeshBuffer& out, const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                   const Eigen::Vector3d& u, const Eigen::Vector3d& v, const std::vector<ProfilePoint>& profile,
                   int sides, const Rgb& colour) {
  std::uint32_t prev = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto first = static_cast<std::uint32_t>(out.vertexCount());
    const ProfilePoint& p = profile[i];
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * kPi * k / sides;
      const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
      out.addVertex(origin + p.x * axis + p.r * radial, (p.nx * axis + p.nr * radial).normalized(), colour);
    }
    if (i > 0) stitchRings(out, prev, first, sides);
    prev = first;
  }
}

void addBox(MeshBuffer& out, const RenderPose& pose, const Eigen::Vector3d& h, const Rgb& colour) {
  const Eigen::Matrix3d r = pose.orientation.normalized().toRotationMatrix();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const Eigen::Vector3d n_local = sign * Eigen::Vector3d::Unit(axis);
      const int ia = (axis + 1) % 3, ib = (axis + 2) % 3;
      const Eigen::Vector3d n = r * n_local;
      std::uint32_t idx[4];
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3d p_local = n_local.cwiseProduct(h);
        p_local[ia] = corners[c][0] * h[ia];
        p_local[ib] = corners[c][1] * h[ib];
        idx[c] = out.addVertex(pose.position_m + r * p_local, n, colour);
      }
      out.addTriangle(idx[0], idx[1], idx[2]);
      out.addTriangle(idx[0], idx[2], idx[3]);
    }
  }
}

void addCylinder(MeshBuffer& out, const RenderPose& pose, double radius, double height, const Rgb& colour,
                 int sides) {
  const Eigen::Matrix3d r = pose.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d ax = r.col(2), u = r.col(0), v = r.col(1);
  const Eigen::Vector3d bottom = pose.position_m - 0.5 * height * ax;
  const Eigen::Vector3d top = pose.position_m + 0.5 * height * ax;
  stitchRings(out, addRing(out, bottom, u, v, radius, sides, colour), addRing(out, top, u, v, radius, sides, colour),
              sides);
  addDisc(out, bottom, u, v, -ax, radius, sides, colour);
  addDisc(out, top, u, v, ax, radius, sides, colour);
}

void addSphere(MeshBuffer& out, const Eigen::Vector3d& centre, double radius, const Rgb& colour) {
  constexpr int kStacks = 12, kSlices = 24;
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= kStacks; ++i) {
    const double phi = kPi * i / kStacks;  // from -z pole to +z pole
    profile.push_back({-radius * std::cos(phi), radius * std::sin(phi), -std::cos(phi), std::sin(phi)});
  }
  addRevolution(out, centre, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), profile,
                kSlices, colour);
}

}  // namespace

std::uint32_t MeshBuffer::addVertex(const Eigen::Vector3d& p_m, const Eigen::Vector3d& n, const Rgb& c) {
  const auto index = static_cast<std::uint32_t>(vertexCount());
  vertices.insert(vertices.end(), {static_cast<float>(p_m.x()), static_cast<float>(p_m.y()),
                                   static_cast<float>(p_m.z()), static_cast<float>(n.x()),
                                   static_cast<float>(n.y()), static_cast<float>(n.z()),
                                   static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)});
  return index;
}

Eigen::Vector3d MeshBuffer::position(std::size_t i) const {
  const float* v = vertices.data() + i * kFloatsPerVertex;
  return {v[0], v[1], v[2]};
}

std::vector<TubeSample> sampleCentreline(const std::vector<RenderPose>& frames) {
  std::vector<TubeSample> out;
  const std::size_t n = frames.size();
  if (n < 2) return out;
  // Ghost points beyond the ends: the neighbour mirrored in the plane normal
  // to the end frame's axis (its +x is the tube tangent there). On a circular
  // arc this is exactly the next point of the circle; on a straight tube it
  // continues the chord; either way the curve leaves each end along its frame.
  const auto ghost = [](const RenderPose& end, const Eigen::Vector3d& neighbour_m) -> Eigen::Vector3d {
    const Eigen::Vector3d t = end.orientation.normalized() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d d = neighbour_m - end.position_m;
    return end.position_m + d - 2.0 * d.dot(t) * t;
  };
  const auto pos = [&](std::ptrdiff_t i) -> Eigen::Vector3d {
    if (i < 0) return ghost(frames[0], frames[1].position_m);
    if (i >= static_cast<std::ptrdiff_t>(n)) return ghost(frames[n - 1], frames[n - 2].position_m);
    return frames[static_cast<std::size_t>(i)].position_m;
  };
  struct Raw {
    Eigen::Vector3d centre;
    Eigen::Quaterniond frame;
  };
  std::vector<Raw> raw;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto si = static_cast<std::ptrdiff_t>(i);
    const Eigen::Vector3d p0 = pos(si - 1), p1 = pos(si), p2 = pos(si + 1), p3 = pos(si + 2);
    const double turn = std::max(angleBetween(p1 - p0, p2 - p1), angleBetween(p2 - p1, p3 - p2));
    const int sub = std::clamp(static_cast<int>(std::ceil(turn / kTurnPerSampleRad)), 1, kMaxSubsamples);
    const Eigen::Quaterniond q1 = frames[i].orientation.normalized();
    const Eigen::Quaterniond q2 = frames[i + 1].orientation.normalized();
    for (int k = 0; k < sub; ++k) {
      const double s = static_cast<double>(k) / sub;
      raw.push_back({catmullRom(p0, p1, p2, p3, s), q1.slerp(s, q2)});
    }
  }
  raw.push_back({frames[n - 1].position_m, frames[n - 1].orientation.normalized()});

  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Eigen::Vector3d tangent = raw[std::min(i + 1, raw.size() - 1)].centre - raw[i == 0 ? 0 : i - 1].centre;
    if (tangent.norm() < 1e-12) tangent = raw[i].frame * Eigen::Vector3d::UnitX();
    tangent.normalize();
    Eigen::Vector3d side = raw[i].frame * Eigen::Vector3d::UnitY();
    side -= side.dot(tangent) * tangent;
    if (side.norm() < 1e-6) {
      side = raw[i].frame * Eigen::Vector3d::UnitZ();
      side -= side.dot(tangent) * tangent;
    }
    side = side.norm() < 1e-6 ? anyOrthogonal(tangent) : side.normalized();
    out.push_back({raw[i].centre, tangent, side, tangent.cross(side)});
  }
  return out;
}

Rgb actuatorColour(double pressure_pa, double pressure_max_pa) {
  const double t = pressure_max_pa > 0.0 ? std::clamp(pressure_pa / pressure_max_pa, 0.0, 1.0) : 0.0;
  const Rgb empty{0.72, 0.74, 0.78}, full{0.92, 0.22, 0.08};
  return {empty.r + t * (full.r - empty.r), empty.g + t * (full.g - empty.g), empty.b + t * (full.b - empty.b)};
}

void appendRobot(const RenderRobot& robot, MeshBuffer& out, MeshBuffer* cap_shell) {
  if (robot.base) {
    requireFinitePose(robot.base->pose, "base station");
    requirePositive(robot.base->radius_m, "base station radius");
    requirePositive(robot.base->length_m, "base station length");
    addCylinder(out, robot.base->pose, robot.base->radius_m, robot.base->length_m, robot.base->colour, 40);
  }
  if (robot.frames.empty()) return;
  if (robot.frames.size() < 2) throw std::invalid_argument("robot: needs at least two centreline frames, got 1");
  for (std::size_t i = 0; i < robot.frames.size(); ++i) requireFinitePose(robot.frames[i], "robot frame " + std::to_string(i));
  requirePositive(robot.body_radius_m, "robot body radius");
  requirePositive(robot.actuator_radius_m, "robot actuator radius");
  const std::vector<TubeSample> samples = sampleCentreline(robot.frames);

  // Main tube, closed at the base and rounded (a hemisphere) at the everting tip.
  const double R = robot.body_radius_m;
  std::uint32_t prev = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TubeSample& s = samples[i];
    const std::uint32_t ring = addRing(out, s.centre_m, s.side, s.normal, R, kBodySides, robot.body_colour);
    if (i > 0) stitchRings(out, prev, ring, kBodySides);
    prev = ring;
  }
  const TubeSample& first = samples.front();
  addDisc(out, first.centre_m, first.side, first.normal, -first.tangent, R, kBodySides, robot.body_colour);
  const TubeSample& last = samples.back();
  std::vector<ProfilePoint> dome;
  for (int k = 0; k <= 6; ++k) {
    const double a = 0.5 * kPi * k / 6.0;
    dome.push_back({R * std::sin(a), R * std::cos(a), std::sin(a), std::cos(a)});
  }
  addRevolution(out, last.centre_m, last.tangent, last.side, last.normal, dome, kBodySides, robot.body_colour);

  // Actuator tubes, taped along the outside: centres slightly inside R + r so
  // that the flattened tubes look attached.
  const double r_a = robot.actuator_radius_m;
  for (int j = 0; j < 3; ++j) {
    const double psi = robot.actuator_angle_rad[static_cast<std::size_t>(j)];
    const Rgb colour = actuatorColour(robot.actuator_pressure_pa[static_cast<std::size_t>(j)],
                                      robot.actuator_pressure_max_pa);
    std::uint32_t prev_ring = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const TubeSample& s = samples[i];
      const Eigen::Vector3d radial = std::cos(psi) * s.side + std::sin(psi) * s.normal;
      const Eigen::Vector3d c = s.centre_m + (R + 0.9 * r_a) * radial;
      const std::uint32_t ring = addRing(out, c, s.side, s.normal, r_a, kActuatorSides, colour);
      if (i > 0) stitchRings(out, prev_ring, ring, kActuatorSides);
      prev_ring = ring;
    }
    for (const TubeSample* s : {&first, &last}) {
      const Eigen::Vector3d radial = std::cos(psi) * s->side + std::sin(psi) * s->normal;
      const Eigen::Vector3d n = s == &first ? Eigen::Vector3d(-s->tangent) : s->tangent;
      addDisc(out, s->centre_m + (R + 0.9 * r_a) * radial, s->side, s->normal, n, r_a, kActuatorSides, colour);
    }
  }

  if (robot.tip_cap) {
    const TipCap& cap = *robot.tip_cap;
    requirePositive(cap.inner_diameter_m, "tip cap inner diameter");
    requirePositive(cap.length_m, "tip cap length");
    if (!(cap.opacity > 0.0 && cap.opacity <= 1.0)) throw std::invalid_argument("tip cap opacity must be in (0, 1]");
    const RenderPose& tip = robot.frames.back();
    const Eigen::Matrix3d r = tip.orientation.normalized().toRotationMatrix();
    const double ro = 0.5 * cap.inner_diameter_m + std::max(cap.wall_m, 0.0);
    // Bullet nose: a half ellipsoid of length nose_m; the sleeve takes the rest.
    const double nose = std::min(std::max(cap.nose_m, 1e-3), cap.length_m);
    const double sleeve = cap.length_m - nose;
    if (cap_shell != nullptr) {
      std::vector<ProfilePoint> profile{{-sleeve, ro, 0.0, 1.0}};
      for (int k = 0; k <= 8; ++k) {
        const double a = 0.5 * kPi * k / 8.0;
        const double x = nose * std::sin(a), rad = ro * std::cos(a);
        // Ellipse normal ~ (x / a^2, r / b^2).
        profile.push_back({x, rad, x / (nose * nose), rad / (ro * ro)});
      }
      addRevolution(*cap_shell, tip.position_m, r.col(0), r.col(1), r.col(2), profile, 32, cap.colour);
    }
    // The rims: bands just outside the shell at the sleeve's open end and at
    // the mount ring where the sleeve meets the nose.
    const double band = std::clamp(cap.rim_m, 1e-4, 0.5 * std::max(sleeve, 2e-4));
    const double rr = ro * 1.01;
    for (const double x0 : {-sleeve, -band}) {
      addRevolution(out, tip.position_m, r.col(0), r.col(1), r.col(2), {{x0, rr, 0.0, 1.0}, {x0 + band, rr, 0.0, 1.0}},
                    32, cap.rim_colour);
    }
  }
}

void appendPrimitive(const Primitive& p, MeshBuffer& out) {
  const std::string what = "primitive '" + p.name + "'";
  requireFinitePose(p.pose, what);
  switch (p.shape) {
    case PrimitiveShape::Box:
      for (int i = 0; i < 3; ++i) requirePositive(p.half_extents_m[i], what + " half extent");
      addBox(out, p.pose, p.half_extents_m, p.colour);
      break;
    case PrimitiveShape::Cylinder:
      requirePositive(p.radius_m, what + " radius");
      requirePositive(p.height_m, what + " height");
      addCylinder(out, p.pose, p.radius_m, p.height_m, p.colour, 32);
      break;
    case PrimitiveShape::Sphere:
      requirePositive(p.radius_m, what + " radius");
      addSphere(out, p.pose.position_m, p.radius_m, p.colour);
      break;
    case PrimitiveShape::Plane: {
      requirePositive(p.half_extents_m.x(), what + " half extent x");
      requirePositive(p.half_extents_m.y(), what + " half extent y");
      const Eigen::Matrix3d r = p.pose.orientation.normalized().toRotationMatrix();
      const Eigen::Vector3d hx = p.half_extents_m.x() * r.col(0), hy = p.half_extents_m.y() * r.col(1);
      const Eigen::Vector3d c = p.pose.position_m, n = r.col(2);
      const std::uint32_t a = out.addVertex(c - hx - hy, n, p.colour), b = out.addVertex(c + hx - hy, n, p.colour);
      const std::uint32_t d = out.addVertex(c + hx + hy, n, p.colour), e = out.addVertex(c - hx + hy, n, p.colour);
      out.addTriangle(a, b, d);
      out.addTriangle(a, d, e);
      break;
    }
  }
}

void appendMesh(const RenderMesh& m, MeshBuffer& out) {
  const std::string what = "mesh '" + m.name + "'";
  requireFinitePose(m.pose, what);
  const Eigen::Matrix3d r = m.pose.orientation.normalized().toRotationMatrix();
  for (const auto& tri : m.triangles) {
    for (const auto i : tri) {
      if (i >= m.vertices_m.size()) {
        throw std::invalid_argument(what + ": triangle index " + std::to_string(i) + " >= vertex count " +
                                    std::to_string(m.vertices_m.size()));
      }
    }
    const Eigen::Vector3d a = m.pose.position_m + r * m.vertices_m[tri[0]];
    const Eigen::Vector3d b = m.pose.position_m + r * m.vertices_m[tri[1]];
    const Eigen::Vector3d c = m.pose.position_m + r * m.vertices_m[tri[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (cross.norm() < 1e-18) continue;  // degenerate: no area to shade
    const Eigen::Vector3d n = cross.normalized();
    out.addTriangle(out.addVertex(a, n, m.colour), out.addVertex(b, n, m.colour), out.addVertex(c, n, m.colour));
  }
}

std::size_t SceneGeometry::triangleCount() const {
  std::size_t n = ground.triangleCount() + obstacles.triangleCount() + robot.triangleCount() + cap_shell.triangleCount();
  for (const auto& g : ghosts) n += g.triangleCount();
  return n;
}

SceneGeometry buildGeometry(const RenderScene& scene, bool inside_tip_cap) {
  SceneGeometry g;
  buildGeometry(scene, inside_tip_cap, g);
  return g;
}

void buildGeometry(const RenderScene& scene, bool inside_tip_cap, SceneGeometry& g) {
  for (MeshBuffer* m : {&g.ground, &g.obstacles, &g.robot, &g.cap_shell}) m->clear();
  g.ghosts.resize(scene.ghosts.size());
  for (MeshBuffer& m : g.ghosts) m.clear();
  g.casters = Bounds{};
  for (const auto& p : scene.primitives) appendPrimitive(p, g.obstacles);
  for (const auto& m : scene.meshes) appendMesh(m, g.obstacles);
  appendRobot(scene.robot, g.robot, inside_tip_cap ? nullptr : &g.cap_shell);
  for (std::size_t i = 0; i < scene.ghosts.size(); ++i) {
    const GhostRobot& ghost = scene.ghosts[i];
    if (!(ghost.opacity > 0.0 && ghost.opacity <= 1.0)) {
      throw std::invalid_argument("ghost robot " + std::to_string(i) + ": opacity must be in (0, 1]");
    }
    RenderRobot body = ghost.robot;
    body.base.reset();
    body.tip_cap.reset();
    appendRobot(body, g.ghosts[i], nullptr);
    if (ghost.tip_mark && body.frames.size() >= 2) {
      // Around the tubes, ending at the tip.
      requirePositive(ghost.tip_mark_m, "ghost robot tip mark length");
      const RenderPose& tip = body.frames.back();
      const Eigen::Matrix3d r = tip.orientation.normalized().toRotationMatrix();
      const double len = ghost.tip_mark_m;
      const double rad = body.body_radius_m + 2.0 * body.actuator_radius_m + 0.3 * len;
      addRevolution(g.robot, tip.position_m, r.col(0), r.col(1), r.col(2), {{-len, rad, 0.0, 1.0}, {0.0, rad, 0.0, 1.0}},
                    24, *ghost.tip_mark);
    }
  }
  for (const MeshBuffer* m : {&g.obstacles, &g.robot, &g.cap_shell}) {
    for (std::size_t i = 0; i < m->vertexCount(); ++i) g.casters.add(m->position(i));
  }

  if (scene.ground.visible) {
    if (!std::isfinite(scene.ground.height_m)) throw std::invalid_argument("ground height must be finite");
    if (!(scene.ground.grid_spacing_m >= 0.0)) throw std::invalid_argument("ground grid spacing must be >= 0");
    const Eigen::Vector3d c = g.casters.empty() ? Eigen::Vector3d::Zero() : g.casters.centre();
    const double half = std::max(10.0, 4.0 * (g.casters.empty() ? 0.0 : g.casters.radius()));
    const double z = scene.ground.height_m;
    const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    const Rgb& col = scene.ground.colour;
    const std::uint32_t a = g.ground.addVertex({c.x() - half, c.y() - half, z}, n, col);
    const std::uint32_t b = g.ground.addVertex({c.x() + half, c.y() - half, z}, n, col);
    const std::uint32_t d = g.ground.addVertex({c.x() + half, c.y() + half, z}, n, col);
    const std::uint32_t e = g.ground.addVertex({c.x() - half, c.y() + half, z}, n, col);
    g.ground.addTriangle(a, b, d);
    g.ground.addTriangle(a, d, e);
  }
}

}  // namespace vine::render
