#include "sim/run/render_record.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

namespace vine::sim {

namespace {

constexpr const char* kFormat = "vinesim-render-states";
constexpr int kVersion = 1;

// Little-endian fields, whatever the host's byte order.
class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(double v) { u32(std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void pose(const render::RenderPose& p) {
    for (int i = 0; i < 3; ++i) f32(p.position_m[i]);
    f32(p.orientation.w());
    f32(p.orientation.x());
    f32(p.orientation.y());
    f32(p.orientation.z());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(std::istream& in, const std::filesystem::path& file) : in_(in), file_(file) {}
  bool atEnd() { return in_.peek() == std::char_traits<char>::eof(); }
  std::uint8_t u8() {
    char c = 0;
    if (!in_.get(c)) throw RenderRecordError(file_.string() + ":1:1: error: truncated render states (the run was cut short?)");
    return static_cast<std::uint8_t>(c);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  render::RenderPose pose() {
    render::RenderPose p;
    for (int i = 0; i < 3; ++i) p.position_m[i] = f32();
    const double w = f32(), x = f32(), y = f32(), z = f32();
    p.orientation = Eigen::Quaterniond(w, x, y, z);
    return p;
  }
  // A count, bounded so that a corrupt file fails instead of allocating.
  std::size_t count(const char* what) {
    const std::uint32_t n = u32();
    if (n > 10'000'000) throw RenderRecordError(file_.string() + ":1:1: error: corrupt render states (" + what + " count " + std::to_string(n) + ")");
    return n;
  }

 private:
  std::istream& in_;
  const std::filesystem::path& file_;
};

}  // namespace

const RenderSnapshot* RenderRecord::nearest(double t_s) const {
  const RenderSnapshot* best = nullptr;
  for (const auto& s : snapshots) {
    if (best == nullptr || std::abs(s.time_s - t_s) < std::abs(best->time_s - t_s)) best = &s;
  }
  return best;
}

const RenderSnapshot* RenderRecord::passed(const std::string& obstacle) const {
  for (const auto& s : snapshots) {
    for (const auto& o : s.obstacles) {
      if (o.name == obstacle && o.passed) return &s;
    }
  }
  return nullptr;
}

RenderRecorder::RenderRecorder(const scenes::Scene& scene, double rate_hz, std::vector<std::int64_t> extra_steps,
                               std::map<std::string, std::vector<std::int64_t>> after_pass)
    : scene_(scene), extra_(std::move(extra_steps)), after_pass_(std::move(after_pass)) {
  if (!(rate_hz >= 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("render states: rate must be >= 0");
  record_.scene_name = scene.name;
  for (const auto& o : scene.obstacles) {
    record_.obstacle_names.push_back(o.name);
    for (const auto& b : o.bodies) record_.dynamic_bodies += b.isDynamic() ? 1 : 0;
  }
  record_.rate_hz = rate_hz;
  if (rate_hz > 0.0) every_ = std::max<std::int64_t>(1, std::llround(1.0 / (rate_hz * scene.physics_step_s)));
  std::sort(extra_.begin(), extra_.end());
  was_passed_.assign(scene.obstacles.size(), false);
}

void RenderRecorder::keep(const Scenario& scenario) {
  if (!record_.snapshots.empty() && record_.snapshots.back().step == scenario.twin().steps()) return;
  record_.snapshots.push_back(captureSnapshot(scene_, scenario));
}

void RenderRecorder::observe(const Scenario& scenario) {
  const std::int64_t step = scenario.twin().steps();
  bool due = (every_ > 0 && step % every_ == 0) || std::binary_search(extra_.begin(), extra_.end(), step) ||
             std::binary_search(due_after_pass_.begin(), due_after_pass_.end(), step);
  const auto outcomes = scenario.outcomes();
  for (std::size_t i = 0; i < outcomes.size() && i < was_passed_.size(); ++i) {
    if (!outcomes[i].passed || was_passed_[i]) continue;
    was_passed_[i] = true;
    due = true;
    if (const auto it = after_pass_.find(outcomes[i].name); it != after_pass_.end()) {
      for (const auto k : it->second) due_after_pass_.push_back(step + k);
      std::sort(due_after_pass_.begin(), due_after_pass_.end());
    }
  }
  if (due) keep(scenario);
}

void RenderRecorder::finish(const Scenario& scenario) { keep(scenario); }

void writeRenderRecord(const std::filesystem::path& file, const RenderRecord& record) {
  nlohmann::ordered_json header;
  header["format"] = kFormat;
  header["version"] = kVersion;
  header["scene"] = record.scene_name;
  header["dynamic_bodies"] = record.dynamic_bodies;
  header["obstacles"] = record.obstacle_names;
  header["rate_hz"] = record.rate_hz;
  header["snapshots"] = record.snapshots.size();
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw RenderRecordError(file.string() + ":1:1: error: cannot write the render states here");
    out << header.dump() << '\n';
    for (const auto& s : record.snapshots) {
      Writer w;
      w.f64(s.time_s);
      w.u64(static_cast<std::uint64_t>(s.step));
      w.f64(s.grown_length_m);
      w.f64(s.body_pressure_pa);
      for (const double p : s.actuator_pressure_pa) w.f64(p);
      w.u32(static_cast<std::uint32_t>(s.frames.size()));
      for (const auto& f : s.frames) w.pose(f);
      w.u32(static_cast<std::uint32_t>(s.dynamic_poses.size()));
      for (const auto& p : s.dynamic_poses) w.pose(p);
      w.u32(static_cast<std::uint32_t>(s.obstacles.size()));
      for (const auto& o : s.obstacles) {
        w.u8(o.passed ? 1 : 0);
        w.u8(o.whole_body_passed ? 1 : 0);
        w.i32(o.knocked_over);
        w.i32(o.displaced);
        w.f64(o.time_s.value_or(std::numeric_limits<double>::quiet_NaN()));
      }
      out.write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
    }
    if (!out.flush()) throw RenderRecordError(file.string() + ":1:1: error: writing the render states failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw RenderRecordError(file.string() + ":1:1: error: cannot write the render states here: " + ec.message());
}

RenderRecord readRenderRecord(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw RenderRecordError(file.string() + ":1:1: error: no render states here (run the scene with `vinesim run --render`)");
  }
  std::string line;
  std::getline(in, line);
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    header = nullptr;
  }
  if (!header.is_object() || header.value("format", "") != kFormat) {
    throw RenderRecordError(file.string() + ":1:1: error: not a vinesim render-states file");
  }
  if (header.value("version", 0) != kVersion) {
    throw RenderRecordError(file.string() + ":1:1: error: render-states version " +
                            std::to_string(header.value("version", 0)) + ", this vinesim reads version " +
                            std::to_string(kVersion));
  }
  RenderRecord r;
  try {
    r.scene_name = header.at("scene").get<std::string>();
    r.dynamic_bodies = header.at("dynamic_bodies").get<std::size_t>();
    r.obstacle_names = header.at("obstacles").get<std::vector<std::string>>();
    r.rate_hz = header.at("rate_hz").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw RenderRecordError(file.string() + ":1:1: error: render-states header: " + e.what());
  }
  Reader rd(in, file);
  while (!rd.atEnd()) {
    RenderSnapshot& s = r.snapshots.emplace_back();
    s.time_s = rd.f64();
    s.step = static_cast<std::int64_t>(rd.u64());
    s.grown_length_m = rd.f64();
    s.body_pressure_pa = rd.f64();
    for (double& p : s.actuator_pressure_pa) p = rd.f64();
    s.frames.resize(rd.count("frame"));
    for (auto& f : s.frames) f = rd.pose();
    s.dynamic_poses.resize(rd.count("dynamic body"));
    for (auto& p : s.dynamic_poses) p = rd.pose();
    const std::size_t n = rd.count("obstacle");
    if (n != r.obstacle_names.size()) throw RenderRecordError(file.string() + ":1:1: error: corrupt render states (obstacle count)");
    for (std::size_t i = 0; i < n; ++i) {
      scenes::ObstacleOutcome& o = s.obstacles.emplace_back();
      o.name = r.obstacle_names[i];
      o.passed = rd.u8() != 0;
      o.whole_body_passed = rd.u8() != 0;
      o.knocked_over = rd.i32();
      o.displaced = rd.i32();
      const double t = rd.f64();
      if (!std::isnan(t)) o.time_s = t;
    }
  }
  return r;
}

}  // namespace vine::sim
