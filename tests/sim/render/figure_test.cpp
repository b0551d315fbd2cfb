// Figure pieces without the scene: panel layouts tile without overlap, the
// composed figure holds each panel where its cell is, plan-view outlines are
// the convex hulls of the objects' footprints, and golden images of the
// new looks (a fisheye tip view, a cut-away with the clear cap).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/render/figure.h"
#include "sim/render/footprint.h"
#include "sim/render/png_writer.h"
#include "sim/render/renderer.h"
#include "tests/sim/render/render_fixtures.h"

namespace {

using namespace vine::render;

TEST(PanelLayout, CellsTileTheFigureWithoutOverlap) {
  for (const bool wide : {false, true}) {
    for (const std::size_t n : {std::size_t{1}, std::size_t{4}, std::size_t{6}, std::size_t{7}}) {
      const PanelLayout l = panelLayout(n, 320, 180, 3, wide);
      ASSERT_EQ(l.cells.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        const PanelCell& a = l.cells[i];
        EXPECT_GE(a.x, 0);
        EXPECT_GE(a.y, 0);
        EXPECT_LE(a.x + a.w, l.width_px);
        EXPECT_LE(a.y + a.h, l.height_px);
        for (std::size_t j = i + 1; j < n; ++j) {
          const PanelCell& b = l.cells[j];
          const bool apart = a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
          EXPECT_TRUE(apart) << "cells " << i << " and " << j << " overlap (wide " << wide << ", n " << n << ")";
        }
      }
      if (wide && n > 1) {
        EXPECT_EQ(l.cells[0].w, l.width_px - 12);  // the whole top row, inside the 6 px margins
        EXPECT_EQ(l.cells[0].h, std::lround(l.cells[0].w / 3.0));
      }
    }
  }
}

TEST(PanelLayout, ComposedFigureHoldsEachPanelInItsCellWithItsLabel) {
  const PanelLayout l = panelLayout(3, 60, 40, 3, false);
  std::vector<Image> images;
  for (int i = 0; i < 3; ++i) {
    Image img(60, 40);
    std::fill(img.rgb.begin(), img.rgb.end(), static_cast<std::uint8_t>(60 + 60 * i));
    images.push_back(img);
  }
  const Image fig = composePanels(l, images, {"(a) one", "(b) two", ""});
  for (int i = 0; i < 3; ++i) {
    const PanelCell& c = l.cells[static_cast<std::size_t>(i)];
    EXPECT_EQ(fig.pixel(c.x + c.w - 2, c.y + c.h - 2)[0], 60 + 60 * i);  // away from the label
  }
  // The label box darkens the top-left of a labelled panel, not of the unlabelled one.
  EXPECT_LT(fig.pixel(l.cells[1].x + 1, l.cells[1].y + 1)[0], 120);
  EXPECT_EQ(fig.pixel(l.cells[2].x + 1, l.cells[2].y + 1)[0], 180);
  // Gaps are white.
  EXPECT_EQ(fig.pixel(0, 0)[0], 255);
  EXPECT_THROW(composePanels(l, images, {"a", "b"}), std::invalid_argument);
  EXPECT_EQ(panelLetter(0), "(a)");
  EXPECT_EQ(panelLetter(25), "(z)");
  EXPECT_EQ(panelLetter(26), "(aa)");
}

TEST(Footprint, OutlinesAreTheHullsOfTheFootprints) {
  RenderScene s;
  Primitive box;
  box.name = "box";
  box.half_extents_m = {0.5, 0.25, 1.0};
  box.pose.position_m = {2.0, 1.0, 1.0};
  box.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  s.primitives.push_back(box);
  Primitive cyl;
  cyl.name = "cyl";
  cyl.shape = PrimitiveShape::Cylinder;
  cyl.radius_m = 0.1;
  cyl.height_m = 0.3;
  cyl.pose.position_m = {-1.0, 0.0, 0.15};
  s.primitives.push_back(cyl);
  const auto outlines = planOutlines(s);
  ASSERT_EQ(outlines.size(), 2u);
  // The box: its 4 footprint corners, counter-clockwise (positive area 2 * 0.5 * 2 * 0.25 = 0.5 m^2).
  ASSERT_EQ(outlines[0].points_m.size(), 4u);
  double area = 0.0;
  const auto& p = outlines[0].points_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(area, 0.5, 1e-6);
  for (const auto& q : p) EXPECT_NEAR((q - Eigen::Vector2d(2.0, 1.0)).norm(), std::hypot(0.5, 0.25), 1e-6);
  // The cylinder: its rim, every point at the radius.
  EXPECT_GE(outlines[1].points_m.size(), 16u);
  for (const auto& q : outlines[1].points_m) EXPECT_NEAR((q - Eigen::Vector2d(-1.0, 0.0)).norm(), 0.1, 1e-6);
  std::ostringstream csv;
  writeOutlinesCsv(csv, outlines, "test");
  EXPECT_NE(csv.str().find("# box\n"), std::string::npos);
  EXPECT_EQ(convexHull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);  // collinear: no outline
}

// Golden images of the new looks; regenerate with VINESIM_UPDATE_GOLDEN=1
// (as in golden_image_test.cpp) and view them before committing.
std::filesystem::path golden(const char* name) {
  return std::filesystem::path(__FILE__).parent_path() / "golden" / name;
}

void checkGolden(const Image& img, const char* name) {
  if (std::getenv("VINESIM_UPDATE_GOLDEN") != nullptr) {
    writePng(golden(name), img, kPngLevelFigure);
    GTEST_SKIP() << "golden image written to " << golden(name);
  }
  ASSERT_TRUE(std::filesystem::exists(golden(name))) << golden(name);
  const ImageDifference d = compareImages(img, readPng(golden(name)));
  // The tolerance of golden_image_test.cpp (llvmpipe drift, not a moved robot).
  EXPECT_TRUE(d.mean_abs <= 1.5 && d.p99_pixel <= 24.0) << name << ": mean " << d.mean_abs << " p99 " << d.p99_pixel;
}

TEST(FigureGolden, FisheyeTipView) {
  const RenderScene scene = fixtures::tipScene();
  auto renderer = makeRenderer(Backend::OSMesa, 160, 120);
  checkGolden(renderer->render(scene, tipCamera(scene, 160.0 / 120.0)), "tip_fisheye.png");
}

TEST(FigureGolden, RoofCutAwayWithTheClearCap) {
  RenderScene scene = fixtures::tinyScene();
  scene.robot.tip_cap = TipCap{};
  // A roof over the robot at 0.45 m: the roof cut-away at 0.35 m removes it.
  Primitive roof;
  roof.name = "roof";
  roof.half_extents_m = {0.6, 0.5, 0.03};
  roof.pose.position_m = {0.3, 0.0, 0.5};
  scene.primitives.push_back(roof);
  Camera cam = fixtures::tinyCamera();
  cam.cutaway.mode = Cutaway::Mode::Roof;
  cam.cutaway.height_m = 0.35;
  auto renderer = makeRenderer(Backend::OSMesa, 160, 120);
  const Image cut = renderer->render(scene, cam);
  checkGolden(cut, "tiny_roof_cutaway.png");
  // Without the cut-away the roof hides the robot: a different picture.
  cam.cutaway = {};
  EXPECT_GT(compareImages(cut, renderer->render(scene, cam)).changed_fraction, 0.05);
}

}  // namespace
