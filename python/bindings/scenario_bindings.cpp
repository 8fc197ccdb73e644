// Scenario files (docs/scenario.md) as RunSpecs, and one run flown: etalon.load_scenario, etalon.fly.
#include "python/bindings/bindings.hpp"
#include "python/bindings/python_values.hpp"

#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/scenario/flight_record.hpp"
#include "etalon/runtime/scenario/fly.hpp"

#include "etalon/runtime/flight/quaternion.hpp"

#include <pybind11/stl.h>

#include <cmath>

#include <optional>
#include <string>

namespace etalon::python {

namespace {

double duration_override(const std::optional<double>& duration) {
  if (!duration) return 0;
  if (!(*duration > 0) || !std::isfinite(*duration))
    throw std::invalid_argument("duration " + std::to_string(*duration) + " must be finite and > 0 (s)");
  return *duration;
}

ScenarioCase load(const py::handle& source, const std::optional<double>& duration, const std::optional<std::string>& name) {
  const double d = duration_override(duration);
  if (py::isinstance<py::dict>(source)) {
    const std::string path = name.value_or("<dict>");
    // As the file's JSON once read (load_case_json); a dict has no duplicate keys, and its depth
    // is bounded as a file's is (from_python).
    return load_case_json(path, from_python(source, path), d);
  }
  if (name) throw std::invalid_argument("load_scenario: name= labels a dict, not a file (its path names it)");
  return load_case(path_of(source, "load_scenario"), d);
}

py::dict columns_dict(const SampleColumns& c) {
  py::dict d;
  for (std::size_t i = 0; i < c.names.size(); ++i) d[py::str(c.names[i])] = new_column(c.values[i]);
  return d;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioCase>(m, "RunSpec",
                           "One run as a value (etalon.load_scenario): the law or baseline, gains, body, start, program, "
                           "controller, plant imperfections, duration and outputs. Flown by etalon.fly.")
      .def_property_readonly("path", [](const ScenarioCase& c) { return c.path; })
      .def_property_readonly("law", [](const ScenarioCase& c) { return c.law_name(); })
      .def_property_readonly("equations", [](const ScenarioCase& c) { return c.law_equations(); })
      .def_property_readonly("baseline", [](const ScenarioCase& c) { return c.baseline.has_value(); })
      .def_property_readonly("duration", [](const ScenarioCase& c) { return c.duration; }, "s")
      .def_property_readonly("output_interval", [](const ScenarioCase& c) { return c.output_interval; }, "s")
      .def_property_readonly("rate_hz", [](const ScenarioCase& c) { return c.rate_hz; }, "0: the continuous law")
      .def_property_readonly("mu_tolerance", [](const ScenarioCase& c) { return c.mu_tolerance; })
      .def_property_readonly("plant_differs", [](const ScenarioCase& c) { return c.plant_differs(); })
      .def_property_readonly("law_spec", [](const ScenarioCase& c) { return c.setup.law; },
                             "The catalogue law (etalon.Law; for a baseline the linear specification the checks use).")
      .def_property_readonly("gains", [](const ScenarioCase& c) { return c.setup.gains; })
      .def_property_readonly("inertia", [](const ScenarioCase& c) { return to_numpy(c.setup.inertia.matrix()); },
                             "The law's model of J (kg m^2).")
      .def_property_readonly("initial", [](const ScenarioCase& c) {
        py::dict d;
        d["attitude"] = to_numpy(to_vector4(c.initial.lambda));
        d["rate"] = to_numpy(c.initial.omega_x);
        return d;
      }, "The start: {'attitude': lambda(0) (scalar first), 'rate': omega_X(0) (rad/s)}.")
      .def("program", [](const ScenarioCase& c, double t) {
        if (!std::isfinite(t)) throw std::invalid_argument("program: t = " + std::to_string(t) + " is not finite");
        const ProgramSample p = c.program->at(t);
        py::dict d;
        d["lambda"] = to_numpy(to_vector4(p.lambda));
        d["omega"] = to_numpy(p.omega_z);
        d["eps"] = to_numpy(p.eps_z);
        return d;
      }, py::arg("t"), "The program at t: {'lambda': lambda°, 'omega': omega_Z°, 'eps': eps_Z°}.")
      .def("external_torque", [](const ScenarioCase& c, double t, const py::handle& lambda, const py::handle& omega_x) {
        return to_numpy(Eigen::Vector3d(c.torque(t, from_vector4(vector_of<4>(lambda, "lambda_")), vector_of<3>(omega_x, "omega_x"))));
      }, py::arg("t"), py::arg("lambda_"), py::arg("omega_x"), "M_X(t, lambda, omega_X) the law is told of (N m).")
      .def("describe", [](const ScenarioCase& c) { return describe(c); }, "One line describing the run.")
      .def("__repr__", [](const ScenarioCase& c) { return "etalon.RunSpec(" + describe(c) + ")"; });

  m.def("load_scenario", &load, py::arg("source"), py::arg("duration") = py::none(), py::arg("name") = py::none(),
        "A scenario (docs/scenario.md) as its RunSpec: `source` a path (as `etalon simulate FILE`) or a dict of the "
        "file's keys (labelled `name` in messages, '<dict>' by default). duration replaces the file's (as "
        "--duration). Everything is checked before anything runs: ValueError naming the file (or name), the key "
        "and the bound, with the command's message.");
  m.def("fly", [](const ScenarioCase& spec) {
    FlownRun run;
    {
      py::gil_scoped_release free;
      run = fly_case(spec);
    }
    py::dict out;
    out["samples"] = columns_dict(sample_columns(run));
    out["figures"] = to_python(flight_record_json(spec, run));
    return out;
  }, py::arg("spec"),
  "Flies the RunSpec in the runtime closed loop (as `etalon simulate`, without the GIL). Returns {'samples': "
  "{column: numpy array} with the CSV's columns (t, q0..q3, w1..w3, s, om0, mu0..mu3, ref0..ref3, u1..u3; a "
  "baseline's as its CSV), 'figures': the record `simulate --json` writes ('status' ok, tolerance_exceeded or "
  "diverged)}. A divergence after the start is the run's outcome (figures['status'] == 'diverged'), not an "
  "exception.");
}

}  // namespace etalon::python
