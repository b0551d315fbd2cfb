#include "sim/render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vine::render {

namespace {

// Adds a sphere's bounding box.
void addSphere(Bounds& b, const Eigen::Vector3d& c_m, double r_m) {
  b.add(c_m - Eigen::Vector3d::Constant(r_m));
  b.add(c_m + Eigen::Vector3d::Constant(r_m));
}

// The tip frame with a unit quaternion, or throws.
const RenderPose& tipFrame(const RenderScene& scene) {
  if (scene.robot.frames.empty()) {
    throw std::invalid_argument("tip camera: the scene has no robot (no centreline frames)");
  }
  return scene.robot.frames.back();
}

}  // namespace

Bounds robotBounds(const RenderRobot& robot) {
  Bounds b;
  const double reach = robot.body_radius_m + 2.0 * robot.actuator_radius_m;
  for (const auto& f : robot.frames) addSphere(b, f.position_m, reach);
  if (robot.tip_cap && !robot.frames.empty()) {
    const double r = 0.5 * robot.tip_cap->inner_diameter_m + robot.tip_cap->wall_m;
    addSphere(b, robot.frames.back().position_m, std::max(r, robot.tip_cap->length_m));
  }
  if (robot.base) {
    addSphere(b, robot.base->pose.position_m, std::hypot(robot.base->radius_m, 0.5 * robot.base->length_m));
  }
  return b;
}

Bounds sceneBounds(const RenderScene& scene) {
  Bounds b = robotBounds(scene.robot);
  for (const auto& p : scene.primitives) {
    double r = 0.0;
    switch (p.shape) {
      case PrimitiveShape::Box: r = p.half_extents_m.norm(); break;
      case PrimitiveShape::Cylinder: r = std::hypot(p.radius_m, 0.5 * p.height_m); break;
      case PrimitiveShape::Sphere: r = p.radius_m; break;
      case PrimitiveShape::Plane: r = std::hypot(p.half_extents_m.x(), p.half_extents_m.y()); break;
    }
    addSphere(b, p.pose.position_m, r);
  }
  for (const auto& m : scene.meshes) {
    for (const auto& v : m.vertices_m) b.add(m.pose.position_m + m.pose.orientation * v);
  }
  return b;
}

Camera frameBounds(std::string name, const Bounds& bounds, double aspect, double azimuth_rad,
                   double elevation_rad, double fov_y_rad) {
  if (!(aspect > 0.0)) throw std::invalid_argument("camera framing: aspect must be positive");
  Camera cam;
  cam.name = std::move(name);
  cam.fov_y_rad = fov_y_rad;
  const Eigen::Vector3d centre = bounds.empty() ? Eigen::Vector3d::Zero() : bounds.centre();
  const double radius = bounds.empty() ? 1.0 : std::max(bounds.radius(), 0.05);
  const double fov_x = 2.0 * std::atan(aspect * std::tan(0.5 * fov_y_rad));
  // The sphere touches the narrower half-angle's frustum planes at distance r / sin(half angle).
  const double half = 0.5 * std::min(fov_x, fov_y_rad);
  const double distance = 1.05 * radius / std::sin(half);
  const Eigen::Vector3d dir(std::cos(elevation_rad) * std::cos(azimuth_rad),
                            std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
  cam.target_m = centre;
  cam.eye_m = centre + distance * dir;
  cam.up = Eigen::Vector3d::UnitZ();
  return cam;
}

Camera fitToBounds(const Camera& view, const Bounds& box, double aspect, double margin) {
  if (!(aspect > 0.0)) throw std::invalid_argument("camera framing: aspect must be positive");
  if (box.empty()) return view;
  const Eigen::Vector3d f = (view.target_m - view.eye_m).normalized();
  const Eigen::Vector3d s = f.cross(view.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const double tan_y = (1.0 - margin) * std::tan(0.5 * view.fov_y_rad);
  const double tan_x = (1.0 - margin) * aspect * std::tan(0.5 * view.fov_y_rad);
  const Eigen::Vector3d c = box.centre();
  // A corner at offset p from the centre is in view from eye = c - d f when
  // |p.s| <= (d + p.f) tan_x and |p.u| <= (d + p.f) tan_y.
  double d = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? box.max_m.x() : box.min_m.x(), (i & 2) ? box.max_m.y() : box.min_m.y(),
                                 (i & 4) ? box.max_m.z() : box.min_m.z());
    const Eigen::Vector3d p = corner - c;
    d = std::max({d, std::abs(p.dot(s)) / tan_x - p.dot(f), std::abs(p.dot(u)) / tan_y - p.dot(f)});
  }
  Camera cam = view;
  cam.target_m = c;
  cam.eye_m = c - std::max(d, 0.05) * f;
  return cam;
}

