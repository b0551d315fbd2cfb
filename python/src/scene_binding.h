// scene_binding: vinesim.load_scene and vinesim.Scene (a compiled, validated
// scene, read-only from Python; scenes/scene.h) and the conversion of Python
// overrides ({path: value} or ["PATH=VALUE", ...]) into the CLI's `--set`
// overrides.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "scenes/overrides.h"

namespace vine::python {

// Values: str as written, bool as true/false, int and float as Python prints
// them (float: shortest round-trip). Origins "overrides:<k>:1" (k 1-based),
// so a bad one is reported like the CLI's "--set:<k>:1". Raises InputError.
std::vector<scenes::Override> overridesFromPython(const pybind11::object& overrides, const char* origin_file);

void bindScene(pybind11::module_& m);

}  // namespace vine::python
