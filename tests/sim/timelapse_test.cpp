// Time-lapse figures: the body drawn at each asked time, older fainter. A
// body pivoting about its base is drawn at K angles and seen from above;
// along a circle around the base there must be exactly K separate body
// images, and the oldest must differ from the floor less than the newest.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/renderer.h"
#include "tests/sim/figure_scenes.h"

namespace {

using namespace vine;
constexpr double kPi = std::numbers::pi;
constexpr int kW = 400, kH = 400;

// A straight 0.45 m body from the RoboSoft base, turned by `angle` about z.
sim::RenderSnapshot armAt(const scenes::Scene& scene, double angle, double t_s) {
  const Eigen::Vector3d start = scene.robot_base.position_m;
  return sim::testing::polylineSnapshot({start, start + 0.45 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0)},
                                        t_s);
}

struct Runs {
  int count = 0;
  std::vector<int> contrast;  // largest difference from the floor in each run
};

// Runs of pixels along the circle of radius r [m] around the base, from -80
// to +80 degrees, whose colour differs from the empty floor by more than 12.
Runs runsAlongArc(const render::Image& img, const render::Image& floor, const render::Camera& cam, double r) {
  // Plan view: the camera looks straight down; world x is image up, y image left.
  const double half_h = std::tan(0.5 * cam.fov_y_rad) * (cam.eye_m.z() - 0.04);
  const double px_per_m = 0.5 * kH / half_h;
  Runs out;
  bool inside = false;
  int last_body = -1000;
  for (int k = 0; k <= 1600; ++k) {
    const double a = (-80.0 + 0.1 * k) * kPi / 180.0;
    const double x = cam.target_m.x() + r * std::cos(a), y = cam.target_m.y() + r * std::sin(a);
    const int u = static_cast<int>(0.5 * kW - (y - cam.target_m.y()) * px_per_m);
    const int v = static_cast<int>(0.5 * kH - (x - cam.target_m.x()) * px_per_m);
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{img.pixel(u, v)[c]} - int{floor.pixel(u, v)[c]}));
    const bool body = d > 12;
    // One body is a main tube and three actuator tubes, whose pale grey is
    // close to the floor's: gaps under 6 degrees (a body is about 15 wide
    // here, the bodies are 30 or more apart) are inside one body.
    if (body && !inside && k - last_body > 60) {
      ++out.count;
      out.contrast.push_back(0);
    }
    if (body) {
      out.contrast.back() = std::max(out.contrast.back(), d);
      last_body = k;
    }
    inside = body;
  }
  return out;
}

class TimeLapse : public ::testing::TestWithParam<int> {};

TEST_P(TimeLapse, HasOneBodyImagePerTimeAskedFor) {
  const int k = GetParam();
  const scenes::Scene scene = sim::testing::loadShipped("robosoft2018");
  const sim::RenderSceneBase base = sim::renderSceneBase(scene);
  std::vector<sim::RenderSnapshot> snaps;
  for (int i = 0; i < k; ++i) {
    const double angle = (-60.0 + 120.0 * i / (k - 1)) * kPi / 180.0;
    snaps.push_back(armAt(scene, angle, 10.0 * i));
  }
  std::vector<const sim::RenderSnapshot*> ptrs;
  for (const auto& s : snaps) ptrs.push_back(&s);
  const render::RenderScene lapse = sim::timeLapseFrame(base, scene, ptrs, false);
  ASSERT_EQ(lapse.ghosts.size(), static_cast<std::size_t>(k - 1));
  render::RenderScene floor = lapse;
  floor.ghosts.clear();
  floor.robot.frames.clear();
  render::Camera cam;
  cam.name = "plan";
  cam.target_m = scene.robot_base.position_m;
  cam.target_m.z() = 0.0;
  cam.eye_m = cam.target_m + Eigen::Vector3d(0.0, 0.0, 1.6);
  cam.up = Eigen::Vector3d::UnitX();
  cam.fov_y_rad = 0.75;
  auto renderer = render::makeRenderer(render::Backend::OSMesa, kW, kH, render::RenderOptions{false});
  const render::Image img = renderer->render(lapse, cam);
  const render::Image empty = renderer->render(floor, cam);
  const Runs runs = runsAlongArc(img, empty, cam, 0.35);
  EXPECT_EQ(runs.count, k);
  // Fading: the oldest body stands out from the floor less than the newest.
  ASSERT_EQ(runs.contrast.size(), static_cast<std::size_t>(k));
  EXPECT_LT(runs.contrast.front() + 10, runs.contrast.back());
}

INSTANTIATE_TEST_SUITE_P(Counts, TimeLapse, ::testing::Values(3, 5));

}  // namespace
