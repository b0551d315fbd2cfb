// scene: a compiled, validated scene in SI units, ready for sim/ to build a
// world from. Produced only by loadScene() (scene_loader.h); every value has
// been range-checked and every referenced file (robot, teleop, meshes) loaded.
//
// Units: SI (m, s, kg, Pa, rad); world frame right-handed, z up. Bodies are
// given in world coordinates: compound obstacles (aperture wall, stairs,
// cylinder field, duct) are already expanded into primitive bodies, and the
// obstacle keeps the parameters that sim/ and the scorer need (aperture
// geometry, pass gate). Value type; owns its meshes.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "scenes/geometry.h"
#include "scenes/robot.h"
#include "scenes/teleop.h"

namespace vine::scenes {

// Surface material. Coefficients are those of the surface against the robot
// skin; sim/ decides how to combine them with the other body's.
struct SurfaceMaterial {
  std::string name;
  double friction = 0.5;          // Coulomb coefficient [-]
  double rolling_friction = 0.0;  // rolling-resistance coefficient [-] (sand: lost rolling energy)
  double restitution = 0.0;       // [-]
};

struct BoxShape { Eigen::Vector3d size_m = Eigen::Vector3d::Ones(); };  // full extents along local x, y, z [m]
struct CylinderShape { double radius_m = 0.0; double height_m = 0.0; };  // axis = local z, centred [m]
struct SphereShape { double radius_m = 0.0; };                           // [m]
struct PlaneShape {};  // infinite plane z = 0 of the body frame, solid below
struct MeshShape {
  std::string path;      // resolved, normalised file path
  double scale = 1.0;    // file units -> m, already applied to `mesh`
  bool convex_hull = false;  // dynamic bodies: sim/ builds the hull of `mesh`
  TriangleMesh mesh;     // in the body frame [m]
};
using Shape = std::variant<BoxShape, CylinderShape, SphereShape, PlaneShape, MeshShape>;

struct Body {
  std::string name;     // obstacle name, or "obstacle/part" for compound parts
  Shape shape;
  Pose pose;            // body frame in world (shape centre for primitives)
  std::size_t material = 0;  // index into Scene::materials
  double mass_kg = 0.0; // 0 = static, > 0 = dynamic
  bool isDynamic() const { return mass_kg > 0.0; }
};

// A plane the tip (or the whole robot) must cross to pass: the side the
// normal points to is "past".
struct Gate {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit
  bool isPast(const Eigen::Vector3d& p_m) const { return (p_m - point_m).dot(normal) > 0.0; }
};

// Square hole in a wall; `center` has +x through the hole (passage direction).
struct Aperture {
  double side_m = 0.0;            // square side [m]
  double wall_thickness_m = 0.0;  // depth of the hole [m]
  Pose center;                    // hole centre, mid-depth
};

// Ground patch of another material (sand pit), flush with the ground.
struct TerrainPatch {
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();  // world AABB of the patch volume [m]
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  std::size_t material = 0;  // index into Scene::materials
  double depth_m = 0.0;      // granular layer depth [m]
};

enum class ObstacleKind { Box, Cylinder, Sphere, Plane, Mesh, ApertureWall, Stairs, CylinderField, TerrainPatch, Duct };
const char* obstacleKindName(ObstacleKind k);  // as written in the file

struct PassCriterion {
  Gate gate;                      // tip past the gate = passed
  int max_knocked_over = -1;      // > -1: passed also requires at most this many bodies knocked over
};

struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::Box;
  std::vector<Body> bodies;            // expanded parts, world poses
  std::optional<Aperture> aperture;    // ApertureWall
  std::optional<TerrainPatch> patch;   // TerrainPatch
  std::optional<PassCriterion> pass;   // absent: not a scored/passed obstacle
  double knocked_over_tilt_rad = 0.0;  // dynamic parts: tilt from start beyond this = knocked over
  double displaced_threshold_m = 0.0;  // dynamic parts: moved farther than this = displaced
};

struct Ground {
  double height_m = 0.0;     // plane z = height_m, solid below
  std::size_t material = 0;  // index into Scene::materials
};

// How a view sees into enclosed scenes: obstacle geometry cut away or faded
// (the renderer's Cutaway, sim/render/camera.h, says how); never the robot.
struct CameraCutaway {
  enum class Mode { None, Section, Roof, Translucent };
  Mode mode = Mode::None;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // [m] Section: a point of the plane
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // Section: towards the removed side; zero = automatic
  std::optional<double> height_m;                     // [m] Roof: cut height; absent = above the robot
  double opacity = 0.25;                              // [-] Translucent, in (0, 1]
};
enum class CameraLens { Default, Rectilinear, Fisheye };  // Default: fisheye at the tip mount, else rectilinear

struct Camera {
  std::string name;
  bool attached_to_tip = false;           // true: position/look_at are in the tip frame
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d look_at_m = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit
  double fov_y_rad = 1.0;                 // [rad] vertical field of view (rectilinear)
  CameraLens lens = CameraLens::Default;
  double fisheye_fov_rad = 2.0943951023931953;  // [rad] across the image width (fisheye), 120 deg
  CameraCutaway cutaway;
};

struct GoalTipPastGate { Gate gate; };
struct GoalGrownLength { double length_m = 0.0; };  // everted length reaches this
struct GoalTipHeight { double height_m = 0.0; };    // tip z (world) reaches this
struct Goal {
  std::string name;
  std::variant<GoalTipPastGate, GoalGrownLength, GoalTipHeight> condition;
};

struct ObstacleScoring {
  std::string obstacle;           // name of a scene obstacle with a pass criterion
  double points = 0.0;            // full points for passing
  bool whole_body_rule = false;   // full points only if the whole robot passes (else partial)
  double size_bonus_points = 0.0; // ApertureWall: + bonus * max(0, 1 - side / body diameter)
  double knocked_over_penalty_points = 0.0;  // per body knocked over
};

struct Scoring {
  double time_limit_s = 0.0;              // obstacles passed after this do not count
  double partial_pass_fraction = 0.5;     // the competition's half-points rule
  std::vector<ObstacleScoring> obstacles;
};

struct AppliedOverride {
  std::string path;
  std::string value;
  std::string origin;  // "file:line:col" of the override
};

struct Scene {
  std::string name;
  std::string source_path;                 // the scene file
  Eigen::Vector3d gravity_mps2{0.0, 0.0, -9.81};
  double duration_s = 0.0;
  double physics_step_s = 0.0;             // Bullet fixed step
  double control_period_s = 0.0;           // == robot.controller.dt_s; integer multiple of physics_step_s
  double log_rate_hz = 100.0;
  std::vector<SurfaceMaterial> materials;  // index 0 always exists ("default")
  Ground ground;
  RobotConfig robot;                       // resolved preset/file + inline fields
  Pose robot_base;                         // robot grows along base +x
  std::optional<Teleop> teleop;            // absent when neither scene nor caller gives one
  std::vector<Obstacle> obstacles;
  std::vector<Camera> cameras;
  std::vector<Goal> goals;
  std::optional<Scoring> scoring;
  std::vector<AppliedOverride> overrides;  // in application order
};

}  // namespace vine::scenes
