// The tip camera's lens: the equidistant fisheye puts a direction at angle
// theta from the axis at r = f theta pixels from the image centre (f from
// the field across the width), its vignetting scales brightness by
// cos(theta)^(4 k), and the cap's opaque rim shows where the geometry puts
// it once the field of view reaches it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "tests/sim/render/render_fixtures.h"

namespace {

using namespace vine::render;
constexpr double kPi = std::numbers::pi;

// Camera at the origin looking along +x, image up = +z, so image right = -y.
Camera lookingAlongX(double fov_rad) {
  Camera c;
  c.name = "fisheye";
  c.eye_m = Eigen::Vector3d::Zero();
  c.target_m = Eigen::Vector3d::UnitX();
  c.up = Eigen::Vector3d::UnitZ();
  c.lens = Lens::Fisheye;
  c.fisheye_fov_rad = fov_rad;
  return c;
}

// The direction at theta from the axis, phi from the image's right towards its top.
Eigen::Vector3d direction(double theta, double phi) {
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitX(), right = -Eigen::Vector3d::UnitY(), up = Eigen::Vector3d::UnitZ();
  return std::cos(theta) * forward + std::sin(theta) * (std::cos(phi) * right + std::sin(phi) * up);
}

// A small white sphere 2 m away in that direction, lit only by a light at
// the camera (so it looks the same all round its centre), on black.
RenderScene markerScene(const Eigen::Vector3d& dir) {
  RenderScene s;
  s.ground.visible = false;
  s.background = {0.0, 0.0, 0.0};
  s.ambient = 0.0;
  Primitive ball;
  ball.name = "marker";
  ball.shape = PrimitiveShape::Sphere;
  ball.radius_m = 0.05;
  ball.pose.position_m = 2.0 * dir;
  ball.colour = {1.0, 1.0, 1.0};
  s.primitives.push_back(ball);
  Light lamp;
  lamp.type = LightType::Point;
  lamp.position_m = Eigen::Vector3d::Zero();
  lamp.range_m = 10.0;
  lamp.intensity = 1.5;
  s.lights.push_back(lamp);
  return s;
}

// Centroid of the pixels brighter than `level` (green channel), image
// coordinates with pixel centres at +0.5; count in *n.
Eigen::Vector2d brightCentroid(const Image& img, int level, int* n) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  *n = 0;
  for (int y = 0; y < img.height_px; ++y) {
    for (int x = 0; x < img.width_px; ++x) {
      const int g = img.pixel(x, y)[1];
      if (g <= level) continue;
      sum += g * Eigen::Vector2d(x + 0.5, y + 0.5);
      weight += g;
      ++*n;
    }
  }
  return weight > 0.0 ? Eigen::Vector2d(sum / weight) : Eigen::Vector2d::Constant(-1.0);
}

class Fisheye : public ::testing::Test {
 protected:
  static constexpr int kW = 200, kH = 150;
  std::unique_ptr<Renderer> renderer = makeRenderer(Backend::OSMesa, kW, kH, RenderOptions{false, Antialiasing::None, 256});
};

TEST_F(Fisheye, MapsADirectionToThePixelTheEquidistantFormulaGives) {
  const double fov = 2.0 * kPi / 3.0;  // 120 degrees across the width
  const double f = (0.5 * kW) / (0.5 * fov);
  for (const auto& [theta_deg, phi_deg] : {std::pair{0.0, 0.0}, {25.0, 140.0}, {40.0, 30.0}, {55.0, -10.0}, {65.0, 32.0}, {55.0, 50.0}, {55.0, -130.0}, {58.0, 170.0}}) {
    const double theta = theta_deg * kPi / 180.0, phi = phi_deg * kPi / 180.0;
    const Image img = renderer->render(markerScene(direction(theta, phi)), lookingAlongX(fov));
    int n = 0;
    const Eigen::Vector2d c = brightCentroid(img, 40, &n);
    const Eigen::Vector2d expected(0.5 * kW + f * theta * std::cos(phi), 0.5 * kH - f * theta * std::sin(phi));
    ASSERT_GT(n, 3) << "marker not seen at theta " << theta_deg;
    EXPECT_NEAR(c.x(), expected.x(), 0.6) << "theta " << theta_deg << " phi " << phi_deg;
    EXPECT_NEAR(c.y(), expected.y(), 0.6) << "theta " << theta_deg << " phi " << phi_deg;
    // The pinhole camera of the same width would put it at f' tan(theta):
    // 35 px further out at 55 degrees, so the check tells the lenses apart.
  }
}

