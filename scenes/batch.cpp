#include "scenes/batch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <charconv>
#include <random>
#include <set>

#include "scenes/scene_loader.h"
#include "scenes/schema.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

namespace fs = std::filesystem;

namespace {

// The most runs one sweep file may expand to (grid product or random
// count): a typo in a grid must not allocate billions of runs before the
// first one starts.
constexpr double kMaxSweepRuns = 1e6;
// Integer-valued random axes are drawn in double; beyond 2^53 the integers
// are no longer all representable.
constexpr double kMaxExactInteger = 9007199254740992.0;

const std::vector<std::string>& topLevelMetrics() {
  static const std::vector<std::string> keys{
      "sim_time_s",         "wall_time_s",           "real_time_factor", "steps",   "links",
      "grown_length_m",     "max_growth_speed_mps",  "mean_growth_speed_mps",       "slack_max_m",
      "buckled",            "score",                 "tip_position_m.0", "tip_position_m.1", "tip_position_m.2",
      // sim/run/metrics.h, added to summary.json by sim/run/batch_run.cpp
      "obstacles_passed",   "completion_time_s",     "growth_overshoot_max_mps",   "growth_speed_rms_error_mps",
      "growth_commanded_s", "tip_path_deviation_m"};
  return keys;
}

std::string obstacleOfMetric(const std::string& metric) {
  if (metric.rfind("obstacles.", 0) != 0) return {};
  const std::size_t dot = metric.rfind('.');
  return metric.substr(10, dot - 10);
}

std::string relativeTo(const std::string& file, const std::string& ref) {
  return (fs::path(file).parent_path() / ref).lexically_normal().string();
}

// overrides: {path: scalar, ...}; each override's origin is its value's mark.
std::vector<Override> readOverrideMap(const Node* n, Diagnostics& diags, const std::string& what) {
  std::vector<Override> out;
  if (n == nullptr) return out;
  if (!n->isMap()) {
    diags.error(n->mark, what + ": 'overrides' must be a mapping of PATH: VALUE");
    return out;
  }
  for (const MapEntry& e : n->entries) {
    if (!e.value.isScalar()) {
      diags.error(e.value.mark, what + ": override '" + e.key + "' must be a scalar");
      continue;
    }
    out.push_back(Override{e.key, e.value.text, e.key_mark, e.value.mark});
  }
  return out;
}

RunSpec readRunSpec(MapReader& r, const std::string& file, Diagnostics& diags) {
  RunSpec spec;
  const std::optional<std::string> scene = r.string("scene", Need::Required);
  if (scene) spec.scene = relativeTo(file, *scene);
  if (auto robot = r.string("robot")) {
    spec.robot = robotIsPreset(*robot) ? *robot : relativeTo(file, *robot);
  }
  if (auto teleop = r.string("teleop")) spec.teleop = relativeTo(file, *teleop);
  spec.overrides = readOverrideMap(r.node("overrides"), diags, r.what());
  return spec;
}

// The diagnostics in their order, each told once: a problem of a sweep's
// base is met again by the probe of every value (fuzzing found a grid whose
// misspelt base key was reported six times).
std::vector<Diagnostic> withoutRepeats(std::vector<Diagnostic> list) {
  std::set<std::string> seen;
  std::vector<Diagnostic> out;
  for (Diagnostic& d : list) {
    if (seen.insert(formatDiagnostic(d)).second) out.push_back(std::move(d));
  }
  return out;
}

// Loads the scene of a run so that its overrides are checked where written.
void checkRun(const RunSpec& spec, Diagnostics& diags, const SourceMark& at, const std::vector<std::string>& metrics) {
  if (spec.scene.empty()) return;
  LoadResult<Scene> scene = loadScene(spec.scene, spec.overrides, SceneLoadOptions{spec.robot, spec.teleop});
  if (!scene.ok()) {
    // A file that cannot be opened has a diagnostic at line 0: the scene
    // itself, or the robot or teleop file the run gives in its place.
    for (const Diagnostic& d : scene.diagnostics) {
      if (d.line == 0 && d.file == spec.scene) {
        diags.error(at, "cannot open scene '" + spec.scene + "'");
      } else if (d.line == 0 && d.file == spec.teleop) {
        diags.error(at, "cannot open teleop file '" + spec.teleop + "'");
      } else if (d.line == 0 && d.file == spec.robot) {
        diags.error(at, "cannot open robot file '" + spec.robot + "'");
      } else {
        diags.append({d});
      }
    }
    return;
  }
  for (const std::string& m : metrics) {
    const std::string obstacle = obstacleOfMetric(m);
    if (obstacle.empty()) continue;
    const auto& obs = scene.value->obstacles;
    if (std::none_of(obs.begin(), obs.end(), [&](const Obstacle& o) { return o.name == obstacle; })) {
      diags.error(at, "metric '" + m + "': scene '" + spec.scene + "' has no obstacle '" + obstacle + "'");
    }
  }
}

// Shortest text that reads back as exactly v (std::to_chars round-trips).
std::string roundTrip(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Checks each value of a grid axis against the base, every problem said where it is written. A problem of the
// axis's path (an unknown key) is the same for every value, and each probe loads the whole scene again: fuzzing
// found a 100-value axis with an unknown key that took 1.5 s under the sanitizers and gave one identical error per
// value. So when the first value and the first one written differently fail alike (the same messages, at the
// value or at the same place elsewhere), the path is at fault: the problem is said once, at the axis's key, and
// the other values are not probed.
void probeGridAxis(const RunSpec& base, const std::string& path, const SourceMark& key_mark,
                   const std::vector<const Node*>& values, const std::vector<std::string>& metrics,
                   Diagnostics& diags) {
  const auto probe = [&](const Node& v) {
    RunSpec run = base;
    run.overrides.push_back(Override{path, v.text, v.mark, v.mark});
    Diagnostics found;
    checkRun(run, found, v.mark, metrics);
    return found.take();
  };
  const auto at = [](const Diagnostic& d, const SourceMark& m) {
    return d.file == m.file && d.line == m.line && d.col == m.col;
  };
  // A value's problems with the value's own place left out, so that two values' problems compare.
  const auto alike = [&](const std::vector<Diagnostic>& a, const Node& va, const std::vector<Diagnostic>& b,
                         const Node& vb) {
    if (a.empty() || a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const bool a_here = at(a[i], va.mark);
      if (a[i].message != b[i].message || a_here != at(b[i], vb.mark)) return false;
      if (!a_here && formatDiagnostic(a[i]) != formatDiagnostic(b[i])) return false;
    }
    return true;
  };
  // The first value is compared with the first one written differently (the same text fails the same way).
  const auto same_text = [](const Node& a, const Node& b) { return a.text == b.text && a.quoted == b.quoted; };
  std::vector<Diagnostic> first;
  std::vector<Diagnostic> held;  // the problems of the first value and of those written as it, until compared
  bool comparing = true;
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::vector<Diagnostic> found = probe(*values[k]);
    if (comparing) {
      if (k == 0) first = found;
      if (k == 0 || same_text(*values[k], *values[0])) {
        held.insert(held.end(), found.begin(), found.end());
        continue;
      }
      comparing = false;
      if (alike(first, *values[0], found, *values[k])) {
        for (const Diagnostic& d : first) {
          if (at(d, values[0]->mark)) {
            diags.error(key_mark, d.message + " (for every value of the axis)");
          } else {
            diags.append({d});
          }
        }
        return;
      }
      diags.append(held);
    }
    diags.append(found);
  }
  if (comparing) diags.append(held);
}

// A range end written as an integer (no '.', 'e' or 'n' as in nan/inf)
// makes the axis integer-valued.
bool looksInteger(const std::string& text) {
  return !text.empty() && text.find_first_of(".eEnN") == std::string::npos;
}

// random: {count, seed, ranges: {PATH: [lo, hi]}}: `count` runs, each axis
// drawn uniformly in [lo, hi] (integers in [lo, hi] inclusive when both ends
// are written as integers), axes in file order within a run, runs in order.
// The draw is std::mt19937_64 (its output sequence is fixed by the standard)
// mapped to [0, 1) by its top 53 bits; std::uniform_real_distribution is not
// used because its algorithm is left to the library, so another standard
// library would draw other values from the same seed.
void expandRandom(const Node& n, const RunSpec& base, SweepFile& out, Diagnostics& diags) {
  MapReader rr(n, diags, "sweep random");
  const std::optional<double> count = rr.number("count", Need::Required, Range::positive());
  const std::optional<double> seed = rr.number("seed", Need::Required, Range::nonNegative());
  const Node* ranges = rr.node("ranges", Need::Required);
  rr.finish();
  if (count && (*count != std::floor(*count) || *count > kMaxSweepRuns)) {
    diags.error(n.mark, "sweep random: 'count' must be a whole number of runs (1 to " + num(kMaxSweepRuns) + ")");
  }
  if (seed && (*seed != std::floor(*seed) || *seed > kMaxExactInteger)) {
    diags.error(n.mark, "sweep random: 'seed' must be a whole number (0 to 2^53)");
  }
  struct Axis {
    std::string path;
    double lo = 0.0, hi = 0.0;
    bool integer = false;
    SourceMark mark;
  };
  std::vector<Axis> axes;
  if (ranges != nullptr && (!ranges->isMap() || ranges->entries.empty())) {
    diags.error(ranges->mark, "sweep random: 'ranges' must map PATH to [lo, hi]");
  } else if (ranges != nullptr) {
    for (const MapEntry& e : ranges->entries) {
      if (!e.value.isSequence() || e.value.items.size() != 2) {
        diags.error(e.value.mark, "sweep random: '" + e.key + "' must be a range [lo, hi]");
        continue;
      }
      const std::optional<double> lo = readNumber(e.value.items[0], diags, "sweep random '" + e.key + "' lo");
      const std::optional<double> hi = readNumber(e.value.items[1], diags, "sweep random '" + e.key + "' hi");
      if (!lo || !hi) continue;
      if (!(*lo < *hi)) {
        diags.error(e.value.mark, "sweep random: '" + e.key + "' needs lo < hi");
        continue;
      }
      const bool integer = looksInteger(e.value.items[0].text) && looksInteger(e.value.items[1].text);
      if (integer && std::max(std::abs(*lo), std::abs(*hi)) > kMaxExactInteger) {
        diags.error(e.value.mark, "sweep random: '" + e.key + "' is an integer range; its ends must be within +-2^53");
        continue;
      }
      axes.push_back(Axis{e.key, *lo, *hi, integer, e.value.mark});
    }
  }
  if (!diags.empty() || !count || !seed) return;
  // Both ends of every axis must be values the scene accepts.
  for (const Axis& a : axes) {
    for (const double v : {a.lo, a.hi}) {
      RunSpec probe = base;
      probe.overrides.push_back(Override{a.path, roundTrip(v), a.mark, a.mark});
      checkRun(probe, diags, a.mark, out.metrics);
    }
  }
  if (!diags.empty()) return;
  std::mt19937_64 gen(static_cast<std::uint64_t>(*seed));
  const auto unit = [&gen]() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };  // [0, 1)
  for (std::size_t i = 0; i < static_cast<std::size_t>(*count); ++i) {
    SweepRun run{out.name + "/" + std::to_string(i), base};
    for (const Axis& a : axes) {
      const double u = unit();
      const std::string text = a.integer
                                   ? std::to_string(static_cast<long long>(a.lo + std::floor(u * (a.hi - a.lo + 1.0))))
                                   : roundTrip(a.lo + u * (a.hi - a.lo));
      run.run.overrides.push_back(Override{a.path, text, a.mark, a.mark});
    }
    out.runs.push_back(std::move(run));
  }
}

