// Render cost for a scene the size of the RoboSoft 2018 course: a 9.5 m robot
// of 400 links (2.4 cm each) through a sand pit, an aperture wall, three
// stairs and four cylinders, at 1280x720 with shadows and FXAA on llvmpipe.
// Targets: <= 100 ms wall per frame with shadows (BM_RenderCourse/1/1);
// <= 1 s wall for a 6-panel figure drawn after the run (BM_PanelFigure:
// contexts, the six views, composition and the PNG, as `vinesim render
// --panel --run DIR` does them). Also the pieces of a frame: CPU
// tessellation alone, the frame without shadows/MSAA, the fisheye and
// rectilinear tip camera, a cut-away frame, and PNG encoding at the
// frame-sequence and figure levels.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <numbers>

#include "sim/render/camera.h"
#include "sim/render/figure.h"
#include "sim/render/png_writer.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_mesh.h"

namespace {

using namespace vine::render;

// CPU time of the whole process (all llvmpipe threads) [ms]: with 2 cores
// shared by other jobs, wall time swings with the load, CPU time much less.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

Primitive box(const char* name, Eigen::Vector3d centre, Eigen::Vector3d half, Rgb colour) {
  Primitive p;
  p.name = name;
  p.shape = PrimitiveShape::Box;
  p.half_extents_m = half;
  p.pose.position_m = centre;
  p.colour = colour;
  return p;
}

// Course along +x; the robot leaves its base at x = 0 and weaves through.
RenderScene courseScene() {
  RenderScene s;
  s.ground.grid_spacing_m = 0.5;
  const Rgb wood{0.70, 0.55, 0.38}, grey{0.6, 0.6, 0.62};
  s.primitives.push_back(box("sand", {1.5, 0.0, 0.01}, {0.75, 0.6, 0.01}, {0.86, 0.78, 0.55}));
  // Aperture wall at x = 3.2 with a 4 cm square hole centred at z = 0.1.
  const double hole = 0.02;
  s.primitives.push_back(box("wall-left", {3.2, -0.5 - hole, 0.3}, {0.02, 0.5, 0.3}, grey));
  s.primitives.push_back(box("wall-right", {3.2, 0.5 + hole, 0.3}, {0.02, 0.5, 0.3}, grey));
  s.primitives.push_back(box("wall-low", {3.2, 0.0, 0.5 * (0.1 - hole)}, {0.02, hole, 0.5 * (0.1 - hole)}, grey));
  s.primitives.push_back(box("wall-high", {3.2, 0.0, 0.35 + 0.5 * hole}, {0.02, hole, 0.25 - 0.5 * hole}, grey));
  for (int k = 0; k < 3; ++k) {  // stairs: 10 cm risers, 30 cm treads
    s.primitives.push_back(box("stair", {4.6 + 0.3 * k, 0.0, 0.05 * (k + 1)}, {0.15, 0.5, 0.05 * (k + 1)}, wood));
  }
  for (int k = 0; k < 4; ++k) {  // unstable cylinders
    Primitive c;
    c.name = "cylinder";
    c.shape = PrimitiveShape::Cylinder;
    c.radius_m = 0.05;
    c.height_m = 0.4;
    c.pose.position_m = {6.6 + 0.35 * k, (k % 2 == 0 ? 0.12 : -0.12), 0.2};
    c.colour = {0.85, 0.35, 0.25};
    s.primitives.push_back(c);
  }
  // Robot centreline: 400 links of 2.375 cm along a gentle weave in y,
  // climbing the stairs (smoothed steps) and dropping back to the ground
  // behind them; frames' +x follow the path.
  const int links = 400;
  const double length = 9.5;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= links; ++i) {
    const double x = length * i / links;
    const double y = 0.12 * std::sin(2.0 * std::numbers::pi * x / 2.5);
    const auto ramp = [](double u) { u = std::clamp(u, 0.0, 1.0); return u * u * (3.0 - 2.0 * u); };
    double z = 0.03;
    for (int k = 0; k < 3; ++k) z += 0.1 * ramp((x - (4.40 + 0.3 * k)) / 0.12);
    z -= 0.3 * ramp((x - 5.35) / 0.5);
    pts.emplace_back(x, y, z);
  }
  for (int i = 0; i <= links; ++i) {
    const Eigen::Vector3d t = (pts[static_cast<std::size_t>(std::min(i + 1, links))] -
                               pts[static_cast<std::size_t>(std::max(i - 1, 0))]).normalized();
    RenderPose f;
    f.position_m = pts[static_cast<std::size_t>(i)];
    f.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), t);
    s.robot.frames.push_back(f);
  }
  s.robot.actuator_pressure_pa = {9000.0, 2000.0, 0.0};
  BaseStation base;
  base.pose.position_m = {-0.1, 0.0, 0.1};
  base.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()));
  s.robot.base = base;
  Overlay o;
  o.time_s = 160.0;
  o.grown_length_m = length;
  o.obstacles = {{"sand pit", "passed"}, {"aperture", "passed"}, {"stairs", "passed"}, {"cylinders", "1 displaced"}};
  s.overlay = o;
  return s;
}