TEST_F(Fisheye, VignettingFollowsTheCosineLaw) {
  // A white plane filling the view, lit by the camera's light: compare the
  // same pixels with and without vignetting.
  RenderScene s;
  s.ground.visible = false;
  s.ambient = 0.0;
  Primitive wall;
  wall.name = "wall";
  wall.shape = PrimitiveShape::Sphere;  // the camera at its centre: every pixel sees the same distance
  wall.radius_m = 3.0;
  wall.colour = {0.8, 0.8, 0.8};
  s.primitives.push_back(wall);
  Light lamp;
  lamp.type = LightType::Point;
  lamp.range_m = 100.0;
  lamp.intensity = 0.8;
  s.lights.push_back(lamp);
  Camera plain = lookingAlongX(2.0 * kPi / 3.0);
  Camera vignetted = plain;
  vignetted.vignetting = 1.0;
  const Image a = renderer->render(s, plain);
  const Image b = renderer->render(s, vignetted);
  const double f = (0.5 * kW) / (kPi / 3.0);
  for (const int dx : {0, 30, 60, 90}) {
    const int x = kW / 2 + dx, y = kH / 2;
    const double theta = (dx + 0.5) / f;
    const double expected = std::pow(std::pow(std::cos(theta), 4.0), 1.0 / 2.2);  // in sRGB
    const double ratio = static_cast<double>(b.pixel(x, y)[0]) / a.pixel(x, y)[0];
    EXPECT_NEAR(ratio, expected, 0.03) << "theta " << theta * 180.0 / kPi << " deg";
  }
}

TEST_F(Fisheye, TipCameraIsAFisheyeOf120DegreesWithTheLedRing) {
  const RenderScene scene = fixtures::tipScene();
  const Camera c = tipCamera(scene, static_cast<double>(kW) / kH);
  EXPECT_EQ(c.lens, Lens::Fisheye);
  EXPECT_NEAR(c.fisheye_fov_rad, 2.0 * kPi / 3.0, 1e-12);
  EXPECT_GT(c.vignetting, 0.0);
  ASSERT_TRUE(c.headlight.has_value());
  EXPECT_EQ(c.headlight->type, LightType::Spot);
  EXPECT_TRUE(c.inside_tip_cap);
  EXPECT_EQ(tipCamera(scene, 1.0, Lens::Rectilinear).lens, Lens::Rectilinear);
}

// The rim (mount ring where the sleeve meets the nose) lies behind the
// lens: at theta = pi - atan(r_rim / (x_lens - x_rim)), out of a 120 degree
// view and inside a 270 degree one, where it shows as a dark ring between
// the actuator tubes. (With the archaeology body, 7.5 cm across, its
// rounded end hides the rim from the lens 1 cm ahead of it; a 4 cm body
// does not, so the rim is in view of the wide lens.)
TEST(FisheyeCap, RimShowsWhereItsGeometryPutsIt) {
  constexpr int kN = 240;
  auto renderer = makeRenderer(Backend::OSMesa, kN, kN, RenderOptions{false, Antialiasing::None, 256});
  RenderScene with_cap = fixtures::tipScene();
  with_cap.robot.body_radius_m = 0.02;
  with_cap.robot.actuator_radius_m = 0.008;
  RenderScene without_cap = with_cap;
  without_cap.robot.tip_cap.reset();
  const TipCap& cap = *with_cap.robot.tip_cap;
  Camera cam = tipCamera(with_cap, 1.0);
  cam.vignetting = 0.0;
  const double x_lens = with_cap.robot.body_radius_m + 0.01;  // tip frame: the tip at x = 0
  const double r_rim = 1.01 * (0.5 * cap.inner_diameter_m + cap.wall_m);
  const double theta_rim = kPi - std::atan2(r_rim, x_lens - (-0.5 * cap.rim_m));  // the band's middle
  for (const double fov : {2.0 * kPi / 3.0, 1.5 * kPi}) {
    cam.fisheye_fov_rad = fov;
    const Image a = renderer->render(with_cap, cam);
    const Image b = renderer->render(without_cap, cam);
    const double f = 0.5 * kN / (0.5 * fov);
    const double r = f * theta_rim;
    // Image angles between the actuators (at 60, 180 and 300 degrees).
    int rim_pixels = 0, checked = 0;
    for (const double phi_deg : {0.0, 120.0, 240.0}) {
      const double phi = phi_deg * kPi / 180.0;
      const int x = static_cast<int>(0.5 * kN + r * std::cos(phi)), y = static_cast<int>(0.5 * kN - r * std::sin(phi));
      if (x < 0 || y < 0 || x >= kN || y >= kN) continue;
      ++checked;
      const int da = a.pixel(x, y)[0] + a.pixel(x, y)[1] + a.pixel(x, y)[2];
      const int db = b.pixel(x, y)[0] + b.pixel(x, y)[1] + b.pixel(x, y)[2];
      if (db - da > 60) ++rim_pixels;  // darker with the cap
    }
    if (fov < kPi) {
      EXPECT_EQ(checked, 0) << "at 120 degrees the rim is outside the image";
      // ... and the clear shell, looked through from inside, is not drawn.
      EXPECT_LT(compareImages(a, b).mean_abs, 0.5);
    } else {
      EXPECT_EQ(checked, 3);
      EXPECT_EQ(rim_pixels, 3) << "rim at r = " << r << " px";
    }
  }
}

}  // namespace
