#include "sim/cli/render_command.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/cli/run_command.h"
#include "sim/render/camera.h"
#include "sim/render/png_writer.h"
#include "sim/render/renderer.h"
#include "sim/render/video.h"
#include "sim/run/render_adapter.h"
#include "sim/run/scenario.h"
#include "sim/run/summary.h"

namespace vine::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitFailed = 3;

struct Size {
  int w = 0;
  int h = 0;
};

std::optional<Size> parseSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  try {
    std::size_t used_w = 0;
    std::size_t used_h = 0;
    const std::string ws = text.substr(0, x);
    const std::string hs = text.substr(x + 1);
    Size s{std::stoi(ws, &used_w), std::stoi(hs, &used_h)};
    if (used_w != ws.size() || used_h != hs.size()) return std::nullopt;
    return s;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// One frame to render: the physics step it belongs to and its file.
struct FrameJob {
  std::int64_t step = 0;
  std::filesystem::path file;
};

}  // namespace

int renderScene(const RenderCommandOptions& o) {
  const auto size = parseSize(o.size);
  if (!size) {
    fmt::print(stderr, "--size:1:1: error: expected WxH in pixels, e.g. 1280x720, got '{}'\n", o.size);
    return kExitBadInput;
  }
  render::Backend backend;
  try {
    render::checkImageSize(size->w, size->h);
    backend = render::parseBackend(o.backend);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "--size:1:1: error: {}\n", e.what());
    return kExitBadInput;
  }
  if (!checkDurationOption(o.duration_s)) return kExitBadInput;
  if (!(o.fps >= 0.0 && o.fps <= 240.0)) {
    fmt::print(stderr, "--fps:1:1: error: frame rate must be in (0, 240]\n");
    return kExitBadInput;
  }
  if (!o.video.empty() && o.fps <= 0.0) {
    fmt::print(stderr, "--video:1:1: error: a video needs a frame rate: add --fps F\n");
    return kExitBadInput;
  }
  for (double t : o.at_s) {
    if (!(t >= 0.0)) {
      fmt::print(stderr, "--at:1:1: error: times must be >= 0 s\n");
      return kExitBadInput;
    }
  }

  const auto loaded = loadSceneForCli(o.scene, o.sets, "", o.teleop);
  if (!loaded) return kExitBadInput;
  const scenes::Scene& scene = *loaded;

  // The run lasts to the last requested frame.
  double duration = o.duration_s.value_or(scene.duration_s);
  if (o.fps <= 0.0 && !o.at_s.empty() && !o.duration_s) {
    duration = *std::max_element(o.at_s.begin(), o.at_s.end());
  }
  const double h = scene.physics_step_s;
  std::vector<FrameJob> jobs;
  const std::filesystem::path out(o.out);
  const bool single_file = out.extension() == ".png";
  if (o.fps > 0.0) {
    const auto n = static_cast<std::int64_t>(std::floor(duration * o.fps + 1e-9)) + 1;
    for (std::int64_t k = 0; k < n; ++k) {
      jobs.push_back({std::llround(static_cast<double>(k) / o.fps / h), out / fmt::format("frame_{:05d}.png", k)});
    }
  } else {
    std::vector<double> times = o.at_s;
    if (times.empty()) times.push_back(duration);
    for (double t : times) {
      const auto step = std::llround(std::min(t, duration) / h);
      const auto file = single_file && times.size() == 1 ? out : out / fmt::format("{}_t{:07.2f}.png", o.camera, t);
      jobs.push_back({step, file});
    }
  }
  if (single_file && jobs.size() > 1) {
    fmt::print(stderr, "--out:1:1: error: {} frames need a directory, not a .png file\n", jobs.size());
    return kExitBadInput;
  }
  std::sort(jobs.begin(), jobs.end(), [](const FrameJob& a, const FrameJob& b) { return a.step < b.step; });
  try {
    if (!single_file) std::filesystem::create_directories(out);
    render::checkWritablePath(jobs.front().file);
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}:1:1: error: cannot write here: {}\n", o.out, e.what());
    return kExitBadInput;
  }

  std::optional<std::filesystem::path> ffmpeg;
  std::string ffmpeg_missing;
  if (!o.video.empty()) {
    try {
      ffmpeg = render::locateFfmpeg();
    } catch (const render::MissingToolError& e) {
      ffmpeg_missing = e.what();
    }
  }

  sim::ScenarioSettings settings;
  settings.duration_s = duration + h;  // the last frame's step is inside the run
  const auto scenario = makeScenarioForCli(scene, settings, o.scene);
  if (!scenario) return kExitBadInput;
  const sim::RenderSceneBase base = sim::renderSceneBase(scene);
  const auto named = sim::cameraSpecs(scene);
  const double aspect = static_cast<double>(size->w) / static_cast<double>(size->h);
  try {
    // Unknown camera names fail before the run, not after it.
    static_cast<void>(render::selectCamera(o.camera, sim::renderFrame(base, scene, *scenario, false), named, aspect));
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "--camera:1:1: error: {}\n", e.what());
    return kExitBadInput;
  }

  // Frames rendered so far, for render.json: file name and simulated time.
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  try {
    auto renderer = render::makeRenderer(backend, size->w, size->h);
    // Frame sequences are encoded on a second thread at the fast level;
    // single figures at the smaller-file level.
    const bool sequence = jobs.size() > 1;
    std::optional<render::AsyncPngWriter> writer;
    if (sequence) writer.emplace(render::kPngLevelFrames, 4);
    std::unique_ptr<render::VideoPipe> video;
    if (ffmpeg) video = std::make_unique<render::VideoPipe>(*ffmpeg, o.video, size->w, size->h, o.fps);
    const InterruptFlag interrupt;
    std::size_t next = 0;
    while (next < jobs.size() && !interrupt.raised()) {
      while (next < jobs.size() && jobs[next].step <= scenario->twin().steps()) {
        const auto frame = sim::renderFrame(base, scene, *scenario, o.overlay);
        const auto camera = render::selectCamera(o.camera, frame, named, aspect);
        render::Image image = renderer->render(frame, camera);
        if (video) video->write(image);
        if (writer) {
          writer->submit(jobs[next].file, std::move(image));
        } else {
          render::writePng(jobs[next].file, image, render::kPngLevelFigure);
        }
        frames.push_back({{"file", jobs[next].file.filename().string()}, {"t_s", scenario->twin().time()}});
        ++next;
      }
      if (next >= jobs.size()) break;
      const auto status = scenario->step();
      if (status == sim::RunStatus::Diverged) break;
      if (status != sim::RunStatus::Running) {
        // The run ended early (goal reached, stalled): the remaining frames show its final state.
        for (std::size_t k = next; k < jobs.size(); ++k) jobs[k].step = scenario->twin().steps();
      }
    }
    const bool incomplete = next < jobs.size();
    // The frames made so far are kept (each PNG is written whole or not at all).
    if (writer) writer->finish();
    if (video) video->finish();
    if (!single_file) {
      nlohmann::ordered_json j{{"scene", scene.name},           {"camera", o.camera},
                               {"size_px", {size->w, size->h}}, {"frames_planned", jobs.size()},
                               {"frames_written", frames.size()}, {"sim_time_s", scenario->twin().time()},
                               {"incomplete", incomplete},      {"frames", frames}};
      if (!scenario->divergence().empty()) j["divergence"] = scenario->divergence();
      sim::writeFileAtomically((out / "render.json").string(), j.dump(2) + "\n");
    }
    if (scenario->status() == sim::RunStatus::Diverged) {
      fmt::print(stderr, "vinesim: error: the simulation diverged at t = {:.3f} s: {} ({} of {} frames written)\n",
                 scenario->twin().time(), scenario->divergence(), frames.size(), jobs.size());
      return kExitFailed;
    }
    if (incomplete) {
      fmt::print(stderr, "{}: interrupted at t = {:.3f} s: {} of {} frames written\n", scene.name,
                 scenario->twin().time(), frames.size(), jobs.size());
    } else if (!o.quiet) {
      fmt::print("{}: {} frame(s) from camera '{}' at {}x{} ({})\n", scene.name, jobs.size(), o.camera, size->w,
                 size->h, renderer->description());
    }
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "{}:1:1: error: {}\n", o.scene, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vinesim: error: rendering failed: {}\n", e.what());
    return kExitFailed;
  }
  if (!ffmpeg_missing.empty()) {
    fmt::print(stderr, "{}:1:1: error: {}\n", o.video, ffmpeg_missing);
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace vine::cli
