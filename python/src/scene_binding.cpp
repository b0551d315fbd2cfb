#include "python/src/scene_binding.h"

#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "python/src/input_error.h"
#include "scenes/scene_loader.h"

namespace vine::python {
namespace py = pybind11;

namespace {

std::string valueText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::str(v);
  // NumPy scalars and other numbers print as Python's float would.
  return py::str(py::float_(v.cast<double>()));
}

std::shared_ptr<scenes::Scene> loadScene(const py::object& path_like, const py::object& overrides,
                                         const py::object& robot, const py::object& teleop) {
  const std::string path = py::str(path_like);
  const std::vector<scenes::Override> sets = overridesFromPython(overrides, "overrides");
  scenes::SceneLoadOptions options;
  if (!robot.is_none()) options.robot = robot.cast<std::string>();
  if (!teleop.is_none()) options.teleop = py::str(teleop);
  return std::make_shared<scenes::Scene>(loadedOrThrow([&] { return scenes::loadScene(path, sets, options); }));
}

template <class Named>
std::vector<std::string> namesOf(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return names;
}

}  // namespace

std::vector<scenes::Override> overridesFromPython(const py::object& overrides, const char* origin_file) {
  std::vector<std::string> texts;
  if (overrides.is_none()) return {};
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& item : overrides.cast<py::dict>()) {
      texts.push_back(py::str(item.first).cast<std::string>() + "=" + valueText(item.second));
    }
  } else if (py::isinstance<py::str>(overrides)) {
    throw std::invalid_argument("overrides: give a dict {path: value} or a list of 'PATH=VALUE' strings");
  } else {
    for (const auto& item : overrides) texts.push_back(py::str(item));
  }
  std::vector<scenes::Override> out;
  std::vector<scenes::Diagnostic> diags;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    auto o = scenes::parseOverride(texts[i], scenes::SourceMark{origin_file, static_cast<int>(i + 1), 1});
    if (o.ok()) {
      out.push_back(*o.value);
    } else {
      diags.insert(diags.end(), o.diagnostics.begin(), o.diagnostics.end());
    }
  }
  if (!diags.empty()) throw InputFailure(std::move(diags));
  return out;
}

void bindScene(py::module_& m) {
  py::class_<scenes::Scene, std::shared_ptr<scenes::Scene>>(m, "Scene",
      "A compiled, validated scene (load_scene): robot, environment, operator input. Read-only.")
      .def_property_readonly("name", [](const scenes::Scene& s) { return s.name; })
      .def_property_readonly("source_path", [](const scenes::Scene& s) { return s.source_path; },
                             "The scene file, as given to load_scene.")
      .def_property_readonly("robot", [](const scenes::Scene& s) { return s.robot.name; },
                             "The robot's name (a preset or the robot file's name).")
      .def_property_readonly("duration_s", [](const scenes::Scene& s) { return s.duration_s; },
                             "The scene's run duration [s].")
      .def_property_readonly("physics_step_s", [](const scenes::Scene& s) { return s.physics_step_s; },
                             "The fixed physics step h [s].")
      .def_property_readonly("control_period_s", [](const scenes::Scene& s) { return s.control_period_s; },
                             "The controller's period [s] (a whole number of physics steps).")
      .def_property_readonly("teleop", [](const scenes::Scene& s) -> py::object {
            if (!s.teleop) return py::none();
            return py::str(s.teleop->source_path);
          }, "The teleop script or log file driving the operator, or None.")
      .def_property_readonly("obstacles", [](const scenes::Scene& s) { return namesOf(s.obstacles); },
                             "Obstacle names, in scene order.")
      .def_property_readonly("cameras", [](const scenes::Scene& s) { return namesOf(s.cameras); },
                             "The scene's named cameras (render also knows 'auto', 'overview', 'tip').")
      .def_property_readonly("goals", [](const scenes::Scene& s) { return namesOf(s.goals); },
                             "Goal names; the run ends goal_reached when all are met.")
      .def_property_readonly("overrides", [](const scenes::Scene& s) {
            py::dict d;
            for (const auto& o : s.overrides) d[py::str(o.path)] = o.value;
            return d;
          }, "The overrides applied, {path: value text}, in order.")
      .def("__repr__", [](const scenes::Scene& s) {
        return "<vinesim.Scene '" + s.name + "' from " + s.source_path + ", robot '" + s.robot.name + "'>";
      });

  m.def("load_scene", &loadScene, py::arg("path"), py::arg("overrides") = py::none(), py::arg("robot") = py::none(),
        py::arg("teleop") = py::none(),
        "Loads and validates a scene file, like `vinesim run`.\n\n"
        "overrides: {path: value} or ['PATH=VALUE', ...], the CLI's --set (SI units, or the\n"
        "unit the key names, e.g. 'obstacles.aperture.side_m'). robot: a preset\n"
        "('competition', 'archaeology') or a robot file, replacing the scene's. teleop: a\n"
        "teleop script (YAML) or recorded log (CSV), replacing the scene's.\n"
        "Raises InputError (file, line, column, message) for any problem.");
}

}  // namespace vine::python
