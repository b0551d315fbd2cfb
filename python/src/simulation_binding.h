// simulation_binding: vinesim.Simulation and vinesim.State (a captured run)
// over python/src/simulation.h: argument conversion, NumPy arrays, the GIL
// released while the simulation steps or renders.
#pragma once

#include <pybind11/pybind11.h>

namespace vine::python {

void bindSimulation(pybind11::module_& m);

}  // namespace vine::python
