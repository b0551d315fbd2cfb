// The states a run keeps for its figures (sim/run/render_record.h): kept at
// the rate asked for and at the exact step an obstacle is passed, written
// and read back losing only float precision, drawn the same as the live
// state, and refused with a clear error when the file is foreign or cut.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/render/renderer.h"
#include "sim/run/render_record.h"
#include "tests/sim/figure_scenes.h"

namespace {

using namespace vine;

std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("vinesim_" + std::to_string(::getpid()) + "_" + name);
}

// The RoboSoft scene with the sand pit's pass gate moved 3 cm ahead of the
// starting tip, so that it is passed within the first second.
struct QuickPass {
  scenes::Scene scene = sim::testing::loadShipped("robosoft2018");
  QuickPass() {
    sim::ScenarioSettings probe;
    probe.duration_s = 0.01;
    const sim::Scenario start(scene, probe);
    const Eigen::Vector3d tip = start.twin().body().body().tipPosition();
    for (auto& o : scene.obstacles) {
      if (o.name == "sand_pit") o.pass->gate.point_m = tip + Eigen::Vector3d(0.03, 0.0, 0.0);
    }
  }
};

sim::RenderRecord runAndRecord(const scenes::Scene& scene, double duration, double rate_hz,
                               std::map<std::string, std::vector<std::int64_t>> after_pass = {},
                               render::RenderScene* live_end = nullptr) {
  sim::ScenarioSettings settings;
  settings.duration_s = duration;
  sim::Scenario scenario(scene, settings);
  sim::RenderRecorder rec(scene, rate_hz, {}, std::move(after_pass));
  rec.observe(scenario);
  while (scenario.step() == sim::RunStatus::Running) rec.observe(scenario);
  rec.finish(scenario);
  if (live_end != nullptr) *live_end = sim::renderFrame(sim::renderSceneBase(scene), scene, scenario, false);
  return rec.take();
}

TEST(RenderRecord, KeepsTheRateAndTheExactPassStep) {
  const QuickPass qp;
  const auto record = runAndRecord(qp.scene, 1.5, 10.0, {{"sand_pit", {50}}});
  const auto* pass = record.passed("sand_pit");
  ASSERT_NE(pass, nullptr) << "the moved gate was not passed";
  // The kept state is the step the scenario itself counts as the pass.
  const auto& end = record.snapshots.back();
  ASSERT_TRUE(end.obstacles[0].time_s.has_value());
  EXPECT_DOUBLE_EQ(pass->time_s, *end.obstacles[0].time_s);
  // ... and the one 50 steps later that was asked for.
  const bool after = std::any_of(record.snapshots.begin(), record.snapshots.end(),
                                 [&](const auto& s) { return s.step == pass->step + 50; });
  EXPECT_TRUE(after);
  // Every 100 steps (10 Hz at 1 ms) from 0, then the end: at least those.
  for (std::int64_t step = 0; step <= 1500; step += 100) {
    EXPECT_TRUE(std::any_of(record.snapshots.begin(), record.snapshots.end(),
                            [&](const auto& s) { return s.step == step; }))
        << "no state at step " << step;
  }
  EXPECT_EQ(record.snapshots.back().step, 1500);  // the end: 1.5 s at 1 ms
  EXPECT_NE(record.nearest(0.74), nullptr);
  EXPECT_NEAR(record.nearest(0.74)->time_s, 0.7, 1e-9);
}

TEST(RenderRecord, RoundTripDrawsLikeTheLiveState) {
  const scenes::Scene scene = sim::testing::loadShipped("robosoft2018");
  render::RenderScene live;
  const auto record = runAndRecord(scene, 0.6, 5.0, {}, &live);
  const auto file = tempFile("states.bin");
  sim::writeRenderRecord(file, record);
  const auto back = sim::readRenderRecord(file);
  std::filesystem::remove(file);
  ASSERT_EQ(back.snapshots.size(), record.snapshots.size());
  EXPECT_EQ(back.scene_name, "robosoft2018");
  EXPECT_EQ(back.obstacle_names, record.obstacle_names);
  for (std::size_t i = 0; i < record.snapshots.size(); ++i) {
    const auto& a = record.snapshots[i];
    const auto& b = back.snapshots[i];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.time_s, b.time_s);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t k = 0; k < a.frames.size(); ++k) {
      EXPECT_LT((a.frames[k].position_m - b.frames[k].position_m).norm(), 1e-6);  // float32 at 10 m: 1 um
      EXPECT_LT(a.frames[k].orientation.angularDistance(b.frames[k].orientation), 1e-6);
    }
    ASSERT_EQ(a.dynamic_poses.size(), b.dynamic_poses.size());
    EXPECT_EQ(a.obstacles.size(), b.obstacles.size());
  }
  // The last kept state draws the same picture as the live end state.
  const sim::RenderSceneBase base = sim::renderSceneBase(scene);
  const render::RenderScene kept = sim::renderFrame(base, scene, back.snapshots.back(), false);
  auto renderer = render::makeRenderer(render::Backend::OSMesa, 200, 120);
  const auto cam = sim::sceneCamera("aperture", live, base, sim::cameraSpecs(scene), 200.0 / 120.0);
  const auto d = render::compareImages(renderer->render(kept, cam), renderer->render(live, cam));
  EXPECT_LT(d.mean_abs, 0.05) << "p99 " << d.p99_pixel;
}

TEST(RenderRecord, ForeignOrCutFilesAreClearErrors) {
  const auto foreign = tempFile("foreign.bin");
  std::ofstream(foreign) << "t_s,length_m\n0,0\n";
  try {
    static_cast<void>(sim::readRenderRecord(foreign));
    FAIL() << "no error";
  } catch (const sim::RenderRecordError& e) {
    EXPECT_NE(std::string(e.what()).find("not a vinesim render-states file"), std::string::npos) << e.what();
  }
  const scenes::Scene scene = sim::testing::loadShipped("robosoft2018");
  const auto cut = tempFile("cut.bin");
  sim::writeRenderRecord(cut, runAndRecord(scene, 0.2, 10.0));
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 10);
  try {
    static_cast<void>(sim::readRenderRecord(cut));
    FAIL() << "no error";
  } catch (const sim::RenderRecordError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sim::readRenderRecord(tempFile("missing.bin")), sim::RenderRecordError);
  std::filesystem::remove(foreign);
  std::filesystem::remove(cut);
}

}  // namespace
