// Cameras: named look-at views, automatic framing of the robot or the whole
// scene, and the tip camera of the archaeology robot.
//
// Units: m, rad. A Camera is a value: eye, target and up in world
// coordinates, vertical field of view. near_m / far_m of 0 mean "choose from
// the scene bounds". Invariants (checked by the renderer): eye != target, up
// not parallel to the view direction, 0 < fov_y_rad < pi.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "sim/render/render_scene.h"

namespace vine::render {

// How a camera sees into enclosed scenes (tunnels, ducts): the scene's
// obstacles are cut or faded; the robot (body, actuators, base, cap) never is.
//   Section:     obstacle geometry on the side of a plane that its normal
//                points to is removed (and casts no shadow). A zero normal
//                means automatic: the vertical plane through the robot's
//                centre, facing the camera (a plan view: the horizontal
//                plane through the robot's centre).
//   Roof:        obstacle geometry above height_m is removed; no height:
//                5 cm above the top of the robot's tube and cap.
//   Translucent: obstacles are drawn with `opacity` and cast no shadow.
struct Cutaway {
  enum class Mode { None, Section, Roof, Translucent };
  Mode mode = Mode::None;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // [m] Section: a point of the plane
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // Section: towards the removed side; zero = automatic
  std::optional<double> height_m;                     // [m] Roof: world z of the cut
  double opacity = 0.25;                              // [-] Translucent, in (0, 1]
};

// Rectilinear: the pinhole projection (straight lines stay straight), field
// fov_y_rad. Fisheye: the equidistant projection of wide-angle lenses, in
// which a direction at angle theta from the view axis lands at r = f * theta
// pixels from the image centre, f = (width / 2) / (fisheye_fov_rad / 2), so
// fisheye_fov_rad spans the image width (and may exceed pi).
enum class Lens { Rectilinear, Fisheye };

struct Camera {
  std::string name;
  Eigen::Vector3d eye_m = Eigen::Vector3d(-2.0, -2.0, 1.5);  // [m]
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();          // [m]
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();               // world direction of the image's top
  double fov_y_rad = 0.75;                                     // [rad] vertical, Rectilinear
  Lens lens = Lens::Rectilinear;
  double fisheye_fov_rad = 2.0943951023931953;                 // [rad] across the width, Fisheye, in (0, 2 pi)
  // Brightness falls off the axis as cos(theta)^(4 vignetting): 1 is the
  // cos^4 law of a simple lens, 0 none. Fisheye only.
  double vignetting = 0.0;                                     // [-] >= 0
  double near_m = 0.0;                                         // [m] 0 = automatic
  double far_m = 0.0;                                          // [m] 0 = automatic
  std::optional<Light> headlight;  // a light carried with the camera (the tip's LED ring)
  // The camera sits inside the clear tip cap: the shell is not drawn (one
  // looks through it), its opaque rims are, where they are in view.
  bool inside_tip_cap = false;
  Cutaway cutaway;
};

// A camera as a scene file names it. attached_to_tip: eye, target and up are
// in the tip frame (last robot frame) and follow it; else they are world.
// An attached camera with a zero eye is the tip camera (tipCamera()); lens,
// when given, overrides its fisheye default.
struct CameraSpec {
  std::string name;
  bool attached_to_tip = false;
  Eigen::Vector3d eye_m = Eigen::Vector3d(-2.0, -2.0, 1.5);
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y_rad = 0.75;
  std::optional<Lens> lens;
  double fisheye_fov_rad = 2.0943951023931953;
  Cutaway cutaway;
};

struct Bounds {
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return (min_m.array() > max_m.array()).any(); }
  void add(const Eigen::Vector3d& p_m) { min_m = min_m.cwiseMin(p_m); max_m = max_m.cwiseMax(p_m); }
  void add(const Bounds& b) { if (!b.empty()) { add(b.min_m); add(b.max_m); } }
  Eigen::Vector3d centre() const { return 0.5 * (min_m + max_m); }
  double radius() const { return 0.5 * (max_m - min_m).norm(); }  // bounding-sphere radius [m]
};

// World bounds of the robot tube (with actuators, cap and base) and of every
// drawn object except the infinite-looking ground. Empty when nothing is there.
Bounds robotBounds(const RenderRobot& robot);
Bounds sceneBounds(const RenderScene& scene);

// A camera looking at the bounds' centre from azimuth (about world z, from +x)
// and elevation above the horizontal, far enough that the bounding sphere
// fits both fields of view at this aspect (width / height).
Camera frameBounds(std::string name, const Bounds& bounds, double aspect, double azimuth_rad = -2.2,
                   double elevation_rad = 0.55, double fov_y_rad = 0.75);

// The camera's view direction and field kept, its eye moved along it so
// that the box (all eight corners) just fits this aspect with `margin`
// (a fraction of the half field) to spare, looking at the box's centre: an
// overview fitted to a wide panel. Rectilinear cameras only.
Camera fitToBounds(const Camera& view, const Bounds& box, double aspect, double margin = 0.05);

// "auto": frames the whole robot. "overview": frames robot and scene.
Camera autoFrameRobot(const RenderScene& scene, double aspect);
Camera overviewCamera(const RenderScene& scene, double aspect);

// A close-up of an obstacle at the moment the robot passes it: frames the
// obstacle's bounds together with the tip's surroundings (0.3 m around it).
Camera obstacleCamera(std::string name, const Bounds& obstacle, const RenderScene& scene, double aspect);

// The tip camera: at the cap (1 cm ahead of the body's rounded tip), looking
// along the tip frame's +x through a wide-angle lens of 120 degrees across
// the image (paper: "approximately 120 degrees"): equidistant fisheye with
// vignetting, or, with Lens::Rectilinear, a pinhole view of 120 degrees
// horizontally. Up = the tip frame's +z, so the image rolls with the body as
// the paper reports. Lit by the LED ring around the lens (paper: "A strip of
// LED lights surrounds the camera"), a spot light whose intensity falls with
// distance. Throws std::invalid_argument without a robot.
inline constexpr double kTipCameraHorizontalFovRad = 2.0943951023931953;  // 120 degrees
Camera tipCamera(const RenderScene& scene, double aspect, Lens lens = Lens::Fisheye);

// The plane a cut-away removes geometry beyond (Section and Roof), with its
// automatic parts resolved for this scene and camera: geometry at p is
// removed when normal . p > offset_m. Nothing for None and Translucent.
struct ClipPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double offset_m = 0.0;                              // [m]
};
std::optional<ClipPlane> cutawayPlane(const Cutaway& cutaway, const RenderScene& scene, const Camera& camera);

// Resolves a name: the scene's `named` views first, then the built-ins "auto",
// "overview", "tip".
// Throws std::invalid_argument "unknown camera 'x' (known: ...)".
Camera selectCamera(std::string_view name, const RenderScene& scene, const std::vector<CameraSpec>& named,
                    double aspect);

}  // namespace vine::render
