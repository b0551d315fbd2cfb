#include "sim/run/bench_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "scenes/text_file.h"

namespace vine::sim {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFormat = "vinesim-bench-1";

// Rows of the phase tree under `parent` (kPhaseCount: the top), each phase followed by its children and then
// its remainder.
void phaseRows(std::size_t parent, int depth, const PhaseSeconds& per_step, double step_s,
               std::vector<PhaseRow>& rows) {
  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    const auto phase = static_cast<Phase>(p);
    if (phaseParent(phase) != parent) continue;
    PhaseRow row;
    row.key = phaseKey(phase);
    row.label = phaseLabel(phase);
    row.parent = parent == kPhaseCount ? "" : phaseKey(static_cast<Phase>(parent));
    row.depth = depth;
    row.per_step_s = per_step[p];
    rows.push_back(row);
    double children = 0.0;
    bool has_children = false;
    for (std::size_t c = 0; c < kPhaseCount; ++c) {
      if (phaseParent(static_cast<Phase>(c)) == p) {
        children += per_step[c];
        has_children = true;
      }
    }
    if (!has_children) continue;
    phaseRows(p, depth + 1, per_step, step_s, rows);
    PhaseRow rest;
    rest.key = row.key + "_other";
    rest.label = p == index(Phase::kSolver) ? "other (row setup, warm start, finish)"
                                            : "other (islands, gravity, activation, motion states)";
    rest.parent = row.key;
    rest.depth = depth + 1;
    rest.per_step_s = per_step[p] - children;
    rest.remainder = true;
    rows.push_back(rest);
  }
  for (PhaseRow& r : rows) r.share = step_s > 0.0 ? r.per_step_s / step_s : 0.0;
}

json spreadJson(const Spread& s) { return {{"min", s.min}, {"median", s.median}, {"max", s.max}}; }

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const std::size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

std::string compilerName() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "unknown";
#endif
}

// Line and column (1-based) of a 1-based byte offset in text.
scenes::Diagnostic at(const std::string& file, const std::string& text, std::size_t byte, std::string message) {
  int line = 1;
  int col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {file, line, col, std::move(message)};
}

struct Report {
  std::string path;
  json doc;
};

scenes::LoadResult<Report> readReport(const std::string& path) {
  auto text = scenes::readTextFile(path);
  if (!text.ok()) return scenes::LoadResult<Report>::failure(text.diagnostics);
  Report r;
  r.path = path;
  try {
    r.doc = json::parse(*text.value);
  } catch (const json::parse_error& e) {
    return scenes::LoadResult<Report>::failure(
        {at(path, *text.value, e.byte, "not JSON: " + std::string(e.what()))});
  }
  if (!r.doc.is_object() || r.doc.value("format", std::string()) != kFormat) {
    return scenes::LoadResult<Report>::failure(
        {{path, 1, 1, std::string("not a vinesim bench report (no \"format\": \"") + kFormat + "\")"}});
  }
  return scenes::LoadResult<Report>::success(std::move(r));
}

// The number at a JSON pointer, or NaN when absent or null.
double number(const json& doc, const std::string& pointer) {
  const json::json_pointer ptr(pointer);
  if (!doc.contains(ptr)) return std::numeric_limits<double>::quiet_NaN();
  const json& v = doc.at(ptr);
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string text(const json& doc, const std::string& pointer) {
  const json::json_pointer ptr(pointer);
  return doc.contains(ptr) ? doc.at(ptr).dump() : "(absent)";
}

}  // namespace

