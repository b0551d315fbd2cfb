#include "python/src/json_convert.h"

namespace vine::python {
namespace py = pybind11;

py::object jsonTextToPython(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

py::object toPython(const nlohmann::json& value) { return jsonTextToPython(value.dump()); }

}  // namespace vine::python
