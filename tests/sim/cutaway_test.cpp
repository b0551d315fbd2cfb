// Cut-away views of the Chavin ducts: the robot inside them is visible in
// the shipped figure cameras (L2 from above with the roof cut away, L2 with
// translucent walls, L3 from the side through a section plane), and not
// when the cut-away is off: a mask test (robotVisibility).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scenes/diagnostic.h"
#include "sim/render/renderer.h"
#include "tests/sim/figure_scenes.h"

namespace {

using namespace vine;
using sim::testing::loadShipped;
using sim::testing::polylineSnapshot;

constexpr int kW = 320, kH = 240;

int maxChannelDifference(const render::Image& a, const render::Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.pixel(x, y)[c]} - int{b.pixel(x, y)[c]}));
  return d;
}

struct Visibility {
  int robot_pixels = 0;
  double visible = 0.0;  // share of the robot's pixels that the robot changes in the full scene
};

// The robot's pixels: where a render of the robot alone differs from an
// empty one. Visible among them: those where the full scene changes when the
// robot is taken out of it. Shadows off: a wall beside the robot shading it
// is lighting, not hiding.
Visibility robotVisibility(const scenes::Scene& scene, const sim::RenderSnapshot& snap, const std::string& camera,
                           std::optional<render::Cutaway> override_cut) {
  const sim::RenderSceneBase base = sim::renderSceneBase(scene);
  const auto named = sim::cameraSpecs(scene);
  render::RenderScene full = sim::renderFrame(base, scene, snap, false);
  full.robot.base.reset();  // in the open canal: only the body inside the duct counts
  render::RenderScene no_robot = full;
  no_robot.robot.frames.clear();
  render::RenderScene alone = full;
  alone.primitives.clear();
  alone.meshes.clear();
  render::RenderScene empty = no_robot;
  empty.primitives.clear();
  empty.meshes.clear();
  render::Camera cam = sim::sceneCamera(camera, full, base, named, static_cast<double>(kW) / kH);
  if (override_cut) cam.cutaway = *override_cut;
  auto renderer = render::makeRenderer(render::Backend::OSMesa, kW, kH, render::RenderOptions{false});
  const render::Image img_full = renderer->render(full, cam);
  const render::Image img_no_robot = renderer->render(no_robot, cam);
  const render::Image img_alone = renderer->render(alone, cam);
  const render::Image img_empty = renderer->render(empty, cam);
  Visibility v;
  int seen = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (maxChannelDifference(img_alone, img_empty, x, y) <= 40) continue;
      ++v.robot_pixels;
      if (maxChannelDifference(img_full, img_no_robot, x, y) > 15) ++seen;
    }
  }
  v.visible = v.robot_pixels > 0 ? static_cast<double>(seen) / v.robot_pixels : 0.0;
  return v;
}

// Along L2's duct centre line, inside the duct: 2.2 m straight, the right
// turn, 2 m down the second leg.
sim::RenderSnapshot l2Robot() {
  return polylineSnapshot({{0.45, 0.0, 0.2}, {2.65, 0.0, 0.2}, {2.65, -2.0, 0.2}});
}

TEST(Cutaway, L2PlanViewShowsTheRobotWithTheRoofCutAway) {
  const scenes::Scene scene = loadShipped("chavin_location2");
  const auto cut = robotVisibility(scene, l2Robot(), "plan", std::nullopt);  // the scene camera's own cut-away
  const auto roofed = robotVisibility(scene, l2Robot(), "plan", render::Cutaway{});
  ASSERT_GT(cut.robot_pixels, 300);
  EXPECT_GT(cut.visible, 0.9);
  // The same figure with the roof drawn hides the robot: the test can fail.
  EXPECT_LT(roofed.visible, 0.1);
}

TEST(Cutaway, L2TranslucentWallsKeepTheRobotOpaque) {
  const scenes::Scene scene = loadShipped("chavin_location2");
  render::Cutaway translucent;
  translucent.mode = render::Cutaway::Mode::Translucent;
  translucent.opacity = 0.25;
  const auto v = robotVisibility(scene, l2Robot(), "plan", translucent);
  // Seen through the roof slab's two faces at a quarter opacity each, the
  // robot is tinted, not hidden.
  EXPECT_GT(v.visible, 0.8);
}

TEST(Cutaway, L3SectionShowsTheRampAndTheShaft) {
  const scenes::Scene scene = loadShipped("chavin_location3");
  // The duct centre line: level, 30 degree ramp, vertical shaft.
  const auto snap = polylineSnapshot({{0.4, 0.0, 0.175}, {0.65, 0.0, 0.175}, {1.689, 0.0, 0.775}, {1.689, 0.0, 1.9}});
  const auto cut = robotVisibility(scene, snap, "section", std::nullopt);
  const auto closed = robotVisibility(scene, snap, "section", render::Cutaway{});
  ASSERT_GT(cut.robot_pixels, 200);
  // The shaded underside of the tube comes within 15 levels of the dark far
  // wall behind it along a thin line; everything else of the robot shows.
  EXPECT_GT(cut.visible, 0.8);
  EXPECT_LT(closed.visible, 0.1);
}

TEST(Cutaway, BadCutawayInASceneIsAnErrorAtItsLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("vinesim_cutaway_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "kind: scene\nname: s\nduration_s: 1\nphysics_step_ms: 1\ncontrol_period_ms: 10\n"
                                   "robot: {preset: competition}\n"
                                   "cameras:\n"
                                   "  - {name: a, position_m: [0, -2, 1], look_at_m: [0, 0, 0], cutaway: sideways}\n"
                                   "  - {name: b, position_m: [0, -2, 1], look_at_m: [0, 0, 0], cutaway: {mode: translucent, opacity: 2}}\n";
  const auto r = scenes::loadScene((dir / "s.yaml").string());
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(r.ok());
  std::string all;
  for (const auto& d : r.diagnostics) all += scenes::formatDiagnostic(d) + "\n";
  EXPECT_NE(all.find("s.yaml:8:"), std::string::npos) << all;
  EXPECT_NE(all.find("none, section, roof, translucent"), std::string::npos) << all;
  EXPECT_NE(all.find("s.yaml:9:"), std::string::npos) << all;
  EXPECT_NE(all.find("opacity"), std::string::npos) << all;
}

TEST(Cutaway, SceneCamerasCarryTheirCutaway) {
  const auto l2 = sim::cameraSpecs(loadShipped("chavin_location2"));
  const auto plan = std::find_if(l2.begin(), l2.end(), [](const auto& c) { return c.name == "plan"; });
  ASSERT_NE(plan, l2.end());
  EXPECT_EQ(plan->cutaway.mode, render::Cutaway::Mode::Roof);
}

}  // namespace
