// Every scene and teleop file shipped in scenes/ loads without diagnostics,
// and the compiled scenes carry the dimensions their comments promise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/scene_loader.h"
#include "scenes/teleop_loader.h"
#include "scenes/validate.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::formatAll;
using test::sourcePath;

const Obstacle& obstacle(const Scene& s, const std::string& name) {
  for (const Obstacle& o : s.obstacles) {
    if (o.name == name) return o;
  }
  throw std::runtime_error("no obstacle " + name);
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, LoadsAndValidatesCleanly) {
  const std::string path = sourcePath(std::string("scenes/") + GetParam());
  const LoadResult<Scene> r = loadScene(path);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  EXPECT_TRUE(r.value->teleop.has_value());
  EXPECT_FALSE(r.value->goals.empty());
  const ValidationReport v = validateFile(path);
  EXPECT_EQ(v.kind, FileKind::Scene);
  EXPECT_TRUE(v.diagnostics.empty()) << formatAll(v.diagnostics);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene,
                         ::testing::Values("robosoft2018.yaml", "chavin_location1.yaml", "chavin_location2.yaml",
                                           "chavin_location3.yaml"));

class ShippedTeleop : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedTeleop, LoadsCleanly) {
  const std::string path = sourcePath(std::string("scenes/teleop/") + GetParam());
  const ValidationReport v = validateFile(path);
  EXPECT_EQ(v.kind, FileKind::Teleop);
  EXPECT_TRUE(v.diagnostics.empty()) << formatAll(v.diagnostics);
}

INSTANTIATE_TEST_SUITE_P(Teleop, ShippedTeleop,
                         ::testing::Values("robosoft2018.yaml", "chavin_location1.yaml", "chavin_location2.yaml",
                                           "chavin_location2_retract.yaml", "chavin_location3.yaml"));

TEST(RoboSoftScene, DimensionsFromTheNotes) {
  const LoadResult<Scene> r = loadScene(sourcePath("scenes/robosoft2018.yaml"));
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  const Scene& s = *r.value;
  // Aperture: 4.5 cm square [P] in a 0.8 x 0.5 m panel, 2 cm thick. The four
  // boxes around the hole must add up to the panel minus the hole:
  // 0.8 * 0.5 * 0.02 - 0.045^2 * 0.02 = 0.0079595 m^3.
  const Obstacle& ap = obstacle(s, "aperture");
  ASSERT_TRUE(ap.aperture.has_value());
  EXPECT_DOUBLE_EQ(ap.aperture->side_m, 0.045);
  double volume = 0.0;
  for (const Body& b : ap.bodies) volume += std::get<BoxShape>(b.shape).size_m.prod();
  EXPECT_NEAR(volume, 0.8 * 0.5 * 0.02 - 0.045 * 0.045 * 0.02, 1e-12);  // sums of exact decimal products
  // Hole centre on the centre line of the 5 cm body lying on the floor (the
  // scene's comment says why it left the notes' 5-10 cm estimate).
  EXPECT_NEAR(ap.aperture->center.position_m.z(), 0.025, 1e-15);
  // Stairs: two 5 cm steps [V 2016]: the top slab's top face is 0.10 m up.
  const Obstacle& st = obstacle(s, "stairs");
  ASSERT_EQ(st.bodies.size(), 2u);
  const Body& top = st.bodies.back();
  EXPECT_NEAR(top.pose.position_m.z() + std::get<BoxShape>(top.shape).size_m.z() / 2.0, 0.10, 1e-12);
  // Cylinders: 3 x 3 light dynamic bodies, 100 g each.
  const Obstacle& cy = obstacle(s, "cylinders");
  ASSERT_EQ(cy.bodies.size(), 9u);
  for (const Body& b : cy.bodies) {
    EXPECT_TRUE(b.isDynamic());
    EXPECT_DOUBLE_EQ(b.mass_kg, 0.1);
  }
  EXPECT_EQ(cy.pass->max_knocked_over, 0);
  // Sand is its own material with higher friction than the floor.
  const Obstacle& sand = obstacle(s, "sand_pit");
  ASSERT_TRUE(sand.patch.has_value());
  EXPECT_GT(s.materials[sand.patch->material].friction, s.materials[s.ground.material].friction);
  // Finish 9.5 m along the course [P].
  EXPECT_DOUBLE_EQ(std::get<GoalTipPastGate>(s.goals.front().condition).gate.point_m.x(), 9.5);
  EXPECT_EQ(s.robot.preset, "competition");
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.01);
  ASSERT_TRUE(s.scoring.has_value());
  EXPECT_DOUBLE_EQ(s.scoring->partial_pass_fraction, 0.5);
}