LoadResult<Node> loadKind(const std::string& path, const std::string& text, const char* kind) {
  LoadResult<Node> doc = parseYamlText(path, text);
  if (!doc.ok()) return doc;
  const Node* k = doc.value->find("kind");
  if (k != nullptr && !(k->isScalar() && k->text == kind)) {
    return LoadResult<Node>::failure({Diagnostic{k->mark.file, k->mark.line, k->mark.col,
                                                 std::string("expected kind '") + kind + "', got '" + k->text + "'"}});
  }
  return doc;
}

}  // namespace

bool robotIsPreset(const std::string& name) {
  const auto& names = robotPresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool isExactMetric(const std::string& metric) { return metric == "state_hash"; }

bool isKnownMetric(const std::string& metric) {
  if (isExactMetric(metric)) return true;
  const auto& keys = topLevelMetrics();
  if (std::find(keys.begin(), keys.end(), metric) != keys.end()) return true;
  const std::string obstacle = obstacleOfMetric(metric);
  if (obstacle.empty()) return false;
  const std::string field = metric.substr(metric.rfind('.') + 1);
  return field == "passed" || field == "time_s" || field == "knocked_over" || field == "displaced";
}

LoadResult<CaseFile> loadCaseFile(const std::string& path) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<CaseFile>::failure(std::move(text.diagnostics));
  return loadCaseText(path, *text.value);
}

