#include "sim/run/batch_run.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "scenes/scene_loader.h"
#include "sim/run/scenario.h"
#include "sim/run/summary.h"

namespace vine::sim {

const std::vector<std::string>& addedMetricKeys() {
  static const std::vector<std::string> keys{"obstacles_passed",           "completion_time_s",
                                             "growth_overshoot_max_mps",   "growth_speed_rms_error_mps",
                                             "growth_commanded_s",         "tip_path_deviation_m"};
  return keys;
}

BatchRunResult runToEnd(const scenes::RunSpec& spec, const TipPath* reference, const std::string& vinesim_version,
                        const std::function<bool()>& stop) {
  BatchRunResult r;
  auto loaded = scenes::loadScene(spec.scene, spec.overrides, scenes::SceneLoadOptions{spec.robot, spec.teleop});
  if (!loaded.ok()) {
    r.exit_code = 2;
    r.diagnostics = std::move(loaded.diagnostics);
    return r;
  }
  const scenes::Scene& scene = *loaded.value;
  std::unique_ptr<Scenario> scenario;
  try {
    scenario = std::make_unique<Scenario>(scene, ScenarioSettings{});
  } catch (const std::invalid_argument& e) {
    r.exit_code = 2;
    r.diagnostics.push_back(scenes::Diagnostic{spec.scene, 1, 1, e.what()});
    return r;
  }
  MetricsRecorder recorder(*scenario);
  RunTiming timing;
  const auto start = std::chrono::steady_clock::now();
  try {
    while (scenario->step() == RunStatus::Running) {
      recorder.observe(*scenario);
      if (stop && stop()) {
        r.interrupted = true;
        break;
      }
    }
    if (!r.interrupted) recorder.observe(*scenario);  // the last step, which ended the run
  } catch (const std::exception& e) {
    // Outside the step (the scenario turns a failed step into a divergence):
    // an internal error; keep what was made.
    r.exit_code = 3;
    r.error = fmt::format("internal error at t = {:.3f} s: {}", scenario->twin().time(), e.what());
  }
  timing.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing.incomplete = r.exit_code != 0 || r.interrupted;
  try {
    r.metrics = recorder.finish(*scenario, reference);
    r.summary = nlohmann::json::parse(summaryJson(scene, *scenario, timing, vinesim_version));
  } catch (const std::exception& e) {
    r.exit_code = 3;
    r.error = std::string("internal error: ") + e.what();
    return r;
  }
  if (r.exit_code == 0 && scenario->status() == RunStatus::Diverged) {
    r.exit_code = 3;
    r.error = fmt::format("the simulation diverged at t = {:.3f} s: {}", scenario->twin().time(),
                          scenario->divergence());
  }
  const RunMetrics& m = r.metrics;
  nlohmann::json& j = r.summary;
  j["obstacles_passed"] = m.obstacles_passed;
  j["completion_time_s"] = m.completion_time_s ? nlohmann::json(*m.completion_time_s) : nlohmann::json(nullptr);
  j["growth_overshoot_max_mps"] = m.growth_overshoot_max_mps;
  j["growth_speed_rms_error_mps"] = m.growth_speed_rms_error_mps;
  j["growth_commanded_s"] = m.growth_commanded_s;
  j["tip_path_deviation_m"] =
      m.tip_path_deviation_m ? nlohmann::json(*m.tip_path_deviation_m) : nlohmann::json(nullptr);
  r.tip_path = recorder.tipPath();
  return r;
}

std::string safeRunName(const std::string& name) {
  std::string out;
  out.reserve(name.size() + 1);
  std::size_t segment = 0;  // where the current part starts in out
  auto closePart = [&] {
    const std::size_t len = out.size() - segment;
    const bool dots = (len == 1 && out[segment] == '.') || (len == 2 && out[segment] == '.' && out[segment + 1] == '.');
    if (len == 0 || dots) {
      out.resize(segment);
      out.push_back('_');
    }
  };
  for (char c : name) {
    if (c == '/') {
      closePart();
      out.push_back('/');
      segment = out.size();
      continue;
    }
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    out.push_back(keep ? c : '_');
  }
  closePart();
  return out;
}

namespace {

// The node a metric path names, or null. Components: object keys, array
// indices, and for "obstacles" the item whose name matches.
const nlohmann::json* findMetric(const nlohmann::json& summary, const std::string& metric) {
  const nlohmann::json* node = &summary;
  std::size_t begin = 0;
  while (begin <= metric.size()) {
    std::size_t end = metric.find('.', begin);
    if (end == std::string::npos) end = metric.size();
    const std::string part = metric.substr(begin, end - begin);
    if (node->is_object()) {
      const auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array()) {
      const nlohmann::json* next = nullptr;
      for (const auto& item : *node) {
        if (item.is_object() && item.contains("name") && item["name"] == part) next = &item;
      }
      if (next == nullptr && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
        const std::size_t i = std::stoul(part);
        if (i < node->size()) next = &(*node)[i];
      }
      if (next == nullptr) return nullptr;
      node = next;
    } else {
      return nullptr;
    }
    begin = end + 1;
  }
  return node;
}

}  // namespace

std::optional<double> metricValue(const nlohmann::json& summary, const std::string& metric) {
  const nlohmann::json* n = findMetric(summary, metric);
  if (n == nullptr) return std::nullopt;
  if (n->is_boolean()) return n->get<bool>() ? 1.0 : 0.0;
  if (n->is_number()) return n->get<double>();
  return std::nullopt;
}

std::string metricText(const nlohmann::json& summary, const std::string& metric) {
  const nlohmann::json* n = findMetric(summary, metric);
  if (n == nullptr || n->is_null()) return "null";
  if (n->is_boolean()) return n->get<bool>() ? "true" : "false";
  if (n->is_number_integer()) return fmt::format("{}", n->get<long long>());
  if (n->is_number()) return fmt::format("{}", n->get<double>());
  if (n->is_string()) return n->get<std::string>();
  return n->dump();
}

// Threads, not processes: a run is a few seconds to minutes of CPU and no
// I/O, so a process per run would buy isolation we do not need at the price
// of serialising every result through files or pipes. Threads are safe here
// because a run shares no mutable state with another: each job loads its own
// Scene (yaml-cpp and assimp keep no global state; the Assimp::Importer is
// local to the mesh loader), and its Scenario owns its own Bullet world,
// CVODE context and controller. What is process-wide was checked
// (`nm -D --defined-only` of the Bullet float64 libraries, a grep of our
// sources for non-const statics): our code has only const function-local
// statics (thread-safe initialisation) and run_command's SIGINT flag, which
// this path does not use; Bullet has global tuning variables that nobody
// writes (gContactBreakingThreshold, gDeactivationTime, callbacks left
// null) and write-only statistics counters (gNumSplitImpulseRecoveries,
// incremented by the split-impulse solver our PhysicsWorld enables). No
// simulated value reads those counters, so concurrent increments can lose
// counts but cannot change a result; it is the one shared write, and it is
// Bullet's own. Results are therefore independent of --jobs, which the
// tests check (identical state hashes for 1 and 2 threads).
void runParallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  auto worker = [&] {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  const unsigned n = std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(count, 1))));
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (unsigned k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace vine::sim
