// render_adapter: turns a scene and the state of a run into the renderer's
// plain RenderScene (sim/render/render_scene.h). Reads state only: capturing
// a snapshot or building a frame never changes the physics, so a run with
// rendering on gives the same state hash as one without.
//
// The static part (ground, obstacles, meshes, lights) is built once per
// scene (RenderSceneBase). A RenderSnapshot is what changes: the robot's
// centreline, the dynamic bodies' poses, pressures and obstacle outcomes at
// one step; a run keeps snapshots (render_record.h) so that figures are
// drawn after it without replaying it. Value types; units SI.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "scenes/scoring.h"
#include "sim/render/camera.h"
#include "sim/render/render_scene.h"
#include "sim/run/scenario.h"

namespace vine::sim {

// Which primitives and meshes of the base scene draw one obstacle.
struct DrawnObstacle {
  std::string name;
  std::vector<std::size_t> primitives;  // indices into RenderScene::primitives
  std::vector<std::size_t> meshes;      // indices into RenderScene::meshes
};

struct RenderSceneBase {
  render::RenderScene scene;           // ground, obstacles, lights; robot empty
  std::vector<std::size_t> dynamic_primitive;  // per dynamic body (scene order): its index in scene.primitives,
                                              // or SIZE_MAX when it is drawn as a mesh
  std::vector<std::size_t> dynamic_mesh;       // per dynamic body: index in scene.meshes, or SIZE_MAX
  std::vector<DrawnObstacle> obstacles;        // scene order
};

RenderSceneBase renderSceneBase(const scenes::Scene& scene);

// The state of a run at one step, as rendering needs it.
struct RenderSnapshot {
  double time_s = 0.0;                                 // [s]
  std::int64_t step = 0;                               // physics steps since the start
  double grown_length_m = 0.0;                         // [m]
  double body_pressure_pa = 0.0;                       // [Pa] gauge
  std::array<double, 3> actuator_pressure_pa{};        // [Pa] gauge
  std::vector<render::RenderPose> frames;              // robot centreline, base point first, tip last
  std::vector<render::RenderPose> dynamic_poses;       // dynamic bodies, scene order
  std::vector<scenes::ObstacleOutcome> obstacles;      // scene order
};

RenderSnapshot captureSnapshot(const scenes::Scene& scene, const Scenario& scenario);

// The frame of a snapshot; `overlay` adds the time, length, pressure and
// obstacle lines.
render::RenderScene renderFrame(const RenderSceneBase& base, const scenes::Scene& scene, const RenderSnapshot& snap,
                                bool overlay);
// The frame at the scenario's current time.
render::RenderScene renderFrame(const RenderSceneBase& base, const scenes::Scene& scene, const Scenario& scenario,
                                bool overlay);

// A time-lapse: the last snapshot's frame with the bodies of the earlier
// ones drawn over it as ghosts, fading with age (opacity 0.25 for the
// oldest rising to 0.75 for the one before the last; the last is opaque),
// each with a tip mark (render_scene.h) from deep blue (oldest) to amber.
// `snaps` oldest first, at least one.
render::RenderScene timeLapseFrame(const RenderSceneBase& base, const scenes::Scene& scene,
                                   const std::vector<const RenderSnapshot*>& snaps, bool overlay);

// The scene's named cameras, as the renderer takes them.
std::vector<render::CameraSpec> cameraSpecs(const scenes::Scene& scene);

// World bounds of one obstacle as drawn in `frame` (empty for an unknown name).
render::Bounds obstacleBounds(const RenderSceneBase& base, const render::RenderScene& frame, const std::string& name);

// A camera by name: the scene's named views and the built-ins (auto,
// overview, tip) as render::selectCamera resolves them, then the names of
// obstacles, for which an automatic close-up (render::obstacleCamera) is
// made. Throws std::invalid_argument "unknown camera 'x' (known: ...)".
render::Camera sceneCamera(const std::string& name, const render::RenderScene& frame, const RenderSceneBase& base,
                           const std::vector<render::CameraSpec>& named, double aspect);

}  // namespace vine::sim
