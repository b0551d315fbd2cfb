// The robot's swept tube, checked against geometry worked by hand: the
// spline through frames on a circular arc stays on the arc, rings have the
// body radius and stand orthogonal to the tangent, the tube's ends are the
// first and last frames, and the actuators sit where their angles and the
// frames' roll put them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/scene_mesh.h"
#include "tests/sim/render/render_fixtures.h"

namespace {

using namespace vine::render;

TEST(Centreline, PassesThroughEveryFrameAndEndsAtTheTip) {
  const RenderRobot robot = fixtures::arcRobot({0.0, 0.0, 0.0}, 0.5, 0.8, 8);
  const auto samples = sampleCentreline(robot.frames);
  ASSERT_GE(samples.size(), robot.frames.size());
  EXPECT_TRUE(samples.front().centre_m.isApprox(robot.frames.front().position_m, 1e-12));
  EXPECT_LT((samples.back().centre_m - robot.frames.back().position_m).norm(), 1e-12);
  for (const auto& f : robot.frames) {
    double best = 1e9;
    for (const auto& s : samples) best = std::min(best, (s.centre_m - f.position_m).norm());
    EXPECT_LT(best, 1e-12);  // Catmull-Rom interpolates its control points exactly
  }
}

TEST(Centreline, StaysOnTheCircularArcBetweenFrames) {
  // Frames 0.1 m apart on an arc of radius 0.5 m: 0.2 rad = 11.46 degrees of
  // turn per segment, so ceil(11.46 / 6) = 2 samples per segment, 10 * 2 + 1.
  // A straight chord misses the arc by its sagitta h^2 / 8R = 2.5 mm; a cubic
  // spline through points of the circle must do far better: 0.1 mm (1/25 of
  // the sagitta), also in the end segments, whose ghost points mirror the
  // neighbour about the end frame's normal plane (a ghost continuing the
  // chord misses by 1.3 mm there; one a chord along the axis by 0.6 mm).
  const double R = 0.5;
  const RenderRobot robot = fixtures::arcRobot({0.0, 0.0, 0.0}, R, 1.0, 10);
  const auto samples = sampleCentreline(robot.frames);
  EXPECT_EQ(samples.size(), 21u);
  const Eigen::Vector3d centre(0.0, 0.0, R);
  double worst = 0.0;
  for (const auto& s : samples) worst = std::max(worst, std::abs((s.centre_m - centre).norm() - R));
  EXPECT_LT(worst, 1e-4);
}

TEST(Centreline, RingAxesAreOrthonormalAndFollowTheRoll) {
  RenderRobot robot = fixtures::arcRobot({0.0, 0.0, 0.0}, 0.5, 0.8, 8);
  // Roll the whole body 90 degrees about its axis: local +y turns to +z... of
  // the unrolled frame; the ring's side axis must follow.
  const auto unrolled = sampleCentreline(robot.frames);
  for (auto& f : robot.frames) f.orientation = f.orientation * Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX());
  const auto rolled = sampleCentreline(robot.frames);
  ASSERT_EQ(rolled.size(), unrolled.size());
  for (std::size_t i = 0; i < rolled.size(); ++i) {
    const auto& s = rolled[i];
    EXPECT_NEAR(s.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.side.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.tangent.dot(s.side), 0.0, 1e-12);
    EXPECT_NEAR(s.tangent.dot(s.normal), 0.0, 1e-12);
    // Rolled side = unrolled normal (y -> z under +90 degrees about x).
    EXPECT_GT(s.side.dot(unrolled[i].normal), 0.999);
  }
}

TEST(RobotMesh, BodyRingsHaveTheBodyRadius) {
  RenderRobot robot = fixtures::arcRobot({0.0, 0.0, 0.0}, 0.5, 0.8, 8);
  robot.body_radius_m = 0.04;
  MeshBuffer mesh;
  appendRobot(robot, mesh, nullptr);
  // The first 24 vertices are the base ring of the main tube.
  const Eigen::Vector3d c = robot.frames.front().position_m;
  for (std::size_t i = 0; i < 24; ++i) EXPECT_NEAR((mesh.position(i) - c).norm(), 0.04, 1e-6);
  EXPECT_GT(mesh.triangleCount(), 0u);
  for (const auto idx : mesh.indices) ASSERT_LT(idx, mesh.vertexCount());
}

TEST(RobotMesh, ActuatorSitsAtItsAngleAroundTheBody) {
  // A straight robot along +x with identity frames: actuator at 90 degrees
  // lies towards local +z = world +z, centred at R + 0.9 r above the axis.
  RenderRobot robot;
  for (int i = 0; i <= 4; ++i) {
    RenderPose f;
    f.position_m = {0.1 * i, 0.0, 0.0};
    robot.frames.push_back(f);
  }
  robot.actuator_angle_rad = {0.5 * std::numbers::pi, 0.5 * std::numbers::pi, 0.5 * std::numbers::pi};
  MeshBuffer mesh;
  appendRobot(robot, mesh, nullptr);
  // Vertices of the first actuator ring follow the body: skip the body
  // (5 rings x 24, disc 25, dome 7 x 24), then 10 actuator vertices.
  const std::size_t first = 5 * 24 + 25 + 7 * 24;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < first + 10; ++i) mean += mesh.position(i) / 10.0;
  const double expect_z = robot.body_radius_m + 0.9 * robot.actuator_radius_m;
  EXPECT_NEAR(mean.z(), expect_z, 1e-6);
  EXPECT_NEAR(mean.y(), 0.0, 1e-6);
}

TEST(RobotMesh, ActuatorColourFollowsPressure) {
  const Rgb empty = actuatorColour(0.0, 14000.0), full = actuatorColour(14000.0, 14000.0);
  const Rgb half = actuatorColour(7000.0, 14000.0), over = actuatorColour(30000.0, 14000.0);
  EXPECT_GT(full.r - full.b, 0.5);          // saturated red-orange
  EXPECT_LT(std::abs(empty.r - empty.b), 0.1);  // grey
  EXPECT_NEAR(half.r, 0.5 * (empty.r + full.r), 1e-12);
  EXPECT_DOUBLE_EQ(over.r, full.r);         // clamped
}

TEST(SceneMesh, BadInputNamesTheItem) {
  RenderScene scene = fixtures::tinyScene();
  scene.primitives[0].half_extents_m.x() = 0.0;
  try {
    static_cast<void>(buildGeometry(scene, false));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("primitive 'box'"), std::string::npos) << e.what();
  }
  scene = fixtures::tinyScene();
  scene.robot.frames.resize(1);
  EXPECT_THROW(buildGeometry(scene, false), std::invalid_argument);
  scene = fixtures::tinyScene();
  RenderMesh m;
  m.name = "rock";
  m.vertices_m = {{0, 0, 0}, {1, 0, 0}};
  m.triangles = {{0, 1, 2}};
  scene.meshes.push_back(m);
  EXPECT_THROW(buildGeometry(scene, false), std::invalid_argument);
}

}  // namespace
