// json_convert: a JSON value (a summary, a results row) as the Python object
// json.loads would give for its text: dicts, lists, str, int, float, bool,
// None. Going through the text keeps one definition of every value: the
// summary dict is exactly what summary.json holds.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace vine::python {

pybind11::object toPython(const nlohmann::json& value);
pybind11::object jsonTextToPython(const std::string& text);

}  // namespace vine::python