Spread spreadOf(std::vector<double> values) {
  Spread s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

BenchSummary summarize(const BenchResult& result) {
  BenchSummary s;
  std::vector<double> rtf, rtf_cpu, sps, active, frozen, base, body_ratio, step_ratio, step_ratio_cpu;
  PhaseSums phase_sums;
  double wall_s = 0.0;
  double sim_end_s = 0.0;
  std::int64_t steps = 0;
  std::int64_t cvode_steps = 0;
  std::int64_t cvode_rhs = 0;
  for (const RepeatResult& r : result.repeats) {
    if (r.wall_time_s > 0.0) {
      rtf.push_back(r.sim_time_s / r.wall_time_s);
      sps.push_back(static_cast<double>(r.steps) / r.wall_time_s);
      active.push_back(r.active_link_steps / r.wall_time_s);
      frozen.push_back(r.frozen_link_steps / r.wall_time_s);
    }
    if (r.cpu_time_s > 0.0) rtf_cpu.push_back(r.sim_time_s / r.cpu_time_s);
    add(phase_sums, r.phases);
    wall_s += r.wall_time_s;
    steps += r.steps;
    cvode_steps += r.cvode_steps;
    cvode_rhs += r.cvode_rhs_evals;
    sim_end_s = std::max(sim_end_s, r.sim_time_s);
    if (r.baseline_links > 0 && r.baseline_wall_time_s > 0.0 && r.steps > 0) {
      const auto n = static_cast<double>(r.steps);
      const double bare = r.baseline_wall_time_s / n;
      base.push_back(bare);
      const PhaseSeconds& m = r.phases.measured_s;
      const double body = m[index(Phase::kBodyPrepare)] + m[index(Phase::kBullet)] + m[index(Phase::kGrowthFreezing)];
      if (body > 0.0) body_ratio.push_back(body / n / bare);
      step_ratio.push_back(r.wall_time_s / n / bare);
      if (r.baseline_cpu_time_s > 0.0) step_ratio_cpu.push_back(r.cpu_time_s / r.baseline_cpu_time_s);
      s.baseline_links = std::max(s.baseline_links, r.baseline_links);
      s.baseline_steps = r.steps;
    }
  }
  s.real_time_factor = spreadOf(rtf);
  s.real_time_factor_cpu = spreadOf(rtf_cpu);
  s.steps_per_s = spreadOf(sps);
  s.active_link_steps_per_s = spreadOf(active);
  s.frozen_link_steps_per_s = spreadOf(frozen);
  s.baseline_step_s = spreadOf(base);
  s.body_over_bare_chain = spreadOf(body_ratio);
  s.step_over_bare_chain = spreadOf(step_ratio);
  s.step_over_bare_chain_cpu = spreadOf(step_ratio_cpu);
  if (steps > 0) {
    const auto n = static_cast<double>(steps);
    s.step_s = wall_s / n;
    const PhaseSeconds phase_s = estimatedPhases(phase_sums);
    PhaseSeconds per_step{};
    for (std::size_t p = 0; p < kPhaseCount; ++p) per_step[p] = phase_s[p] / n;
    phaseRows(kPhaseCount, 0, per_step, s.step_s, s.phases);
    for (std::size_t p = 0; p < kPhaseCount; ++p) {
      if (phaseParent(static_cast<Phase>(p)) == kPhaseCount) s.phases_sum_s += per_step[p];
    }
    s.cvode_steps_per_step = static_cast<double>(cvode_steps) / n;
    s.cvode_rhs_evals_per_step = static_cast<double>(cvode_rhs) / n;
  }
  for (const CostBucket& b : result.buckets) {
    if (b.steps == 0) continue;
    const double sim = static_cast<double>(b.steps) * result.physics_step_s;  // summed over the repeats
    CostRow row;
    row.t_start_s = b.t_start_s;
    row.t_end_s = std::min(b.t_end_s, sim_end_s);
    row.wall_per_sim_s = b.wall_s / sim;
    const PhaseSeconds phase_s = estimatedPhases(b.phases);
    for (std::size_t p = 0; p < kPhaseCount; ++p) row.phase_per_sim_s[p] = phase_s[p] / sim;
    row.max_active_links = b.max_active_links;
    row.max_frozen_links = b.max_frozen_links;
    s.cost.push_back(row);
  }
  if (!result.repeats.empty()) {
    const RepeatResult& last = result.repeats.back();
    s.state_hash = last.state_hash;
    s.status = last.status;
    s.divergence = last.divergence;
    for (const RepeatResult& r : result.repeats) s.state_hash_consistent = s.state_hash_consistent && r.state_hash == last.state_hash;
  }
  return s;
}

MachineInfo probeMachine(const std::string& build_type) {
  MachineInfo m;
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
  m.cpu_model = cpuModel();
  m.build_type = build_type.empty() ? "unknown" : build_type;
  m.compiler = compilerName();
  m.physics = physicsBuildInfo();
  m.scenes = scenes::sceneBuildInfo();
  return m;
}

std::string benchReportJson(const scenes::Scene& scene, const BenchResult& result, const BenchSummary& summary,
                            const MachineInfo& machine, const std::string& vinesim_version) {
  json j;
  j["format"] = kFormat;
  j["vinesim_version"] = vinesim_version;
  j["scene"] = scene.name;
  j["scene_file"] = scene.source_path;
  j["robot"] = scene.robot.name;
  json overrides = json::array();
  for (const auto& o : scene.overrides) overrides.push_back({{"path", o.path}, {"value", o.value}});
  j["overrides"] = overrides;
  j["physics_step_s"] = result.physics_step_s;
  j["duration_s"] = result.duration_s;
  j["repeats"] = result.repeats.size();
  j["status"] = runStatusName(summary.status == RunStatus::Running ? RunStatus::Completed : summary.status);
  if (!summary.divergence.empty()) j["divergence"] = summary.divergence;
  j["state_hash"] = fmt::format("{:016x}", summary.state_hash);
  j["state_hash_consistent"] = summary.state_hash_consistent;
  j["machine"] = {{"cores", machine.cores},
                  {"cpu_model", machine.cpu_model},
                  {"build_type", machine.build_type},
                  {"compiler", machine.compiler},
                  {"bullet", machine.physics.bullet_version},
                  {"bullet_double_precision", machine.physics.bullet_double_precision},
                  {"sundials", machine.physics.sundials_version},
                  {"eigen", machine.physics.eigen_version},
                  {"assimp", machine.scenes.assimp_version},
                  {"yaml_cpp", machine.scenes.yaml_cpp_version}};
  json runs = json::array();
  for (const RepeatResult& r : result.repeats) {
    json run;
    run["status"] = runStatusName(r.status == RunStatus::Running ? RunStatus::Completed : r.status);
    run["sim_time_s"] = r.sim_time_s;
    run["wall_time_s"] = r.wall_time_s;
    run["cpu_time_s"] = r.cpu_time_s;
    run["steps"] = r.steps;
    const double wall = r.wall_time_s > 0.0 ? r.wall_time_s : std::numeric_limits<double>::infinity();
    run["real_time_factor"] = r.sim_time_s / wall;
    run["steps_per_s"] = static_cast<double>(r.steps) / wall;
    run["active_link_steps_per_s"] = r.active_link_steps / wall;
    run["frozen_link_steps_per_s"] = r.frozen_link_steps / wall;
    run["max_active_links"] = r.max_active_links;
    run["cvode_steps"] = r.cvode_steps;
    run["cvode_rhs_evals"] = r.cvode_rhs_evals;
    run["baseline_wall_time_s"] = r.baseline_links > 0 ? json(r.baseline_wall_time_s) : json(nullptr);
    run["baseline_cpu_time_s"] = r.baseline_links > 0 ? json(r.baseline_cpu_time_s) : json(nullptr);
    run["state_hash"] = fmt::format("{:016x}", r.state_hash);
    runs.push_back(run);
  }
  j["runs"] = runs;
  j["rates"] = {{"real_time_factor", spreadJson(summary.real_time_factor)},
                {"real_time_factor_cpu", spreadJson(summary.real_time_factor_cpu)},
                {"steps_per_s", spreadJson(summary.steps_per_s)},
                {"active_link_steps_per_s", spreadJson(summary.active_link_steps_per_s)},
                {"frozen_link_steps_per_s", spreadJson(summary.frozen_link_steps_per_s)}};
  j["step"] = {{"measured_s", summary.step_s},
               {"phases_sum_s", summary.phases_sum_s},
               {"cvode_steps", summary.cvode_steps_per_step},
               {"cvode_rhs_evals", summary.cvode_rhs_evals_per_step}};
  json phases = json::array();
  for (const PhaseRow& p : summary.phases) {
    phases.push_back({{"key", p.key},
                      {"label", p.label},
                      {"parent", p.parent.empty() ? json(nullptr) : json(p.parent)},
                      {"per_step_s", p.per_step_s},
                      {"share", p.share},
                      {"remainder", p.remainder}});
  }
  j["phases"] = phases;
  if (summary.baseline_links > 0) {
    j["baseline"] = {{"links", summary.baseline_links},
                     {"steps", summary.baseline_steps},
                     {"per_step_s", spreadJson(summary.baseline_step_s)},
                     {"body_over_bare_chain", spreadJson(summary.body_over_bare_chain)},
                     {"step_over_bare_chain", spreadJson(summary.step_over_bare_chain)},
                     {"step_over_bare_chain_cpu", spreadJson(summary.step_over_bare_chain_cpu)}};
  } else {
    j["baseline"] = nullptr;
  }
  json buckets = json::array();
  for (const CostRow& c : summary.cost) {
    json phase_costs = json::object();
    for (std::size_t p = 0; p < kPhaseCount; ++p) phase_costs[phaseKey(static_cast<Phase>(p))] = c.phase_per_sim_s[p];
    buckets.push_back({{"t_start_s", c.t_start_s},
                       {"t_end_s", c.t_end_s},
                       {"wall_s_per_sim_s", c.wall_per_sim_s},
                       {"max_active_links", c.max_active_links},
                       {"max_frozen_links", c.max_frozen_links},
                       {"phases", phase_costs}});
  }
  j["over_time"] = {{"bucket_s", result.bucket_s}, {"buckets", buckets}};
  return j.dump(2) + "\n";
}

scenes::LoadResult<BenchComparison> compareBenchReports(const std::string& a_path, const std::string& b_path) {
  auto a = readReport(a_path);
  auto b = readReport(b_path);
  std::vector<scenes::Diagnostic> diags = a.diagnostics;
  diags.insert(diags.end(), b.diagnostics.begin(), b.diagnostics.end());
  if (!diags.empty()) return scenes::LoadResult<BenchComparison>::failure(diags);
  const json& da = a.value->doc;
  const json& db = b.value->doc;

  BenchComparison c;
  const auto add_values = [&](const std::string& metric, double va, double vb, bool rate) {
    if (std::isnan(va) || std::isnan(vb)) return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CompareRow row;
    row.metric = metric;
    row.a = va;
    row.b = vb;
    row.ratio = va != 0.0 ? vb / va : nan;
    row.speedup = rate ? row.ratio : (vb != 0.0 ? va / vb : nan);
    c.rows.push_back(row);
  };
  const auto add = [&](const std::string& metric, const std::string& pointer, bool rate) {
    add_values(metric, number(da, pointer), number(db, pointer), rate);
  };
  add("real-time factor (median)", "/rates/real_time_factor/median", true);
  add("real-time factor on CPU time (median)", "/rates/real_time_factor_cpu/median", true);
  add("steps/s (median)", "/rates/steps_per_s/median", true);
  add("active link-steps/s (median)", "/rates/active_link_steps_per_s/median", true);
  add("step [s]", "/step/measured_s", false);
  // Phases by key (a report may lack some, e.g. one made without profiling).
  const json empty = json::array();
  const json& phases_a = da.contains("phases") && da["phases"].is_array() ? da["phases"] : empty;
  const json& phases_b = db.contains("phases") && db["phases"].is_array() ? db["phases"] : empty;
  std::map<std::string, std::string> parent_of;
  for (const json& pa : phases_a) {
    const json parent = pa.value("parent", json());
    parent_of[pa.value("key", std::string())] = parent.is_string() ? parent.get<std::string>() : "";
  }
  for (const json& pa : phases_a) {
    const std::string key = pa.value("key", std::string());
    std::string indent;
    for (std::string p = parent_of[key]; !p.empty() && indent.size() < 2 * kPhaseCount; p = parent_of[p]) indent += "  ";
    for (const json& pb : phases_b) {
      if (pb.value("key", std::string()) != key) continue;
      add_values(indent + key + " [s/step]", number(pa, "/per_step_s"), number(pb, "/per_step_s"), false);
    }
  }
  add("bare chain [s/step] (median)", "/baseline/per_step_s/median", false);
  add("body / bare chain (median)", "/baseline/body_over_bare_chain/median", false);
  add("step / bare chain (median)", "/baseline/step_over_bare_chain/median", false);
  add("step / bare chain on CPU time (median)", "/baseline/step_over_bare_chain_cpu/median", false);
  if (c.rows.empty()) {
    return scenes::LoadResult<BenchComparison>::failure({{a_path, 1, 1, "no metric found in both reports"}});
  }

  for (const char* key : {"/scene", "/physics_step_s", "/duration_s", "/overrides", "/state_hash"}) {
    if (text(da, key) != text(db, key)) {
      c.notes.push_back(fmt::format("different runs: {} is {} in A, {} in B", key + 1, text(da, key), text(db, key)));
    }
  }
  for (const char* key : {"/machine/cpu_model", "/machine/cores", "/machine/build_type"}) {
    if (text(da, key) != text(db, key)) {
      c.notes.push_back(fmt::format("different machines: {} is {} in A, {} in B (read the bare-chain ratios)",
                                    key + 1, text(da, key), text(db, key)));
    }
  }
  return scenes::LoadResult<BenchComparison>::success(std::move(c));
}

}  // namespace vine::sim