Camera autoFrameRobot(const RenderScene& scene, double aspect) {
  return frameBounds("auto", robotBounds(scene.robot), aspect);
}

Camera overviewCamera(const RenderScene& scene, double aspect) {
  return frameBounds("overview", sceneBounds(scene), aspect);
}

Camera obstacleCamera(std::string name, const Bounds& obstacle, const RenderScene& scene, double aspect) {
  Bounds b;
  // A long obstacle (a duct, a wall) is framed where the tip is, not whole.
  if (!obstacle.empty() && obstacle.radius() <= 1.0) b.add(obstacle);
  if (!scene.robot.frames.empty()) {
    const double around = b.empty() ? 0.5 : 0.3;
    addSphere(b, scene.robot.frames.back().position_m, around);
  }
  if (b.empty()) b = obstacle;
  return frameBounds(std::move(name), b, aspect, -2.2, 0.5, 0.6);
}

Camera tipCamera(const RenderScene& scene, double aspect, Lens lens) {
  if (!(aspect > 0.0)) throw std::invalid_argument("tip camera: aspect must be positive");
  const RenderPose& tip = tipFrame(scene);
  const Eigen::Matrix3d r = tip.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d forward = r.col(0);
  Camera cam;
  cam.name = "tip";
  // Just ahead of the body's rounded tip (a hemisphere of the body radius),
  // inside the clear cap: where the paper's camera sits.
  cam.eye_m = tip.position_m + (scene.robot.body_radius_m + 0.01) * forward;
  cam.target_m = cam.eye_m + forward;
  cam.up = r.col(2);
  cam.lens = lens;
  cam.fisheye_fov_rad = kTipCameraHorizontalFovRad;
  cam.fov_y_rad = 2.0 * std::atan(std::tan(0.5 * kTipCameraHorizontalFovRad) / aspect);
  // Small wide-angle modules lose about half their brightness at 50-60
  // degrees off axis: cos(theta)^1.6 gives 0.33 at the 60 degree edge.
  cam.vignetting = 0.4;
  cam.near_m = 0.005;
  cam.inside_tip_cap = true;
  Light led;
  led.type = LightType::Spot;
  led.position_m = cam.eye_m;
  led.direction = forward;
  led.intensity = 2.2;
  // Intensity ~ 1 / (1 + (d / 0.35 m)^2): full on a wall beside the cap in a
  // 30-100 cm tunnel (paper), a tenth at 1 m, 3 % at 2 m.
  led.range_m = 0.35;
  led.cone_half_angle_rad = 1.3;  // 75 degrees: the ring's LEDs face forward with wide beams
  led.colour = Rgb{1.0, 0.96, 0.88};
  cam.headlight = led;
  return cam;
}

