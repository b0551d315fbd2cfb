// Cameras: automatic framing keeps the whole robot in view (checked by
// projecting the frames, independent of the renderer); the tip camera sees
// something else than the overview, rolls with the body, and named-camera
// lookup rejects unknown names with the list of known ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "tests/sim/render/render_fixtures.h"

namespace {

using namespace vine::render;

// Angle between the view axis and the direction to p, against the half
// fields of view: inside the frustum when below both.
bool inView(const Camera& c, const Eigen::Vector3d& p, double aspect) {
  const Eigen::Vector3d f = (c.target_m - c.eye_m).normalized();
  const Eigen::Vector3d s = f.cross(c.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const Eigen::Vector3d d = p - c.eye_m;
  const double z = d.dot(f);
  if (z <= 0.0) return false;
  const double tan_y = std::tan(0.5 * c.fov_y_rad);
  return std::abs(d.dot(u) / z) <= tan_y && std::abs(d.dot(s) / z) <= aspect * tan_y;
}

TEST(Camera, AutoFramingContainsTheWholeRobot) {
  // A long robot (3 m) bending up: the framing must pull back far enough.
  RenderScene scene;
  scene.robot = fixtures::arcRobot({0.0, 0.0, 0.05}, 1.5, 3.0, 60);
  for (const double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    const Camera c = autoFrameRobot(scene, aspect);
    for (const auto& f : scene.robot.frames) {
      EXPECT_TRUE(inView(c, f.position_m, aspect)) << "aspect " << aspect << " point " << f.position_m.transpose();
    }
  }
}

TEST(Camera, OverviewContainsTheObstacles) {
  RenderScene scene = fixtures::tinyScene();
  const Camera c = overviewCamera(scene, 4.0 / 3.0);
  const Bounds b = sceneBounds(scene);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? b.max_m.x() : b.min_m.x(), (i & 2) ? b.max_m.y() : b.min_m.y(),
                                 (i & 4) ? b.max_m.z() : b.min_m.z());
    // The bounding sphere, not the box, is framed: the box corners lie on it, so all are in view.
    EXPECT_TRUE(inView(c, corner, 4.0 / 3.0)) << corner.transpose();
  }
}

TEST(Camera, TipCameraLooksAlongTheTipAndRollsWithIt) {
  RenderScene scene = fixtures::tipScene();
  const Camera c = tipCamera(scene, 1.0);
  const Eigen::Matrix3d r = scene.robot.frames.back().orientation.toRotationMatrix();
  EXPECT_NEAR((c.target_m - c.eye_m).normalized().dot(r.col(0)), 1.0, 1e-12);
  EXPECT_NEAR(c.up.dot(r.col(2)), 1.0, 1e-12);
  // 120 degrees across the image width; square image: also vertically.
  EXPECT_NEAR(c.fov_y_rad, 2.0 * std::numbers::pi / 3.0, 1e-12);
  ASSERT_TRUE(c.headlight.has_value());
  EXPECT_EQ(c.headlight->type, LightType::Spot);
  EXPECT_TRUE(c.inside_tip_cap);
}

TEST(Camera, TipCameraNeedsARobot) {
  RenderScene empty;
  EXPECT_THROW(tipCamera(empty, 1.0), std::invalid_argument);
}

TEST(Camera, UnknownNameIsAClearError) {
  const RenderScene scene = fixtures::tinyScene();
  std::vector<CameraSpec> named(1);
  named[0].name = "aperture";
  EXPECT_EQ(selectCamera("aperture", scene, named, 1.0).name, "aperture");
  EXPECT_EQ(selectCamera("overview", scene, named, 1.0).name, "overview");
  try {
    static_cast<void>(selectCamera("stairz", scene, named, 1.0));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown camera 'stairz'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("aperture"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tip"), std::string::npos) << msg;
  }
}

TEST(Camera, TipAttachedSpecFollowsTheTipFrame) {
  RenderScene scene = fixtures::tipScene();
  CameraSpec spec;
  spec.name = "chase";
  spec.attached_to_tip = true;
  spec.eye_m = {-0.5, 0.0, 0.2};  // behind and above the tip, in the tip frame
  spec.target_m = {0.3, 0.0, 0.0};
  const Camera c = selectCamera("chase", scene, {spec}, 1.0);
  const RenderPose& tip = scene.robot.frames.back();
  EXPECT_TRUE(c.eye_m.isApprox(tip.position_m + tip.orientation * spec.eye_m, 1e-12));
}

// Pixel (x, y) of `a` rotated a quarter turn counter-clockwise (square image):
// the right edge's middle goes to the top edge's middle.
Image rotateCcw(const Image& a) {
  const int n = a.width_px;
  Image out(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) std::copy(a.pixel(x, y), a.pixel(x, y) + 3, out.pixel(y, n - 1 - x));
  return out;
}

class TipRender : public ::testing::Test {
 protected:
  static constexpr int kN = 96;
  std::unique_ptr<Renderer> renderer = makeRenderer(Backend::OSMesa, kN, kN);
};

TEST_F(TipRender, TipFrameDiffersFromOverview) {
  const RenderScene scene = fixtures::tipScene();
  const Image tip = renderer->render(scene, tipCamera(scene, 1.0));
  const Image overview = renderer->render(scene, overviewCamera(scene, 1.0));
  // The tip camera stands 0.8 m from a wall that fills its view; the overview
  // sees ground, sky and the robot from outside. Most pixels differ a lot.
  const ImageDifference d = compareImages(tip, overview);
  EXPECT_GT(d.mean_abs, 20.0);
  EXPECT_GT(d.changed_fraction, 0.5);
}

TEST_F(TipRender, RollingTheTipRotatesTheImage) {
  RenderScene scene = fixtures::tipScene();
  const Image a = renderer->render(scene, tipCamera(scene, 1.0));
  // Roll every frame +90 degrees about its own +x (the tube axis). The tip
  // camera's up (frame +z) turns to where its right (-y) was, so what was
  // at the right of the image is now at the top: a counter-clockwise quarter
  // turn of the picture. The world (and its lighting) is unchanged, and a
  // quarter turn of a square symmetric frustum maps pixel centres onto
  // pixel centres, so only FXAA and shadow-filter details may differ.
  for (auto& f : scene.robot.frames) {
    f.orientation = f.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()));
  }
  const Image b = renderer->render(scene, tipCamera(scene, 1.0));
  const ImageDifference rotated = compareImages(b, rotateCcw(a));
  const ImageDifference unrotated = compareImages(b, a);
  EXPECT_LT(rotated.mean_abs, 2.0) << "p99 " << rotated.p99_pixel;
  EXPECT_GT(unrotated.mean_abs, 10.0 * std::max(rotated.mean_abs, 0.5));
}

}  // namespace
