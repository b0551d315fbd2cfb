#include "sim/run/render_adapter.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

namespace vine::sim {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

render::RenderPose pose(const scenes::Pose& p) { return {p.position_m, p.orientation}; }

// Colours by what an obstacle is, so that figures read like the paper's:
// sand, stone, wood, and the red unstable cylinders.
render::Rgb colourOf(const scenes::Obstacle& o, const scenes::Body& b, const scenes::Scene& scene) {
  const std::string& material = scene.materials.at(b.material).name;
  if (material.find("sand") != std::string::npos) return {0.86, 0.76, 0.52};
  if (material.find("stone") != std::string::npos || material.find("rock") != std::string::npos) {
    return {0.55, 0.52, 0.48};
  }
  switch (o.kind) {
    case scenes::ObstacleKind::CylinderField: return {0.80, 0.25, 0.20};
    case scenes::ObstacleKind::Stairs: return {0.62, 0.50, 0.36};
    case scenes::ObstacleKind::ApertureWall: return {0.85, 0.85, 0.82};
    case scenes::ObstacleKind::Duct: return {0.55, 0.52, 0.48};
    default: return b.isDynamic() ? render::Rgb{0.30, 0.45, 0.75} : render::Rgb{0.65, 0.65, 0.65};
  }
}

}  // namespace

RenderSceneBase renderSceneBase(const scenes::Scene& scene) {
  RenderSceneBase out;
  render::RenderScene& rs = out.scene;
  rs.ground.height_m = scene.ground.height_m;
  rs.ground.grid_spacing_m = 0.5;
  for (const auto& o : scene.obstacles) {
    DrawnObstacle& drawn = out.obstacles.emplace_back();
    drawn.name = o.name;
    if (o.patch) {
      render::Primitive p;
      p.name = o.name;
      p.shape = render::PrimitiveShape::Box;
      const Eigen::Vector3d half = 0.5 * (o.patch->max_m - o.patch->min_m);
      p.half_extents_m = {half.x(), half.y(), 0.002};
      p.pose.position_m = {0.5 * (o.patch->max_m.x() + o.patch->min_m.x()),
                           0.5 * (o.patch->max_m.y() + o.patch->min_m.y()), scene.ground.height_m};
      p.colour = {0.86, 0.76, 0.52};
      drawn.primitives.push_back(rs.primitives.size());
      rs.primitives.push_back(p);
    }
    for (const auto& b : o.bodies) {
      const render::Rgb colour = colourOf(o, b, scene);
      std::size_t prim = kNone;
      std::size_t mesh = kNone;
      const auto add = [&](render::PrimitiveShape shape) -> render::Primitive& {
        prim = rs.primitives.size();
        drawn.primitives.push_back(prim);
        render::Primitive& p = rs.primitives.emplace_back();
        p.shape = shape;
        p.name = b.name;
        p.pose = pose(b.pose);
        p.colour = colour;
        return p;
      };
      if (const auto* box = std::get_if<scenes::BoxShape>(&b.shape)) {
        add(render::PrimitiveShape::Box).half_extents_m = 0.5 * box->size_m;
      } else if (const auto* cyl = std::get_if<scenes::CylinderShape>(&b.shape)) {
        render::Primitive& p = add(render::PrimitiveShape::Cylinder);
        p.radius_m = cyl->radius_m;
        p.height_m = cyl->height_m;
      } else if (const auto* sph = std::get_if<scenes::SphereShape>(&b.shape)) {
        add(render::PrimitiveShape::Sphere).radius_m = sph->radius_m;
      } else if (const auto* m = std::get_if<scenes::MeshShape>(&b.shape)) {
        render::RenderMesh rm;
        rm.name = b.name;
        rm.vertices_m = m->mesh.vertices_m;
        rm.triangles = m->mesh.triangles;
        rm.pose = pose(b.pose);
        rm.colour = colour;
        mesh = rs.meshes.size();
        drawn.meshes.push_back(mesh);
        rs.meshes.push_back(std::move(rm));
      }
      // Planes are the ground's business: an obstacle plane is not drawn.
      if (b.isDynamic()) {
        out.dynamic_primitive.push_back(prim);
        out.dynamic_mesh.push_back(mesh);
      }
    }
  }
  return out;
}