TEST(ChavinScenes, DuctGeometry) {
  // L2: after the right turn the second leg runs along -y. Its outer (left
  // of travel = +x side) wall must close the corner: it reaches back to the
  // first leg's outer wall, i.e. spans y up to +(w/2 + t) = 0.3 m.
  const LoadResult<Scene> r = loadScene(sourcePath("scenes/chavin_location2.yaml"));
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  const Obstacle& duct = obstacle(*r.value, "duct");
  const Body* outer = nullptr;
  for (const Body& b : duct.bodies) {
    if (b.name == "duct/s2/left") outer = &b;
  }
  ASSERT_NE(outer, nullptr);
  const Eigen::Vector3d size = std::get<BoxShape>(outer->shape).size_m;
  // Box length along its local x = leg length 2.7 + (w/2 + t) tan 45 = 2.7 + 0.3.
  EXPECT_NEAR(size.x(), 3.0, 1e-12);
  // Local x of the second leg points along world -y (right turn).
  const Eigen::Vector3d axis = outer->pose.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.y(), -1.0, 1e-12);
  // Its far end is at y = -2.7 and near end at +0.3 (world), x = 0.15+2.5+0.25.
  EXPECT_NEAR(outer->pose.position_m.y(), (0.3 - 2.7) / 2.0, 1e-12);
  EXPECT_NEAR(outer->pose.position_m.x(), 0.15 + 2.5 + 0.25, 1e-12);

  // L3: the shaft is vertical: its segment frame's x is world +z.
  const LoadResult<Scene> r3 = loadScene(sourcePath("scenes/chavin_location3.yaml"));
  ASSERT_TRUE(r3.ok()) << formatAll(r3.diagnostics);
  for (const Body& b : obstacle(*r3.value, "duct").bodies) {
    if (b.name != "duct/s3/floor") continue;
    EXPECT_NEAR((b.pose.orientation * Eigen::Vector3d::UnitX()).z(), 1.0, 1e-12);
  }
  // L1: the rock fill mesh is loaded and lies inside the duct's cross-section
  // band (|y|, |z - 0.175| below half-width + largest rock radius 0.09*1.15).
  const LoadResult<Scene> r1 = loadScene(sourcePath("scenes/chavin_location1.yaml"));
  ASSERT_TRUE(r1.ok()) << formatAll(r1.diagnostics);
  const MeshShape& fill = std::get<MeshShape>(obstacle(*r1.value, "rock_fill").bodies.front().shape);
  EXPECT_GT(fill.mesh.triangles.size(), 1000u);
  for (const Eigen::Vector3d& v : fill.mesh.vertices_m) {
    ASSERT_LT(std::abs(v.y()), 0.175 + 0.09 * 1.15);
    ASSERT_GT(v.x(), 1.0 - 0.02 - 0.09 * 1.15);  // fill start - jitter - largest rock reach
  }
  EXPECT_EQ(r1.value->robot.preset, "archaeology");
  EXPECT_TRUE(r1.value->robot.body.tip_cap.present);
}

}  // namespace
}  // namespace vine::scenes
