#include "sim/cli/render_command.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <stdexcept>

#include "sim/cli/run_command.h"
#include "sim/render/camera.h"
#include "sim/render/figure.h"
#include "sim/render/footprint.h"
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
constexpr const char* kStatesFile = "render_states.bin";

// A usage problem, reported as `option:1:1: error: message` (exit 2).
struct UsageError {
  std::string where;
  std::string message;
};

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

std::optional<double> parseNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// When a view is drawn.
struct When {
  enum class Kind { Time, End, Obstacle };
  Kind kind = Kind::End;
  double t_s = 0.0;       // Time [s]
  std::string obstacle;   // Obstacle: at its pass ...
  double offset_s = 0.0;  // ... plus this [s]
};

// "12.5", "end", "obstacle:aperture", "obstacle:aperture+1.5".
std::optional<When> parseWhen(const std::string& text) {
  When w;
  if (text == "end") return w;
  if (text.rfind("obstacle:", 0) == 0) {
    w.kind = When::Kind::Obstacle;
    std::string rest = text.substr(9);
    if (const auto plus = rest.find('+'); plus != std::string::npos) {
      const auto offset = parseNumber(rest.substr(plus + 1));
      if (!offset) return std::nullopt;
      w.offset_s = *offset;
      rest.resize(plus);
    }
    if (rest.empty()) return std::nullopt;
    w.obstacle = rest;
    return w;
  }
  const auto t = parseNumber(text);
  if (!t || *t < 0.0) return std::nullopt;
  w.kind = When::Kind::Time;
  w.t_s = *t;
  return w;
}