void BM_RenderCourse(benchmark::State& state) {
  RenderOptions options;
  options.shadows = state.range(0) != 0;
  options.antialiasing = static_cast<Antialiasing>(state.range(1));
  const RenderScene scene = courseScene();
  auto renderer = makeRenderer(Backend::OSMesa, 1280, 720, options);
  const Camera cam = overviewCamera(scene, 1280.0 / 720.0);
  benchmark::DoNotOptimize(renderer->render(scene, cam));  // shader JIT outside the timing
  const double cpu0 = processCpuMs();
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(scene, cam));
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
  const SceneGeometry g = buildGeometry(scene, false);
  state.counters["triangles"] = static_cast<double>(g.triangleCount());
}
// aa: 0 none, 1 FXAA (default), 2 4x MSAA.
BENCHMARK(BM_RenderCourse)->ArgNames({"shadows", "aa"})->Args({1, 1})->Args({1, 2})->Args({1, 0})->Args({0, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// lens: 0 rectilinear, 1 fisheye (the default tip camera: a cube map of the
// faces the image needs, then the equidistant remap).
void BM_TipCameraCourse(benchmark::State& state) {
  const RenderScene scene = courseScene();
  auto renderer = makeRenderer(Backend::OSMesa, 1280, 720);
  const Camera cam = tipCamera(scene, 1280.0 / 720.0, state.range(0) != 0 ? Lens::Fisheye : Lens::Rectilinear);
  benchmark::DoNotOptimize(renderer->render(scene, cam));
  const double cpu0 = processCpuMs();
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(scene, cam));
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TipCameraCourse)->ArgName("fisheye")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The overview with a roof cut-away (the Chavin figures' mode): the clip
// plane costs a discard per obstacle fragment.
void BM_CutawayCourse(benchmark::State& state) {
  const RenderScene scene = courseScene();
  auto renderer = makeRenderer(Backend::OSMesa, 1280, 720);
  Camera cam = overviewCamera(scene, 1280.0 / 720.0);
  cam.cutaway.mode = state.range(0) == 0 ? Cutaway::Mode::Roof : Cutaway::Mode::Translucent;
  benchmark::DoNotOptimize(renderer->render(scene, cam));
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(scene, cam));
}
BENCHMARK(BM_CutawayCourse)->ArgName("translucent")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

Bounds boundsOfNamed(const RenderScene& scene, const std::string& name) {
  RenderScene part;
  for (const auto& p : scene.primitives) {
    if (p.name.rfind(name, 0) == 0) part.primitives.push_back(p);
  }
  return sceneBounds(part);
}

// A 6-panel figure after the run, as the CLI draws it from kept states:
// the overview across the top (1932 x 644) and five 640 x 360 cells (four
// obstacle close-ups, the fisheye tip camera), the two contexts made inside
// the timing, composed, labelled and written as a figure PNG.
void BM_PanelFigure(benchmark::State& state) {
  const RenderScene scene = courseScene();
  const auto file = std::filesystem::temp_directory_path() / "vinesim_bench_panel.png";
  const PanelLayout layout = panelLayout(6, 640, 360, 3, true);
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    auto wide = makeRenderer(Backend::OSMesa, layout.cells[0].w, layout.cells[0].h);
    auto cell = makeRenderer(Backend::OSMesa, 640, 360);
    std::vector<Image> images;
    std::vector<std::string> labels;
    images.push_back(wide->render(scene, overviewCamera(scene, static_cast<double>(layout.cells[0].w) / layout.cells[0].h)));
    labels.emplace_back("(a) overview, end, t = 160.0 s");
    const char* obstacles[] = {"sand", "wall", "stair", "cylinder"};
    for (const char* name : obstacles) {
      images.push_back(cell->render(scene, obstacleCamera(name, boundsOfNamed(scene, name), scene, 640.0 / 360.0)));
      labels.push_back(panelLetter(labels.size()) + " " + name + ", passed at t = 80.0 s");
    }
    images.push_back(cell->render(scene, tipCamera(scene, 640.0 / 360.0)));
    labels.emplace_back("(f) tip, end");
    writePng(file, composePanels(layout, images, labels), kPngLevelFigure);
  }
  state.counters["cpu_ms_all_threads"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
  state.counters["figure_px"] = static_cast<double>(layout.width_px) * layout.height_px;
  std::filesystem::remove(file);
}
BENCHMARK(BM_PanelFigure)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_TessellateCourse(benchmark::State& state) {
  const RenderScene scene = courseScene();
  for (auto _ : state) benchmark::DoNotOptimize(buildGeometry(scene, false));
}
BENCHMARK(BM_TessellateCourse)->Unit(benchmark::kMillisecond);

void BM_PngEncode(benchmark::State& state) {
  const RenderScene scene = courseScene();
  auto renderer = makeRenderer(Backend::OSMesa, 1280, 720);
  const Image frame = renderer->render(scene, overviewCamera(scene, 1280.0 / 720.0));
  const auto path = std::filesystem::temp_directory_path() / "vinesim_bench_render.png";
  const int level = static_cast<int>(state.range(0));
  for (auto _ : state) writePng(path, frame, level);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_PngEncode)->ArgName("level")->Arg(kPngLevelFrames)->Arg(kPngLevelFigure)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame sequence as the CLI writes it: render on this thread, encode at
// level 1 on the writer's thread; time per frame is the throughput.
void BM_FrameSequence(benchmark::State& state) {
  const RenderScene scene = courseScene();
  auto renderer = makeRenderer(Backend::OSMesa, 1280, 720);
  const Camera cam = overviewCamera(scene, 1280.0 / 720.0);
  const auto dir = std::filesystem::temp_directory_path() / "vinesim_bench_frames";
  std::filesystem::create_directories(dir);
  benchmark::DoNotOptimize(renderer->render(scene, cam));
  std::size_t n = 0;
  {
    AsyncPngWriter writer(kPngLevelFrames, 4);
    for (auto _ : state) writer.submit(dir / ("frame_" + std::to_string(n++ % 8) + ".png"), renderer->render(scene, cam));
    writer.finish();
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FrameSequence)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
