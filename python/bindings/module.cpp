// The compiled part of the Python package etalon: the same libraries the command links (flight,
// simulation, design, scenario, campaign), no second implementation.
#include "python/bindings/bindings.hpp"

PYBIND11_MODULE(_etalon, m) {
  m.doc() = "etalon: Chelnokov's reference-form attitude control laws, proved, generated and flown (docs/python.md)";
  etalon::python::bind_errors(m);
  etalon::python::bind_laws(m);
  etalon::python::bind_design(m);
  etalon::python::bind_scenario(m);
  etalon::python::bind_campaign(m);
}
