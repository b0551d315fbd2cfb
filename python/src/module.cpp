// The extension vinesim._core: the C++ side of `import vinesim`. The package
// (python/vinesim/__init__.py) re-exports it; docs/python.md is the manual.
#include <pybind11/pybind11.h>

#include "python/src/batch_binding.h"
#include "python/src/input_error.h"
#include "python/src/scene_binding.h"
#include "python/src/simulation_binding.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "vinesim's C++ core: scenes, simulations, batch runs (see the vinesim package).";
  m.attr("__version__") = VINESIM_VERSION;
  vine::python::registerInputError(m);
  vine::python::bindScene(m);
  vine::python::bindSimulation(m);
  vine::python::bindBatch(m);
}