// none | roof[:H] | translucent[:OPACITY] | section[:PX,PY,PZ,NX,NY,NZ]
std::optional<render::Cutaway> parseCutaway(const std::string& text) {
  render::Cutaway c;
  const auto colon = text.find(':');
  const std::string mode = text.substr(0, colon);
  std::vector<double> values;
  if (colon != std::string::npos) {
    std::string rest = text.substr(colon + 1);
    std::size_t start = 0;
    while (true) {
      const auto comma = rest.find(',', start);
      const auto v = parseNumber(rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (!v) return std::nullopt;
      values.push_back(*v);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (mode == "none" && values.empty()) return c;
  if (mode == "roof" && values.size() <= 1) {
    c.mode = render::Cutaway::Mode::Roof;
    if (!values.empty()) c.height_m = values[0];
    return c;
  }
  if (mode == "translucent" && values.size() <= 1) {
    c.mode = render::Cutaway::Mode::Translucent;
    if (!values.empty()) c.opacity = values[0];
    if (!(c.opacity > 0.0 && c.opacity <= 1.0)) return std::nullopt;
    return c;
  }
  if (mode == "section" && (values.empty() || values.size() == 6)) {
    c.mode = render::Cutaway::Mode::Section;
    if (!values.empty()) {
      c.point_m = {values[0], values[1], values[2]};
      c.normal = {values[3], values[4], values[5]};
      if (c.normal.norm() < 1e-9) return std::nullopt;
    }
    return c;
  }
  return std::nullopt;
}

struct View {
  std::string camera;
  When when;
};

// The views of the default panel: the overview at the end; each named
// camera (at its obstacle's pass when it is named after one); a close-up of
// each scored obstacle without a camera of its own, at its pass; the tip
// camera when the robot carries one.
std::vector<View> automaticPanel(const scenes::Scene& scene) {
  std::vector<View> views{{"overview", {}}};
  const auto isObstacle = [&](const std::string& name) {
    return std::any_of(scene.obstacles.begin(), scene.obstacles.end(), [&](const auto& o) { return o.name == name; });
  };
  const auto hasCamera = [&](const std::string& name) {
    return std::any_of(scene.cameras.begin(), scene.cameras.end(), [&](const auto& c) { return c.name == name; });
  };
  std::string tip;
  for (const auto& c : scene.cameras) {
    if (c.attached_to_tip && c.position_m.isZero()) {
      if (tip.empty()) tip = c.name;
      continue;
    }
    if (c.name == "overview") continue;
    View v{c.name, {}};
    if (isObstacle(c.name)) v.when = {When::Kind::Obstacle, 0.0, c.name, 0.0};
    views.push_back(v);
  }
  for (const auto& o : scene.obstacles) {
    if (o.pass && !hasCamera(o.name)) views.push_back({o.name, {When::Kind::Obstacle, 0.0, o.name, 0.0}});
  }
  if (scene.robot.body.tip_cap.present) views.push_back({tip.empty() ? "tip" : tip, {}});
  return views;
}

// A snapshot for a view, and what the label says about its time.
struct Resolved {
  const sim::RenderSnapshot* snap = nullptr;
  std::string when;  // e.g. "t = 12.3 s", "passed at t = 31.2 s"
};

std::optional<Resolved> resolve(const When& w, const sim::RenderRecord& record, bool automatic, std::string& error) {
  Resolved r;
  switch (w.kind) {
    case When::Kind::Time:
      r.snap = record.nearest(w.t_s);
      r.when = fmt::format("t = {:.1f} s", r.snap->time_s);
      return r;
    case When::Kind::End:
      r.snap = &record.snapshots.back();
      r.when = fmt::format("end, t = {:.1f} s", r.snap->time_s);
      return r;
    case When::Kind::Obstacle: {
      const sim::RenderSnapshot* pass = record.passed(w.obstacle);
      if (pass == nullptr) {
        if (!automatic) {
          error = "obstacle '" + w.obstacle + "' was not passed in this run";
          return std::nullopt;
        }
        r.snap = &record.snapshots.back();
        r.when = fmt::format("not passed, t = {:.1f} s", r.snap->time_s);
        return r;
      }
      if (w.offset_s == 0.0) {
        r.snap = pass;
        r.when = fmt::format("passed at t = {:.1f} s", pass->time_s);
      } else {
        r.snap = record.nearest(pass->time_s + w.offset_s);
        r.when = fmt::format("t = {:.1f} s, {:+.1f} s from its pass", r.snap->time_s, r.snap->time_s - pass->time_s);
      }
      return r;
    }
  }
  return std::nullopt;
}

// Renderers by image size, made on first use (a context each).
class RendererPool {
 public:
  explicit RendererPool(render::Backend backend) : backend_(backend) {}
  render::Renderer& get(int w, int h) {
    auto& r = pool_[{w, h}];
    if (!r) r = render::makeRenderer(backend_, w, h);
    return *r;
  }
  std::string description() { return pool_.empty() ? std::string() : pool_.begin()->second->description(); }

 private:
  render::Backend backend_;
  std::map<std::pair<int, int>, std::unique_ptr<render::Renderer>> pool_;
};

// What every view of one command shares.
struct Drawing {
  const scenes::Scene& scene;
  sim::RenderSceneBase base;
  std::vector<render::CameraSpec> named;
  std::optional<render::Cutaway> cutaway;
  std::optional<render::Lens> lens;
};

// An automatic obstacle close-up (a name that is neither a scene camera nor
// a built-in) sees through the walls as the scene's overview does.
render::Camera viewCamera(const Drawing& d, const std::string& name, const render::RenderScene& frame, double aspect) {
  render::Camera cam = sim::sceneCamera(name, frame, d.base, d.named, aspect);
  const bool named = std::any_of(d.named.begin(), d.named.end(), [&](const auto& c) { return c.name == name; });
  const bool builtin = name == "auto" || name == "overview" || name == "tip";
  if (!named && !builtin) {
    for (const auto& c : d.named) {
      if (c.name == "overview") cam.cutaway = c.cutaway;
    }
  }
  if (d.cutaway && !cam.inside_tip_cap) cam.cutaway = *d.cutaway;
  if (d.lens) cam.lens = *d.lens;
  return cam;
}

// How much wider than high the scene looks from this camera (its bounds'
// corners on the image plane's axes): a course far longer than wide asks
// for an overview across the whole top of a panel figure.
double projectedAspect(const render::Camera& cam, const render::RenderScene& frame) {
  const render::Bounds b = render::sceneBounds(frame);
  if (b.empty()) return 1.0;
  const Eigen::Vector3d f = (cam.target_m - cam.eye_m).normalized();
  const Eigen::Vector3d s = f.cross(cam.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  double s0 = 1e300, s1 = -1e300, u0 = 1e300, u1 = -1e300;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? b.max_m.x() : b.min_m.x(), (i & 2) ? b.max_m.y() : b.min_m.y(),
                            (i & 4) ? b.max_m.z() : b.min_m.z());
    s0 = std::min(s0, c.dot(s));
    s1 = std::max(s1, c.dot(s));
    u0 = std::min(u0, c.dot(u));
    u1 = std::max(u1, c.dot(u));
  }
  return (s1 - s0) / std::max(u1 - u0, 1e-6);
}

// fit: the camera's direction kept, moved to frame the whole scene in this
// image (the overview across a wide panel).
render::Image drawView(const Drawing& d, RendererPool& pool, const std::string& camera,
                       const sim::RenderSnapshot& snap, int w, int h, bool overlay, bool fit = false) {
  const auto frame = sim::renderFrame(d.base, d.scene, snap, overlay);
  const double aspect = static_cast<double>(w) / h;
  render::Camera cam = viewCamera(d, camera, frame, aspect);
  if (fit && cam.lens == render::Lens::Rectilinear) {
    // A long view from afar: a narrow field flattens the perspective, so the
    // far end of a course is drawn near the size of the near end.
    cam.fov_y_rad = std::min(cam.fov_y_rad, 0.4);
    cam = render::fitToBounds(cam, render::sceneBounds(frame), aspect);
  }
  return pool.get(w, h).render(frame, cam);
}

// What a replay must reach: the last fixed step, the passes of these
// obstacles plus their offsets, or the end of the run.
struct ReplayNeeds {
  std::vector<std::int64_t> steps;
  std::map<std::string, std::vector<std::int64_t>> after_pass;  // obstacle -> steps after its pass
  bool end = false;
};

// Replays the scene once, keeping the snapshots the views need, and stops
// as soon as it has them all.
// A SIGINT or SIGTERM ends it early with what it has, `interrupted` set.
std::optional<sim::RenderRecord> replay(const scenes::Scene& scene, sim::Scenario& scenario, ReplayNeeds needs,
                                        bool quiet, bool& interrupted) {
  const std::int64_t last_step = needs.steps.empty() ? 0 : *std::max_element(needs.steps.begin(), needs.steps.end());
  std::map<std::string, std::int64_t> longest_after;
  for (const auto& [name, offsets] : needs.after_pass) {
    longest_after[name] = offsets.empty() ? 0 : *std::max_element(offsets.begin(), offsets.end());
  }
  const auto haveAll = [&](const sim::RenderRecord& r) {
    if (needs.end || scenario.twin().steps() < last_step) return false;
    for (const auto& [name, after] : longest_after) {
      const auto* pass = r.passed(name);
      if (pass == nullptr || scenario.twin().steps() < pass->step + after) return false;
    }
    return true;
  };
  sim::RenderRecorder recorder(scene, 0.0, std::move(needs.steps), std::move(needs.after_pass));
  const bool progress = !quiet && isatty(STDERR_FILENO) != 0;
  auto last = std::chrono::steady_clock::now();
  recorder.observe(scenario);
  const InterruptFlag interrupt;
  interrupted = false;
  while (scenario.status() == sim::RunStatus::Running) {
    if (interrupt.raised()) {
      interrupted = true;
      break;
    }
    if (scenario.step() == sim::RunStatus::Diverged) {
      fmt::print(stderr, "vinesim: error: the simulation diverged at t = {:.3f} s: {}\n", scenario.twin().time(),
                 scenario.divergence());
      return std::nullopt;
    }
    recorder.observe(scenario);
    if (haveAll(recorder.record())) break;
    if (progress && std::chrono::steady_clock::now() - last > std::chrono::milliseconds(250)) {
      last = std::chrono::steady_clock::now();
      fmt::print(stderr, "\rreplaying {}: {:6.1f} / {:.0f} s", scene.name, scenario.twin().time(), scenario.duration());
    }
  }
  if (progress) fmt::print(stderr, "\n");
  recorder.finish(scenario);
  return recorder.take();
}

// Rows as full as they can be: 1-3 cells in one row, 4 as 2 x 2, 5-6 in
// rows of 3, more in rows of 4.
int automaticColumns(std::size_t cells) {
  if (cells <= 3) return static_cast<int>(std::max<std::size_t>(cells, 1));
  if (cells == 4) return 2;
  return cells <= 6 ? 3 : 4;
}

int failUsage(const UsageError& e) {
  fmt::print(stderr, "{}:1:1: error: {}\n", e.where, e.message);
  return kExitBadInput;
}

}  // namespace

int renderScene(const RenderCommandOptions& o) {
  const auto size = parseSize(o.size);
  if (!size) return failUsage({"--size", "expected WxH in pixels, e.g. 1280x720, got '" + o.size + "'"});
  render::Backend backend;
  try {
    render::checkImageSize(size->w, size->h);
    backend = render::parseBackend(o.backend);
  } catch (const std::invalid_argument& e) {
    return failUsage({"--size", e.what()});
  }
  if (!checkDurationOption(o.duration_s)) return kExitBadInput;
  if (!(o.fps >= 0.0 && o.fps <= 240.0)) return failUsage({"--fps", "frame rate must be in (0, 240]"});
  if (!o.video.empty() && o.fps <= 0.0) return failUsage({"--video", "a video needs a frame rate: add --fps F"});
  if (o.every_s < 0.0) return failUsage({"--every", "the interval must be > 0 s"});
  if (o.columns < 0 || o.columns > 16) return failUsage({"--columns", "must be in 1..16 (0: automatic)"});
  if (static_cast<int>(o.panel) + static_cast<int>(o.timelapse) + static_cast<int>(o.fps > 0.0) > 1) {
    return failUsage({"--panel", "choose one of --panel, --timelapse and --fps"});
  }
  std::vector<When> at;
  for (const auto& text : o.at) {
    const auto w = parseWhen(text);
    if (!w) return failUsage({"--at", "expected a time >= 0 [s], 'end' or 'obstacle:NAME[+S]', got '" + text + "'"});
    at.push_back(*w);
  }
  std::optional<render::Cutaway> cutaway;
  if (!o.cutaway.empty()) {
    cutaway = parseCutaway(o.cutaway);
    if (!cutaway) {
      return failUsage({"--cutaway", "expected none, roof[:HEIGHT_M], translucent[:OPACITY] or "
                                     "section[:PX,PY,PZ,NX,NY,NZ], got '" + o.cutaway + "'"});
    }
  }
  std::optional<render::Lens> lens;
  if (o.lens == "rectilinear") lens = render::Lens::Rectilinear;
  if (o.lens == "fisheye") lens = render::Lens::Fisheye;
  if (!o.lens.empty() && !lens) return failUsage({"--lens", "expected rectilinear or fisheye, got '" + o.lens + "'"});

  const auto loaded = loadSceneForCli(o.scene, o.sets, "", o.teleop);
  if (!loaded) return kExitBadInput;
  const scenes::Scene& scene = *loaded;
  const double h = scene.physics_step_s;

  // The views: --camera NAME[@WHEN], each at its own time or at every --at.
  std::vector<View> views;
  const bool automatic = o.panel && o.cameras.empty();
  if (automatic) views = automaticPanel(scene);
  std::vector<When> times = at;
  const double span = o.duration_s.value_or(scene.duration_s);
  if (o.every_s > 0.0) {
    for (double t = 0.0; t <= span + 1e-9; t += o.every_s) times.push_back({When::Kind::Time, t, "", 0.0});
  }
  if (times.empty()) times.push_back({});
  for (const auto& c : o.cameras.empty() && !automatic ? std::vector<std::string>{"overview"} : o.cameras) {
    const auto atsign = c.find('@');
    if (atsign != std::string::npos) {
      const auto w = parseWhen(c.substr(atsign + 1));
      if (!w) return failUsage({"--camera", "expected NAME@WHEN with WHEN a time, 'end' or 'obstacle:NAME', got '" + c + "'"});
      views.push_back({c.substr(0, atsign), *w});
    } else if (o.panel) {
      views.push_back({c, times.front()});
    } else {
      for (const auto& w : times) views.push_back({c, w});
    }
  }
  if ((o.timelapse || o.fps > 0.0) && o.cameras.size() > 1) {
    return failUsage({"--camera", "a time-lapse or a frame sequence has one camera"});
  }
  if (o.timelapse && times.size() < 2) {
    return failUsage({"--timelapse", "needs at least two times (--at ... --at ..., or --every S)"});
  }
  if (o.fps > 0.0) {
    const auto n = static_cast<std::int64_t>(std::floor(span * o.fps + 1e-9)) + 1;
    const std::string cam = views.front().camera;
    views.clear();
    for (std::int64_t k = 0; k < n; ++k) views.push_back({cam, {When::Kind::Time, static_cast<double>(k) / o.fps, "", 0.0}});
  }
  if (o.timelapse) {
    const std::string cam = views.front().camera;
    views.clear();
    for (const auto& w : times) views.push_back({cam, w});
  }

  // Obstacle names are checked before any simulation.
  for (const auto& v : views) {
    if (v.when.kind != When::Kind::Obstacle) continue;
    const bool known = std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                                   [&](const auto& ob) { return ob.name == v.when.obstacle; });
    if (!known) {
      std::string names;
      for (const auto& ob : scene.obstacles) names += (names.empty() ? "" : ", ") + ob.name;
      return failUsage({"--at", "unknown obstacle '" + v.when.obstacle + "' (known: " + names + ")"});
    }
  }
  const std::filesystem::path out(o.out);
  const bool one_image = o.panel || o.timelapse || views.size() == 1;
  const bool single_file = out.extension() == ".png";
  if ((o.panel || o.timelapse) && !single_file) {
    return failUsage({"--out", "a panel or a time-lapse is one image: give a .png file"});
  }
  if (single_file && !one_image) {
    return failUsage({"--out", fmt::format("{} frames need a directory, not a .png file", views.size())});
  }
  try {
    if (!single_file) std::filesystem::create_directories(out);
    render::checkWritablePath(single_file ? out : out / "frame.png");
  } catch (const std::exception& e) {
    return failUsage({o.out, std::string("cannot write here: ") + e.what()});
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

  Drawing d{scene, sim::renderSceneBase(scene), sim::cameraSpecs(scene), cutaway, lens};
  std::optional<sim::RenderRecord> record;
  bool interrupted = false;
  if (!o.run_dir.empty()) {
    try {
      record = sim::readRenderRecord(std::filesystem::path(o.run_dir) / kStatesFile);
    } catch (const sim::RenderRecordError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return kExitBadInput;
    }
    if (record->scene_name != scene.name || record->dynamic_bodies != d.base.dynamic_primitive.size() ||
        record->obstacle_names.size() != scene.obstacles.size() || record->snapshots.empty()) {
      return failUsage({o.run_dir, "these render states are of scene '" + record->scene_name + "', not of " + o.scene +
                                   " as loaded (same file and --set overrides?)"});
    }
    if (o.fps > record->rate_hz && !o.quiet) {
      fmt::print(stderr, "vinesim: note: the run kept {} states per second; frames at {} fps repeat some\n",
                 record->rate_hz, o.fps);
    }
  } else {
    // The replay lasts to the last requested frame.
    double duration = o.duration_s.value_or(scene.duration_s);
    const bool only_times =
        std::all_of(views.begin(), views.end(), [](const View& v) { return v.when.kind == When::Kind::Time; });
    if (!o.duration_s && only_times && o.every_s <= 0.0 && o.fps <= 0.0) {
      duration = 0.0;
      for (const auto& v : views) duration = std::max(duration, v.when.t_s);
    }
    ReplayNeeds needs;
    needs.end = automatic;
    for (const auto& v : views) {
      if (v.when.kind == When::Kind::Time) needs.steps.push_back(std::llround(std::min(v.when.t_s, duration) / h));
      if (v.when.kind == When::Kind::End) needs.end = true;
      if (v.when.kind == When::Kind::Obstacle) needs.after_pass[v.when.obstacle].push_back(std::llround(v.when.offset_s / h));
    }
    sim::ScenarioSettings settings;
    settings.duration_s = duration + h;  // the last frame's step is inside the run
    const auto scenario = makeScenarioForCli(scene, settings, o.scene);
    if (!scenario) return kExitBadInput;
    // Unknown cameras fail before the replay, not after it.
    try {
      const auto frame = sim::renderFrame(d.base, scene, *scenario, false);
      for (const auto& v : views) static_cast<void>(viewCamera(d, v.camera, frame, static_cast<double>(size->w) / size->h));
    } catch (const std::invalid_argument& e) {
      return failUsage({"--camera", e.what()});
    }
    record = replay(scene, *scenario, std::move(needs), o.quiet, interrupted);
    if (!record) return kExitFailed;
  }
  if (interrupted) {
    // Only the views the replay reached are drawn.
    const std::int64_t reached = record->snapshots.empty() ? 0 : record->snapshots.back().step;
    std::vector<View> reachable;
    for (const auto& v : views) {
      const bool later = v.when.kind == When::Kind::Time ? std::llround(v.when.t_s / h) > reached
                                                          : v.when.kind == When::Kind::Obstacle
                                                                ? record->passed(v.when.obstacle) == nullptr
                                                                : false;
      if (!later) reachable.push_back(v);
    }
    views = std::move(reachable);
  }

  const std::size_t views_planned = views.size();
  std::vector<Resolved> resolved;
  std::vector<View> kept;
  for (const auto& v : views) {
    std::string error;
    auto r = resolve(v.when, *record, automatic, error);
    if (!r) return failUsage({"--at", error});
    // Times past an early end all give the last state: draw it once (a
    // frame sequence keeps its rate).
    bool repeat = false;
    for (std::size_t j = 0; j < kept.size(); ++j) repeat = repeat || (kept[j].camera == v.camera && resolved[j].snap == r->snap);
    if (repeat && o.fps <= 0.0 && !o.panel) continue;
    kept.push_back(v);
    resolved.push_back(*r);
  }
  views = std::move(kept);

  RendererPool pool(backend);
  try {
    if (o.panel) {
      // An overview of a long course spans the top row, at the course's
      // aspect (2:1 to 4:1); a compact scene's overview is one cell.
      double aspect = 1.0;
      if (views.front().camera == "overview" && views.size() > 1) {
        const auto frame = sim::renderFrame(d.base, scene, *resolved.front().snap, false);
        aspect = projectedAspect(viewCamera(d, "overview", frame, 16.0 / 9.0), frame);
      }
      const bool wide_first = aspect >= 2.0;
      const std::size_t grid = views.size() - (wide_first ? 1 : 0);
      const int columns = o.columns > 0 ? o.columns : automaticColumns(grid);
      const auto layout = render::panelLayout(views.size(), size->w, size->h, columns, wide_first, std::min(aspect, 4.0));
      std::vector<render::Image> images;
      std::vector<std::string> labels;
      for (std::size_t i = 0; i < views.size(); ++i) {
        const auto& cell = layout.cells[i];
        const bool fit = wide_first && i == 0;
        images.push_back(drawView(d, pool, views[i].camera, *resolved[i].snap, cell.w, cell.h, o.overlay, fit));
        labels.push_back(render::panelLetter(i) + " " + views[i].camera + ", " + resolved[i].when);
      }
      render::writePng(out, render::composePanels(layout, images, labels), render::kPngLevelFigure);
    } else if (o.timelapse) {
      std::vector<const sim::RenderSnapshot*> snaps;
      for (const auto& r : resolved) snaps.push_back(r.snap);
      std::sort(snaps.begin(), snaps.end(), [](const auto* a, const auto* b) { return a->step < b->step; });
      snaps.erase(std::unique(snaps.begin(), snaps.end()), snaps.end());
      const auto frame = sim::timeLapseFrame(d.base, scene, snaps, o.overlay);
      const double aspect = static_cast<double>(size->w) / size->h;
      render::Image image = pool.get(size->w, size->h).render(frame, viewCamera(d, views.front().camera, frame, aspect));
      if (!o.overlay) {
        std::string label = views.front().camera + ", bodies at t =";
        for (const auto* s : snaps) label += fmt::format(" {:.1f}", s->time_s);
        render::drawLabel(image, label + " s");
      }
      render::writePng(out, image, render::kPngLevelFigure);
    } else {
      // Frame sequences are encoded on a second thread at the fast level;
      // single figures at the smaller-file level.
      std::optional<render::AsyncPngWriter> writer;
      if (views.size() > 1) writer.emplace(render::kPngLevelFrames, 4);
      std::unique_ptr<render::VideoPipe> video;
      if (ffmpeg) video = std::make_unique<render::VideoPipe>(*ffmpeg, o.video, size->w, size->h, o.fps);
      // Frames on disk, for render.json: file name and simulated time.
      nlohmann::ordered_json frames = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < views.size(); ++i) {
        render::Image image = drawView(d, pool, views[i].camera, *resolved[i].snap, size->w, size->h, o.overlay);
        if (video) video->write(image);
        std::filesystem::path file = out;
        if (!single_file) {
          file = out / (o.fps > 0.0 ? fmt::format("frame_{:05d}.png", i)
                                    : fmt::format("{}_t{:07.2f}.png", views[i].camera, resolved[i].snap->time_s));
        }
        if (writer) {
          writer->submit(file, std::move(image));
        } else {
          render::writePng(file, image, render::kPngLevelFigure);
        }
        frames.push_back({{"file", file.filename().string()}, {"t_s", resolved[i].snap->time_s}});
      }
      if (writer) writer->finish();
      if (video) video->finish();
      if (!single_file) {
        const nlohmann::ordered_json j{{"scene", scene.name},
                                       {"size_px", {size->w, size->h}},
                                       {"frames_planned", views_planned},
                                       {"frames_written", frames.size()},
                                       {"sim_time_s", record->snapshots.empty() ? 0.0 : record->snapshots.back().time_s},
                                       {"incomplete", interrupted},
                                       {"frames", frames}};
        sim::writeFileAtomically((out / "render.json").string(), j.dump(2) + "\n");
      }
    }
    if (interrupted) {
      fmt::print(stderr, "{}: interrupted at t = {:.3f} s: {} view(s) drawn\n", scene.name,
                 record->snapshots.empty() ? 0.0 : record->snapshots.back().time_s, views.size());
    }
    if (!o.quiet) {
      const char* what = o.panel ? "panel figure" : (o.timelapse ? "time-lapse" : "frame(s)");
      fmt::print("{}: {} view(s) as {} at {}x{}{} -> {} ({})\n", scene.name, views.size(), what, size->w, size->h,
                 o.run_dir.empty() ? "" : ", from the run's states", o.out, pool.description());
    }
  } catch (const std::invalid_argument& e) {
    return failUsage({o.scene, e.what()});
  } catch (const std::exception& e) {
    fmt::print(stderr, "vinesim: error: rendering failed: {}\n", e.what());
    return kExitFailed;
  }
  if (!ffmpeg_missing.empty()) return failUsage({o.video, ffmpeg_missing});
  return kExitOk;
}