std::optional<ClipPlane> cutawayPlane(const Cutaway& cutaway, const RenderScene& scene, const Camera& camera) {
  switch (cutaway.mode) {
    case Cutaway::Mode::None:
    case Cutaway::Mode::Translucent:
      return std::nullopt;
    case Cutaway::Mode::Roof: {
      double h = 0.0;
      if (cutaway.height_m) {
        h = *cutaway.height_m;
      } else {
        // The top of the tube (actuators included) and of the cap; the base
        // station is drawn whole anyway, since the robot is never cut.
        const RenderRobot& robot = scene.robot;
        if (robot.frames.empty()) throw std::invalid_argument("roof cut-away: no robot to place the cut above; give a height");
        double top = -1e300;
        for (const auto& f : robot.frames) top = std::max(top, f.position_m.z());
        top += robot.body_radius_m + 2.0 * robot.actuator_radius_m;
        if (robot.tip_cap) {
          top = std::max(top, robot.frames.back().position_m.z() + 0.5 * robot.tip_cap->inner_diameter_m + robot.tip_cap->wall_m);
        }
        h = top + 0.05;
      }
      if (!std::isfinite(h)) throw std::invalid_argument("roof cut-away: height must be finite");
      return ClipPlane{Eigen::Vector3d::UnitZ(), h};
    }
    case Cutaway::Mode::Section: {
      if (!cutaway.point_m.allFinite() || !cutaway.normal.allFinite()) {
        throw std::invalid_argument("section cut-away: point and normal must be finite");
      }
      if (cutaway.normal.norm() > 1e-9) {
        const Eigen::Vector3d n = cutaway.normal.normalized();
        return ClipPlane{n, n.dot(cutaway.point_m)};
      }
      Bounds centre_of = robotBounds(scene.robot);
      if (centre_of.empty()) centre_of = sceneBounds(scene);
      const Eigen::Vector3d c = centre_of.empty() ? Eigen::Vector3d::Zero() : centre_of.centre();
      const Eigen::Vector3d view = camera.eye_m - camera.target_m;
      Eigen::Vector3d n(view.x(), view.y(), 0.0);
      // Looking down steeply (a plan view), cut horizontally instead.
      n = n.norm() < 0.3 * view.norm() ? Eigen::Vector3d(0.0, 0.0, view.z() >= 0.0 ? 1.0 : -1.0) : n.normalized();
      return ClipPlane{n, n.dot(c)};
    }
  }
  return std::nullopt;
}

Camera selectCamera(std::string_view name, const RenderScene& scene, const std::vector<CameraSpec>& named,
                    double aspect) {
  // The scene's own named views come first: a scene that defines "overview"
  // means its author's framing, not the automatic one.
  for (const auto& spec : named) {
    if (spec.name != name) continue;
    Camera cam;
    if (spec.attached_to_tip && spec.eye_m.isZero()) {
      // A view carried at the tip itself is the tip camera: at the mount
      // inside the clear cap, with the LED ring; fisheye unless the scene
      // asks for the rectilinear view.
      const Lens lens = spec.lens.value_or(Lens::Fisheye);
      cam = tipCamera(scene, aspect, lens);
      const Eigen::Quaterniond q = tipFrame(scene).orientation.normalized();
      if (spec.target_m.norm() > 0.0) cam.target_m = cam.eye_m + q * spec.target_m.normalized();
      cam.up = q * spec.up;
      if (lens == Lens::Rectilinear) cam.fov_y_rad = spec.fov_y_rad;
    } else {
      if (spec.attached_to_tip) {
        // A chase view: offset in the tip frame, looking at a point in it.
        const RenderPose& tip = tipFrame(scene);
        const Eigen::Quaterniond q = tip.orientation.normalized();
        cam.eye_m = tip.position_m + q * spec.eye_m;
        cam.target_m = tip.position_m + q * spec.target_m;
        cam.up = q * spec.up;
      } else {
        cam.eye_m = spec.eye_m;
        cam.target_m = spec.target_m;
        cam.up = spec.up;
      }
      cam.lens = spec.lens.value_or(Lens::Rectilinear);
      cam.fov_y_rad = spec.fov_y_rad;
    }
    cam.fisheye_fov_rad = spec.fisheye_fov_rad;
    cam.name = spec.name;
    cam.cutaway = spec.cutaway;
    return cam;
  }
  if (name == "auto") return autoFrameRobot(scene, aspect);
  if (name == "overview") return overviewCamera(scene, aspect);
  if (name == "tip") return tipCamera(scene, aspect);
  std::string known;
  for (const auto& spec : named) known += spec.name + ", ";
  for (const char* builtin : {"auto", "overview", "tip"}) {
    if (known.find(std::string(builtin) + ",") == std::string::npos) known += std::string(builtin) + ", ";
  }
  known.resize(known.size() - 2);
  throw std::invalid_argument("unknown camera '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace vine::render
