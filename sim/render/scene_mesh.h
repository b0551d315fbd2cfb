// Scene tessellation: turns a RenderScene into triangle buffers, with no GL,
// so that the geometry (the robot's swept tube above all) can be tested
// without a context. The renderer uploads these buffers as they are.
//
// Units: m. Vertex layout: 9 floats per vertex, position [m], unit normal,
// sRGB colour in [0, 1]. Ownership: value types. Invariant: every index <
// vertexCount().
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/render/camera.h"
#include "sim/render/render_scene.h"

namespace vine::render {

struct MeshBuffer {
  static constexpr int kFloatsPerVertex = 9;
  std::vector<float> vertices;         // interleaved position, normal, colour
  std::vector<std::uint32_t> indices;  // triangles

  std::uint32_t addVertex(const Eigen::Vector3d& p_m, const Eigen::Vector3d& n, const Rgb& c);
  void clear() { vertices.clear(); indices.clear(); }  // keeps the storage
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { indices.insert(indices.end(), {a, b, c}); }
  std::size_t vertexCount() const { return vertices.size() / kFloatsPerVertex; }
  std::size_t triangleCount() const { return indices.size() / 3; }
  Eigen::Vector3d position(std::size_t i) const;
};

// Samples of the robot's centreline spline: a centripetal Catmull-Rom curve
// through the frame positions (it passes through every frame and does not
// overshoot at the unequal last segment), with ring axes from the link
// frames: `side` is the frame's local +y interpolated (slerp) between the
// neighbouring frames and made orthogonal to the tangent, so rings roll
// with the body. Sampled more densely where the chord turns (one sample per
// 6 degrees of turn, up to 8 per segment).
struct TubeSample {
  Eigen::Vector3d centre_m;
  Eigen::Vector3d tangent;  // unit, towards the tip
  Eigen::Vector3d side;     // unit, orthogonal to tangent (local +y of the body)
  Eigen::Vector3d normal;   // unit, tangent x side (local +z of the body)
};
std::vector<TubeSample> sampleCentreline(const std::vector<RenderPose>& frames);

// Appends the robot to `opaque`: main tube with a rounded tip, three
// actuator tubes coloured by pressure, the base station and the tip cap's
// rims; the cap's clear bullet shell goes to `cap_shell` (not drawn when
// null: a camera inside the cap looks through it).
void appendRobot(const RenderRobot& robot, MeshBuffer& opaque, MeshBuffer* cap_shell);
void appendPrimitive(const Primitive& p, MeshBuffer& out);
void appendMesh(const RenderMesh& m, MeshBuffer& out);

// Colour of an actuator at this pressure: pale grey when empty, saturated
// red-orange at or above the maximum.
Rgb actuatorColour(double pressure_pa, double pressure_max_pa);

// The scene in the groups the renderer draws differently.
struct SceneGeometry {
  MeshBuffer ground;     // one quad; the shader draws the grid on it
  MeshBuffer obstacles;  // primitives and meshes: what a cut-away removes or fades
  MeshBuffer robot;      // body, actuators, base station, cap rims: opaque, never cut
  MeshBuffer cap_shell;  // the clear cap: translucent
  std::vector<MeshBuffer> ghosts;  // one per RenderScene::ghosts entry, same order
  Bounds casters;        // bounds of obstacles and robot (for the shadow and sky maps)
  std::size_t triangleCount() const;  // all groups
};
// Validates the scene (std::invalid_argument naming the bad item) and
// tessellates it. The ground quad is centred under the objects and reaches
// well past them (at least 10 m, or 4 bounding radii).
SceneGeometry buildGeometry(const RenderScene& scene, bool inside_tip_cap);
// The same into `out`, whose buffers keep their storage (a renderer refills
// one per frame); on a throw `out` holds part of the scene.
void buildGeometry(const RenderScene& scene, bool inside_tip_cap, SceneGeometry& out);

}  // namespace vine::render