int writeRunRenderOutputs(const scenes::Scene& scene, const sim::RenderRecord& record, const std::string& out_dir,
                          bool draw_overview, bool quiet) {
  const std::filesystem::path dir(out_dir);
  const sim::RenderSceneBase base = sim::renderSceneBase(scene);
  try {
    sim::writeRenderRecord(dir / kStatesFile, record);
    std::ofstream footprint(dir / "footprint.csv");
    if (!footprint) throw sim::RenderRecordError((dir / "footprint.csv").string() + ":1:1: error: cannot write here");
    render::writeOutlinesCsv(footprint, render::planOutlines(base.scene), scene.name);
  } catch (const sim::RenderRecordError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
  if (!draw_overview || record.snapshots.empty()) return kExitOk;
  try {
    Drawing d{scene, base, sim::cameraSpecs(scene), std::nullopt, std::nullopt};
    RendererPool pool(render::Backend::OSMesa);
    const render::Image image = drawView(d, pool, "overview", record.snapshots.back(), 1280, 720, true);
    render::writePng(dir / "overview.png", image, render::kPngLevelFigure);
  } catch (const std::exception& e) {
    fmt::print(stderr, "vinesim: error: rendering the overview failed: {}\n", e.what());
    return kExitFailed;
  }
  if (!quiet) {
    fmt::print("render outputs: {0}/{1} ({2} states), {0}/footprint.csv, {0}/overview.png\n", out_dir, kStatesFile,
               record.snapshots.size());
  }
  return kExitOk;
}

}  // namespace vine::cli
