#include "scenes/fit_file.h"

#include <cstdio>
#include <filesystem>

#include "scenes/scene_loader.h"
#include "scenes/schema.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

namespace fs = std::filesystem;

namespace {

std::string resolve(const std::string& fit_path, const std::string& ref) {
  return (fs::path(fit_path).parent_path() / ref).lexically_normal().string();
}

// The scalar at a dot-separated map path of a tree, if any.
const Node* findPath(const Node& root, const std::string& path) {
  const Node* n = &root;
  std::size_t start = 0;
  while (n != nullptr) {
    const std::size_t dot = path.find('.', start);
    n = n->find(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return n;
}

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::optional<FitParameter> compileParameter(const Node& item, std::size_t index, const Node* robot_root,
                                             Diagnostics& diags) {
  MapReader r(item, diags, "fit parameter " + std::to_string(index + 1));
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  FitParameter p;
  p.mark = item.mark;
  p.path = r.string("path", Need::Required).value_or("");
  const std::optional<double> lo = r.number("min", Need::Required);
  const std::optional<double> hi = r.number("max", Need::Required);
  std::optional<double> start = r.number("start");
  if (const Node* prior = r.node("prior")) {
    MapReader pr(*prior, diags, r.what() + " prior");
    const auto mean = pr.number("mean", Need::Required);
    const auto sigma = pr.number("sigma", Need::Required, Range::positive());
    pr.finish();
    if (mean && sigma) p.prior = Prior{*mean, *sigma};
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  if (!start && robot_root != nullptr) {
    if (const Node* n = findPath(*robot_root, p.path); n != nullptr && n->isScalar()) start = parseNumber(n->text);
  }
  if (!start) {
    r.error("path", r.what() + ": the robot file gives no number at '" + p.path + "': give a 'start'");
    return std::nullopt;
  }
  p.start = *start;
  p.min = *lo;
  p.max = *hi;
  if (!(p.min < p.max)) {
    r.error("max", r.what() + ": 'max' (" + num(p.max) + ") must exceed 'min' (" + num(p.min) + ")");
  } else if (p.start < p.min || p.start > p.max) {
    r.error(r.has("start") ? "start" : "path", r.what() + ": the start " + num(p.start) + " lies outside the bounds [" +
                                                   num(p.min) + ", " + num(p.max) + "]");
  }
  if (diags.size() != before) return std::nullopt;
  return p;
}

std::optional<FitLog> compileLog(const Node& item, std::size_t index, const std::string& fit_path,
                                 Diagnostics& diags) {
  MapReader r(item, diags, "fit log " + std::to_string(index + 1));
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  FitLog l;
  l.mark = item.mark;
  const std::optional<std::string> file = r.string("file", Need::Required);
  const std::optional<std::string> name = r.string("name");
  l.observe = r.choice<Observed>("observe", {{"length", Observed::Length}, {"tip", Observed::Tip}}, Need::Required)
                  .value_or(Observed::Length);
  l.weight = r.number("weight", Need::Optional, Range::positive()).value_or(1.0);
  l.sigma_m = r.quantity("sigma", dim::length(), Need::Optional, Range::positive()).value_or(1e-3);
  l.held_out = r.boolean("held_out").value_or(false);
  r.finish();
  if (diags.size() != before || !file) return std::nullopt;
  const std::string path = resolve(fit_path, *file);
  l.name = name.value_or(fs::path(*file).stem().string());
  LoadResult<MeasuredLog> log = loadMeasuredLog(path);
  if (!log.ok()) {
    if (log.diagnostics.size() == 1 && log.diagnostics.front().line == 0) {
      r.error("file", r.what() + ": cannot read '" + *file + "' (" + log.diagnostics.front().message + ")");
    } else {
      diags.append(log.diagnostics);
    }
    return std::nullopt;
  }
  l.log = std::move(*log.value);
  const bool has = l.observe == Observed::Length ? l.log.length_m.has_value()
                                                 : l.log.tip_m[0] && l.log.tip_m[1] && l.log.tip_m[2];
  if (!has) {
    r.error("observe", r.what() + ": '" + *file + "' has no " +
                           (l.observe == Observed::Length ? std::string("length_<unit> column")
                                                          : std::string("tip_x, tip_y and tip_z columns")) +
                           " to match");
    return std::nullopt;
  }
  return l;
}

}  // namespace

std::vector<Override> parameterOverrides(const FitSpec& spec, const std::vector<double>& values) {
  std::vector<Override> out;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const FitParameter& p = spec.parameters[i];
    out.push_back(Override{"robot." + p.path, shortest(values[i]), p.mark, p.mark});
  }
  return out;
}

LoadResult<FitSpec> loadFitText(const std::string& path, const std::string& text) {
  LoadResult<Node> doc = parseYamlText(path, text);
  if (!doc.ok()) return LoadResult<FitSpec>::failure(std::move(doc.diagnostics));
  Diagnostics diags;
  MapReader r(*doc.value, diags, "fit");
  if (!r.valid()) return LoadResult<FitSpec>::failure(diags.take());
  FitSpec spec;
  spec.source = path;
  if (const auto kind = r.string("kind"); kind && *kind != "fit") {
    r.error("kind", "expected a fit file (kind: fit), got kind '" + *kind + "'");
  }
  spec.name = r.string("name").value_or(fs::path(path).stem().string());
  const std::optional<std::string> scene = r.string("scene", Need::Required);
  const std::optional<std::string> robot = r.string("robot", Need::Required);
  if (auto v = r.integer("max_iterations", Need::Optional, 1, 1000)) spec.max_iterations = static_cast<int>(*v);
  const Node* params = r.node("parameters", Need::Required);
  const Node* logs = r.node("logs", Need::Required);
  r.finish();
  if (!diags.empty()) return LoadResult<FitSpec>::failure(diags.take());
  spec.scene = resolve(path, *scene);
  spec.robot = resolve(path, *robot);
  LoadResult<Node> robot_doc = parseYamlFile(spec.robot);
  if (!robot_doc.ok()) {
    if (robot_doc.diagnostics.size() == 1 && robot_doc.diagnostics.front().line == 0) {
      r.error("robot", "fit: cannot read robot file '" + *robot + "'");
    } else {
      diags.append(robot_doc.diagnostics);
    }
    return LoadResult<FitSpec>::failure(diags.take());
  }
  const auto listOf = [&](const Node* n, const char* what) {
    if (!n->isSequence() || n->items.empty()) {
      diags.error(n->mark, std::string("fit: '") + what + "' must be a non-empty list");
      return false;
    }
    return true;
  };
  if (listOf(params, "parameters")) {
    for (std::size_t i = 0; i < params->items.size(); ++i) {
      if (auto p = compileParameter(params->items[i], i, &*robot_doc.value, diags)) {
        for (const FitParameter& q : spec.parameters) {
          if (q.path == p->path) diags.error(p->mark, "fit: parameter '" + p->path + "' is given twice");
        }
        spec.parameters.push_back(std::move(*p));
      }
    }
  }
  if (listOf(logs, "logs")) {
    for (std::size_t i = 0; i < logs->items.size(); ++i) {
      if (auto l = compileLog(logs->items[i], i, path, diags)) {
        for (const FitLog& q : spec.logs) {
          if (q.name == l->name) diags.error(l->mark, "fit: two logs are named '" + l->name + "' (give one a 'name')");
        }
        spec.logs.push_back(std::move(*l));
      }
    }
    if (diags.empty() && std::none_of(spec.logs.begin(), spec.logs.end(), [](const FitLog& l) { return !l.held_out; })) {
      diags.error(logs->mark, "fit: every log is held out: at least one must be fitted");
    }
  }
  if (!diags.empty()) return LoadResult<FitSpec>::failure(diags.take());
  // Every parameter path must be one the robot accepts, with the start in its range: load the scene so.
  std::vector<double> start;
  for (const FitParameter& p : spec.parameters) start.push_back(p.start);
  SceneLoadOptions options;
  options.robot = spec.robot;
  LoadResult<Scene> loaded = loadScene(spec.scene, parameterOverrides(spec, start), options);
  if (!loaded.ok()) return LoadResult<FitSpec>::failure(std::move(loaded.diagnostics));
  return LoadResult<FitSpec>::success(std::move(spec));
}

LoadResult<FitSpec> loadFitFile(const std::string& path) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<FitSpec>::failure(std::move(text.diagnostics));
  return loadFitText(path, *text.value);
}

}  // namespace vine::scenes