RenderSnapshot captureSnapshot(const scenes::Scene& scene, const Scenario& scenario) {
  RenderSnapshot snap;
  const Twin& twin = scenario.twin();
  const VineBody& body = twin.body().body();
  snap.time_s = twin.time();
  snap.step = twin.steps();
  snap.grown_length_m = body.grownLength();
  snap.body_pressure_pa = twin.station().p_body_pa;
  snap.actuator_pressure_pa = twin.station().p_act_pa;
  // Centreline frames: the base point, every piece's centre, the tip end.
  snap.frames.push_back(pose(scene.robot_base));
  const BodyState state = body.capture();
  for (const auto& piece : state.pieces) {
    const auto& k = piece.kinematics;
    render::RenderPose f;
    f.position_m = {k.position_m[0], k.position_m[1], k.position_m[2]};
    f.orientation = Eigen::Quaterniond(k.orientation_xyzw[3], k.orientation_xyzw[0], k.orientation_xyzw[1],
                                       k.orientation_xyzw[2]);
    snap.frames.push_back(f);
  }
  render::RenderPose tip = snap.frames.back();
  tip.position_m = body.tipPosition();
  snap.frames.push_back(tip);
  for (const auto& p : scenario.dynamicPoses()) snap.dynamic_poses.push_back(pose(p));
  snap.obstacles = scenario.outcomes();
  return snap;
}

namespace {

render::RenderRobot robotOf(const scenes::Scene& scene, const RenderSnapshot& snap) {
  const auto& robot = scene.robot.body;
  render::RenderRobot r;
  r.body_radius_m = robot.body_radius_m;
  r.actuator_radius_m = robot.actuator_radius_m;
  r.actuator_angle_rad = robot.actuator_angles_rad;
  r.actuator_pressure_pa = snap.actuator_pressure_pa;
  r.actuator_pressure_max_pa = robot.steering_pressure_max_pa;
  r.frames = snap.frames;
  if (robot.tip_cap.present) {
    render::TipCap cap;
    cap.inner_diameter_m = robot.tip_cap.inner_diameter_m;
    cap.length_m = robot.tip_cap.length_m;
    cap.wall_m = robot.tip_cap.wall_thickness_m;
    cap.nose_m = robot.tip_cap.nose_length_m;
    r.tip_cap = cap;
  }
  render::BaseStation station;
  // The base vessel sits behind the clamp, its axis along the growth axis.
  const Eigen::Vector3d axis = scene.robot_base.orientation * Eigen::Vector3d::UnitX();
  // Paper, Table 2: base diameter 20 cm (competition) / 30 cm (archaeology), length 30 cm.
  station.radius_m = scene.robot.preset == "archaeology" ? 0.15 : 0.10;
  station.length_m = 0.30;
  station.pose.position_m = scene.robot_base.position_m - axis * (0.5 * station.length_m);
  station.pose.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  r.base = station;
  return r;
}

}  // namespace

render::RenderScene renderFrame(const RenderSceneBase& base, const scenes::Scene& scene, const RenderSnapshot& snap,
                                bool overlay) {
  render::RenderScene rs = base.scene;
  for (std::size_t i = 0; i < snap.dynamic_poses.size() && i < base.dynamic_primitive.size(); ++i) {
    if (base.dynamic_primitive[i] != kNone) rs.primitives[base.dynamic_primitive[i]].pose = snap.dynamic_poses[i];
    if (base.dynamic_mesh[i] != kNone) rs.meshes[base.dynamic_mesh[i]].pose = snap.dynamic_poses[i];
  }
  rs.robot = robotOf(scene, snap);
  if (overlay) {
    render::Overlay ov;
    ov.time_s = snap.time_s;
    ov.grown_length_m = snap.grown_length_m;
    ov.body_pressure_pa = snap.body_pressure_pa;
    ov.actuator_pressure_pa = snap.actuator_pressure_pa;
    for (const auto& o : snap.obstacles) {
      ov.obstacles.push_back({o.name, o.knocked_over > 0 ? "knocked over" : (o.passed ? "passed" : "pending")});
    }
    rs.overlay = ov;
  }
  return rs;
}

render::RenderScene renderFrame(const RenderSceneBase& base, const scenes::Scene& scene, const Scenario& scenario,
                                bool overlay) {
  return renderFrame(base, scene, captureSnapshot(scene, scenario), overlay);
}

