// RenderScene: everything the renderer draws, as plain values captured from
// the simulation. The renderer only reads it; it never reaches back into the
// physics, so rendering cannot change a run (same state hash on or off).
//
// Units: SI (m, rad, Pa). World frame right-handed, z up. Orientations are
// unit quaternions (Eigen, w scalar) rotating the local frame into the world.
// Colours are sRGB components in [0, 1]. Value type; owns its meshes.
// Invariants the renderer checks (std::invalid_argument otherwise): finite
// numbers, positive sizes, mesh indices in range, a robot with either no
// centreline points or at least two.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vine::render {

struct Rgb {
  double r = 1.0;  // sRGB [0, 1]
  double g = 1.0;
  double b = 1.0;
};

struct RenderPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();             // local origin in world [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // local -> world, unit
};

enum class PrimitiveShape { Box, Cylinder, Sphere, Plane };

// One rigid shape centred on its pose. Box: half_extents_m along local x, y, z
// (note: half, whereas scenes::BoxShape stores full sizes). Cylinder: radius_m
// and height_m (full length) along local z, as in scenes::CylinderShape.
// Sphere: radius_m. Plane: a finite rectangle in local z = 0 with normal +z and
// half_extents_m.x/y as its half sides.
struct Primitive {
  std::string name;
  PrimitiveShape shape = PrimitiveShape::Box;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Constant(0.5);  // [m] Box, Plane
  double radius_m = 0.5;                                             // [m] Cylinder, Sphere
  double height_m = 1.0;                                             // [m] Cylinder
  RenderPose pose;
  Rgb colour{0.7, 0.7, 0.7};
};

// Indexed triangle mesh in its own frame (e.g. a scene mesh as loaded).
// Shaded flat per triangle, which suits low-poly obstacle meshes.
struct RenderMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices_m;                // local [m]
  std::vector<std::array<std::uint32_t, 3>> triangles;    // indices into vertices_m
  RenderPose pose;
  Rgb colour{0.6, 0.6, 0.6};
};

struct RenderGround {
  bool visible = true;
  double height_m = 0.0;        // plane z = height_m
  double grid_spacing_m = 0.5;  // grid line pitch for scale; 0 = no grid
  Rgb colour{0.78, 0.76, 0.72};
  Rgb grid_colour{0.45, 0.45, 0.45};
};

// The rigid camera cap of the archaeology robot (paper, "Camera Mount
// Design": bullet-shaped, inner diameter 10.4 cm, clear, with an LED strip
// around the camera). It sits over the tip: a sleeve of length_m minus the
// nose behind the tip, then a rounded nose of nose_m ahead of it. Drawn as a
// clear shell (translucent, more opaque where it is seen edge-on) with two
// opaque rims of rim_m: the sleeve's open end and the mount ring where the
// sleeve meets the nose.
struct TipCap {
  double inner_diameter_m = 0.104;  // [m] paper value
  double wall_m = 0.003;            // [m] shell thickness (not given in the paper)
  double length_m = 0.15;           // [m] sleeve + nose (not given in the paper)
  double nose_m = 0.07;             // [m] nose length, <= length_m (not given in the paper)
  double rim_m = 0.006;             // [m] width of each opaque rim band (not given in the paper)
  double opacity = 0.22;            // [-] shell opacity seen face-on, in (0, 1]
  Rgb colour{0.80, 0.88, 0.92};
  Rgb rim_colour{0.25, 0.27, 0.30};
};

// The robot base (pressure vessel with the spool): a cylinder, axis local z.
struct BaseStation {
  RenderPose pose;
  double radius_m = 0.10;  // [m] paper, competition base diameter 20 cm
  double length_m = 0.30;  // [m] paper, base length 30 cm
  Rgb colour{0.55, 0.62, 0.70};
};

// The everting body as captured: centreline frames from base to tip. The
// tube starts at the first frame and ends at the last (the tip). Each frame's
// local +x is the tube axis; local y and z fix the roll of the body, so the
// actuator tubes and the tip camera roll with it. Actuator i runs along the
// body at angle actuator_angle_rad[i] measured about local +x from local +y
// towards local +z, touching the main tube.
struct RenderRobot {
  std::vector<RenderPose> frames;                    // base -> tip; empty = no robot
  double body_radius_m = 0.025;                      // [m] main tube (competition: 5 cm diameter)
  double actuator_radius_m = 0.0125;                 // [m] competition: 2.5 cm diameter
  std::array<double, 3> actuator_angle_rad{0.0, 2.0943951023931953, 4.1887902047863905};  // [rad]
  std::array<double, 3> actuator_pressure_pa{0.0, 0.0, 0.0};  // [Pa] gauge
  double actuator_pressure_max_pa = 14000.0;         // [Pa] full colour at this pressure (paper: 14 kPa)
  Rgb body_colour{0.93, 0.91, 0.84};
  std::optional<TipCap> tip_cap;                     // archaeology robot only
  std::optional<BaseStation> base;
};

enum class LightType { Directional, Point, Spot };

// Directional: `direction` is the way the light travels (unit), position
// unused; the first directional light casts the shadows. Point/Spot: at
// position_m, intensity falls as 1 / (1 + (d / range_m)^2); Spot also has a
// cone of cone_half_angle_rad about `direction`.
struct Light {
  LightType type = LightType::Directional;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     // [m]
  Eigen::Vector3d direction{-0.4, 0.3, -1.0};               // unit after normalisation
  Rgb colour{1.0, 1.0, 1.0};
  double intensity = 1.0;                                   // [-] multiplier
  double range_m = 1.0;                                     // [m] Point/Spot fall-off
  double cone_half_angle_rad = 1.0;                         // [rad] Spot
};

// Text drawn over the image's top-left corner (time, grown length,
// pressures, obstacle states). overlayLines() formats the usual fields.
struct ObstacleStatus {
  std::string name;
  std::string state;  // e.g. "passed", "knocked over", "pending"
};
struct Overlay {
  double time_s = 0.0;
  double grown_length_m = 0.0;
  double body_pressure_pa = 0.0;
  std::array<double, 3> actuator_pressure_pa{0.0, 0.0, 0.0};
  std::vector<ObstacleStatus> obstacles;
  std::vector<std::string> extra_lines;
};
std::vector<std::string> overlayLines(const Overlay& overlay);

// The body at an earlier time, drawn over the scene for a time-lapse:
// translucent (opacity in (0, 1]), without its base station. A tip mark is
// an opaque band around the body where its tip was then, so that growth
// along one path (where the later body covers the earlier ones) still shows
// each time, as the tip in a stroboscopic photo.
struct GhostRobot {
  RenderRobot robot;
  double opacity = 0.5;          // [-]
  std::optional<Rgb> tip_mark;   // colour of the band; none: no band
  double tip_mark_m = 0.02;      // [m] band length, > 0; it stands 0.3 of that off the tubes
};

struct RenderScene {
  std::vector<Primitive> primitives;
  std::vector<RenderMesh> meshes;
  RenderGround ground;
  RenderRobot robot;
  std::vector<GhostRobot> ghosts;  // drawn oldest first
  std::vector<Light> lights;  // empty: one default sun; at most 8 are used
  double ambient = 0.30;      // [-] sky fill light strength
  Rgb background{0.72, 0.80, 0.88};
  std::optional<Overlay> overlay;
};

}  // namespace vine::render
