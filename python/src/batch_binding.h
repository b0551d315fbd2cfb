// batch_binding: the batch machinery of `vinesim sweep` and `vinesim regress`
// (sim/run/batch_run.h, sweep_table.h, regress_check.h) for Python: runs on
// the same thread pool with the GIL released, results as Python lists of
// dicts (the package's sweep() and regress() shape them into tables).
#pragma once

#include <pybind11/pybind11.h>

namespace vine::python {

void bindBatch(pybind11::module_& m);

}  // namespace vine::python