render::RenderScene timeLapseFrame(const RenderSceneBase& base, const scenes::Scene& scene,
                                   const std::vector<const RenderSnapshot*>& snaps, bool overlay) {
  if (snaps.empty()) throw std::invalid_argument("time-lapse: no times");
  render::RenderScene rs = renderFrame(base, scene, *snaps.back(), overlay);
  const std::size_t ghosts = snaps.size() - 1;
  // Tip marks that read at the scene's scale: 1.2 % of its bounding radius, 2-12 cm.
  const double mark_m = std::clamp(0.012 * render::sceneBounds(rs).radius(), 0.02, 0.12);
  for (std::size_t i = 0; i < ghosts; ++i) {
    render::GhostRobot g;
    g.robot = robotOf(scene, *snaps[i]);
    const double age = ghosts == 1 ? 1.0 : static_cast<double>(i) / static_cast<double>(ghosts - 1);
    g.opacity = 0.25 + 0.5 * age;
    // Tip marks from deep blue (oldest) to amber (the last ghost).
    g.tip_mark = render::Rgb{0.10 + 0.85 * age, 0.25 + 0.45 * age, 0.70 - 0.60 * age};
    g.tip_mark_m = mark_m;
    rs.ghosts.push_back(std::move(g));
  }
  if (overlay && rs.overlay) {
    std::string times = "bodies at t =";
    for (const auto* s : snaps) times += fmt::format(" {:.1f}", s->time_s);
    rs.overlay->extra_lines.push_back(times + " s");
  }
  return rs;
}

std::vector<render::CameraSpec> cameraSpecs(const scenes::Scene& scene) {
  std::vector<render::CameraSpec> out;
  for (const auto& c : scene.cameras) {
    render::CameraSpec s;
    s.name = c.name;
    s.attached_to_tip = c.attached_to_tip;
    s.eye_m = c.position_m;
    s.target_m = c.look_at_m;
    s.up = c.up;
    s.fov_y_rad = c.fov_y_rad;
    if (c.lens == scenes::CameraLens::Rectilinear) s.lens = render::Lens::Rectilinear;
    if (c.lens == scenes::CameraLens::Fisheye) s.lens = render::Lens::Fisheye;
    s.fisheye_fov_rad = c.fisheye_fov_rad;
    using M = scenes::CameraCutaway::Mode;
    using R = render::Cutaway::Mode;
    const M m = c.cutaway.mode;
    s.cutaway.mode = m == M::Section ? R::Section : m == M::Roof ? R::Roof : m == M::Translucent ? R::Translucent : R::None;
    s.cutaway.point_m = c.cutaway.point_m;
    s.cutaway.normal = c.cutaway.normal;
    s.cutaway.height_m = c.cutaway.height_m;
    s.cutaway.opacity = c.cutaway.opacity;
    out.push_back(s);
  }
  return out;
}

render::Bounds obstacleBounds(const RenderSceneBase& base, const render::RenderScene& frame, const std::string& name) {
  render::Bounds b;
  for (const auto& o : base.obstacles) {
    if (o.name != name) continue;
    render::RenderScene part;
    for (const auto i : o.primitives) part.primitives.push_back(frame.primitives.at(i));
    for (const auto i : o.meshes) part.meshes.push_back(frame.meshes.at(i));
    b.add(render::sceneBounds(part));
  }
  return b;
}

render::Camera sceneCamera(const std::string& name, const render::RenderScene& frame, const RenderSceneBase& base,
                           const std::vector<render::CameraSpec>& named, double aspect) {
  const bool builtin = name == "auto" || name == "overview" || name == "tip";
  const bool is_named = std::any_of(named.begin(), named.end(), [&](const auto& s) { return s.name == name; });
  const bool is_obstacle =
      std::any_of(base.obstacles.begin(), base.obstacles.end(), [&](const auto& o) { return o.name == name; });
  if (is_named || builtin || !is_obstacle) {
    try {
      return render::selectCamera(name, frame, named, aspect);
    } catch (const std::invalid_argument& e) {
      if (is_named || builtin) throw;
      std::string known = e.what();
      known.pop_back();  // the closing parenthesis
      for (const auto& o : base.obstacles) known += ", " + o.name;
      throw std::invalid_argument(known + ")");
    }
  }
  return render::obstacleCamera(name, obstacleBounds(base, frame, name), frame, aspect);
}

}  // namespace vine::sim
