// vinesim.InputError: bad input (a scene, robot, teleop, case or sweep file,
// an override) as a Python exception, a ValueError carrying what the CLI
// prints: `file`, `line`, `column` and `message` of the first problem, every
// problem in `diagnostics` (dicts with the same keys), and str(e) the
// `file:line:col: error: message` lines. Line and column are 1-based, as the
// CLI prints them (a problem with the whole file is at 1:1).
//
// C++ code of the module throws InputFailure; the translator registered here
// turns it into vinesim.InputError.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <vector>

#include "scenes/diagnostic.h"

namespace vine::python {

class InputFailure : public std::runtime_error {
 public:
  explicit InputFailure(std::vector<scenes::Diagnostic> diagnostics);
  const std::vector<scenes::Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<scenes::Diagnostic> diagnostics_;
};

// Defines vinesim._core.InputError and registers the translator.
void registerInputError(pybind11::module_& m);

// Runs a loader (returning a scenes::LoadResult) with the GIL released and
// returns its value; its diagnostics are thrown as an InputFailure.
template <class Load>
auto loadedOrThrow(Load load) {
  decltype(load()) result;
  {
    pybind11::gil_scoped_release release;
    result = load();
  }
  if (!result.ok()) throw InputFailure(std::move(result.diagnostics));
  return std::move(*result.value);
}

}  // namespace vine::python