LoadResult<CaseFile> loadCaseText(const std::string& path, const std::string& text) {
  LoadResult<Node> doc = loadKind(path, text, "cases");
  if (!doc.ok()) return LoadResult<CaseFile>::failure(std::move(doc.diagnostics));
  Diagnostics diags;
  CaseFile out;
  MapReader r(*doc.value, diags, "case file");
  r.string("kind", Need::Required);
  const Node* list = r.node("cases", Need::Required);
  r.finish();
  if (list != nullptr && (!list->isSequence() || list->items.empty())) {
    diags.error(list->mark, "case file: 'cases' must be a non-empty list");
  } else if (list != nullptr) {
    for (const Node& item : list->items) {
      MapReader c(item, diags, "case");
      RegressionCase rc;
      rc.name = c.string("name", Need::Required).value_or("");
      rc.run = readRunSpec(c, path, diags);
      const Node* metrics = c.node("metrics", Need::Required);
      c.finish();
      std::vector<std::string> names;
      if (metrics != nullptr && (!metrics->isSequence() || metrics->items.empty())) {
        diags.error(metrics->mark, "case '" + rc.name + "': 'metrics' must be a non-empty list");
      } else if (metrics != nullptr) {
        for (const Node& m : metrics->items) {
          MapReader mr(m, diags, "case '" + rc.name + "' metric");
          MetricCheck mc;
          mc.metric = mr.string("name", Need::Required).value_or("");
          if (mr.valid() && !mc.metric.empty() && !isKnownMetric(mc.metric)) {
            mr.error("name", mr.what() + ": unknown metric '" + mc.metric + "'");
          }
          const bool exact = isExactMetric(mc.metric);
          if (const Node* g = mr.node("golden", Need::Required)) {
            if (exact) {
              // A hash is text even when its digits happen to read as a number.
              if (!g->isScalar() || g->text.empty()) {
                diags.error(g->mark, mr.what() + ": golden of '" + mc.metric + "' must be a non-empty string");
              }
              mc.golden_text = g->text;
            } else if (g->isScalar() && !g->quoted && (g->text == "true" || g->text == "false")) {
              mc.golden = g->text == "true" ? 1.0 : 0.0;
            } else if (auto v = readNumber(*g, diags, mr.what() + " golden")) {
              mc.golden = *v;
            }
          }
          mc.tolerance = mr.number("tolerance", exact ? Need::Optional : Need::Required, Range::nonNegative())
                             .value_or(0.0);
          if (exact && mc.tolerance != 0.0) {
            mr.error("tolerance", mr.what() + ": '" + mc.metric + "' is compared exactly; its tolerance must be 0");
          }
          mr.finish();
          names.push_back(mc.metric);
          rc.metrics.push_back(mc);
        }
      }
      if (diags.empty()) checkRun(rc.run, diags, item.mark, names);
      out.cases.push_back(std::move(rc));
    }
  }
  if (!diags.empty()) return LoadResult<CaseFile>::failure(withoutRepeats(diags.take()));
  return LoadResult<CaseFile>::success(std::move(out));
}

