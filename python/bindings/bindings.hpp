#pragma once
// The parts of the Python module etalon (python/etalon/__init__.py re-exports them), one per library.
#include <pybind11/pybind11.h>

namespace etalon::python {

void bind_errors(pybind11::module_& m);    // the exception classes and their translation
void bind_laws(pybind11::module_& m);      // catalogue, gains, inertia, kernels, onboard controller
void bind_design(pybind11::module_& m);    // sec. 3: gains from roots, stability, exact transients
void bind_scenario(pybind11::module_& m);  // scenario files, RunSpec, fly
void bind_campaign(pybind11::module_& m);  // Monte Carlo campaigns

}  // namespace etalon::python
