#include "python/src/input_error.h"

#include <algorithm>
#include <string>

namespace vine::python {
namespace py = pybind11;

namespace {

std::string formatAll(const std::vector<scenes::Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) {
    if (!text.empty()) text += "\n";
    text += scenes::formatDiagnostic(d);
  }
  return text;
}

py::dict asDict(const scenes::Diagnostic& d) {
  py::dict e;
  e["file"] = d.file;
  e["line"] = std::max(1, d.line);
  e["column"] = std::max(1, d.col);
  e["message"] = d.message;
  return e;
}

constexpr const char* kDoc =
    "Bad input: a scene, robot, teleop, case or sweep file, or an override.\n\n"
    "Attributes: file, line, column (1-based, as the CLI prints them) and message of the\n"
    "first problem; diagnostics: every problem as a dict with those keys. str(e) is the\n"
    "CLI's 'file:line:col: error: message' lines.";

}  // namespace

InputFailure::InputFailure(std::vector<scenes::Diagnostic> diagnostics)
    : std::runtime_error(formatAll(diagnostics)), diagnostics_(std::move(diagnostics)) {}

void registerInputError(py::module_& m) {
  m.attr("InputError") = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("vinesim.InputError", kDoc, PyExc_ValueError, nullptr));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputFailure& failure) {
      const py::object type = py::module_::import("vinesim._core").attr("InputError");
      const py::object error = type(py::str(failure.what()));
      py::list all;
      for (const auto& d : failure.diagnostics()) all.append(asDict(d));
      const py::dict first = failure.diagnostics().empty() ? asDict({"?", 1, 1, failure.what()})
                                                           : py::dict(all[0]);
      for (const char* key : {"file", "line", "column", "message"}) error.attr(key) = first[key];
      error.attr("diagnostics") = all;
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
}

}  // namespace vine::python