LoadResult<SweepFile> loadSweepFile(const std::string& path) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<SweepFile>::failure(std::move(text.diagnostics));
  return loadSweepText(path, *text.value);
}

LoadResult<SweepFile> loadSweepText(const std::string& path, const std::string& text) {
  LoadResult<Node> doc = loadKind(path, text, "sweep");
  if (!doc.ok()) return LoadResult<SweepFile>::failure(std::move(doc.diagnostics));
  Diagnostics diags;
  SweepFile out;
  MapReader r(*doc.value, diags, "sweep");
  r.string("kind", Need::Required);
  out.name = r.string("name", Need::Required).value_or("");
  RunSpec base;
  if (const Node* b = r.node("base", Need::Required)) {
    MapReader br(*b, diags, "sweep base");
    base = readRunSpec(br, path, diags);
    br.finish();
  }
  if (const Node* m = r.node("metrics")) {
    if (!m->isSequence()) diags.error(m->mark, "sweep: 'metrics' must be a list");
    for (const Node& item : m->items) {
      if (auto s = readString(item, diags, "sweep metric")) {
        if (!isKnownMetric(*s)) diags.error(item.mark, "sweep: unknown metric '" + *s + "'");
        out.metrics.push_back(*s);
      }
    }
  }
  const Node* grid = r.node("grid");
  const Node* runs = r.node("runs");
  const Node* random = r.node("random");
  r.finish();
  if ((grid != nullptr) + (runs != nullptr) + (random != nullptr) != 1) {
    diags.error(doc.value->mark, "sweep: give exactly one of 'grid', 'runs' or 'random'");
  }
  if (random != nullptr) expandRandom(*random, base, out, diags);
  if (grid != nullptr) {
    // Axes: PATH: [values]. Each value is checked on its own against the
    // base (sum of axis lengths loads, not their product).
    struct GridAxis {
      std::string path;
      SourceMark key_mark;
      std::vector<const Node*> values;
    };
    std::vector<GridAxis> axes;
    if (!grid->isMap() || grid->entries.empty()) diags.error(grid->mark, "sweep: 'grid' must map PATH to a list of values");
    for (const MapEntry& e : grid->entries) {
      if (!e.value.isSequence() || e.value.items.empty()) {
        diags.error(e.value.mark, "sweep grid: '" + e.key + "' must be a non-empty list of values");
        continue;
      }
      std::vector<const Node*> values;
      for (const Node& v : e.value.items) {
        if (!v.isScalar()) diags.error(v.mark, "sweep grid: values of '" + e.key + "' must be scalars");
        values.push_back(&v);
      }
      axes.push_back(GridAxis{e.key, e.key_mark, values});
    }
    double product = 1.0;
    for (const GridAxis& axis : axes) product *= static_cast<double>(axis.values.size());
    if (product > kMaxSweepRuns) {
      diags.error(grid->mark, "sweep grid: its axes make " + num(product) + " runs, more than the limit of " +
                                  num(kMaxSweepRuns));
    }
    if (diags.empty()) {
      for (const GridAxis& axis : axes) probeGridAxis(base, axis.path, axis.key_mark, axis.values, out.metrics, diags);
    }
    if (diags.empty()) {
      std::vector<std::size_t> index(axes.size(), 0);
      for (std::size_t n = 0;; ++n) {
        SweepRun run{out.name + "/" + std::to_string(n), base};
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const Node* v = axes[a].values[index[a]];
          run.run.overrides.push_back(Override{axes[a].path, v->text, v->mark, v->mark});
        }
        out.runs.push_back(std::move(run));
        std::size_t a = axes.size();
        while (a > 0 && ++index[a - 1] == axes[a - 1].values.size()) index[--a] = 0;
        if (a == 0) break;
      }
    }
  }
  if (runs != nullptr) {
    if (!runs->isSequence() || runs->items.empty()) diags.error(runs->mark, "sweep: 'runs' must be a non-empty list");
    for (const Node& item : runs->items) {
      MapReader rr(item, diags, "sweep run");
      SweepRun run{rr.string("name", Need::Required).value_or(""), base};
      const std::vector<Override> extra = readOverrideMap(rr.node("overrides"), diags, rr.what());
      run.run.overrides.insert(run.run.overrides.end(), extra.begin(), extra.end());
      rr.finish();
      if (diags.empty()) checkRun(run.run, diags, item.mark, out.metrics);
      out.runs.push_back(std::move(run));
    }
  }
  if (!diags.empty()) return LoadResult<SweepFile>::failure(withoutRepeats(diags.take()));
  return LoadResult<SweepFile>::success(std::move(out));
}

}  // namespace vine::scenes
