// etalon.laws(), gains, inertia, a law's kernel over numpy rows, and the onboard controller.
#include "python/bindings/bindings.hpp"
#include "python/bindings/python_values.hpp"

#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"

#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>

namespace etalon::python {

namespace {

py::dict law_record(const Law& law) {
  py::dict d;
  d["id"] = law.id();
  d["equations"] = law.equations();
  d["title"] = law.title();
  d["reference_form"] = law.reference_form();
  d["error_variable"] = to_string(law.error_variable());
  d["gains"] = to_string(law.gain_structure());
  d["states"] = law.state_count();
  d["error_dimension"] = law.error_dimension();
  d["operations"] = law.operations();
  d["singular_at_180"] = law.singular_at_180();
  d["inertial_error"] = law.inertial_error();
  return d;
}

Law find_law(const py::handle& law) {
  if (py::isinstance<Law>(law)) return law.cast<Law>();
  if (py::isinstance<py::str>(law)) return Law::find(law.cast<std::string>());
  throw std::invalid_argument("law must be a catalogue id, equation numbers or an etalon.Law, not a " +
                              py::str(law.get_type().attr("__name__")).cast<std::string>());
}

InertiaTensor inertia_of(const py::handle& J) {
  if (py::isinstance<InertiaTensor>(J)) return J.cast<InertiaTensor>();
  const Rows rows(J, "inertia", 3);
  if (rows.broadcast() || rows.count() != 3) throw std::invalid_argument("inertia must be a 3 x 3 matrix");
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) m.row(i) = rows.vector<3>(static_cast<std::size_t>(i)).transpose();
  return InertiaTensor(m);
}

// Law::evaluate over n rows, without Python in the loop (the GIL released); a refused row is
// std::invalid_argument naming it, the law's own message after.
py::dict evaluate(const py::handle& law_key, const LawGains& gains, const py::handle& J, const py::handle& lambda,
                  const py::handle& omega_x, const py::handle& program_lambda, const py::handle& program_omega,
                  const py::handle& program_eps, const py::handle& states, const py::handle& external) {
  const Law law = find_law(law_key);
  const InertiaTensor inertia = inertia_of(J);
  const Rows l(lambda, "lambda", 4), w(omega_x, "omega_x", 3), pl(program_lambda, "program_lambda", 4);
  const py::object zero3 = to_numpy(Eigen::Vector3d::Zero().eval());
  const Rows pw(program_omega.is_none() ? zero3 : program_omega, "program_omega", 3);
  const Rows pe(program_eps.is_none() ? zero3 : program_eps, "program_eps", 3);
  const Rows st(states.is_none() ? py::object(to_numpy(law.initial_states())) : states, "states", 2);
  const Rows m(external.is_none() ? zero3 : external, "external_torque", 3);
  const std::size_t n = common_rows({&l, &w, &pl, &pw, &pe, &st, &m},
                                    {"lambda", "omega_x", "program_lambda", "program_omega", "program_eps", "states",
                                     "external_torque"});
  py::array_t<double> torque = new_matrix(n, 3), eps = new_matrix(n, 3), rates = new_matrix(n, 2);
  double *u = torque.mutable_data(), *e = eps.mutable_data(), *r = rates.mutable_data();
  {
    py::gil_scoped_release free;
    for (std::size_t i = 0; i < n; ++i) {
      const ProgramSample program{from_vector4(pl.vector<4>(i)), pw.vector<3>(i), pe.vector<3>(i)};
      try {
        const LawOutput out = law.evaluate(from_vector4(l.vector<4>(i)), w.vector<3>(i), program, st.vector<2>(i), gains,
                                           inertia, m.vector<3>(i));
        for (int k = 0; k < 3; ++k) u[3 * i + k] = out.torque[k], e[3 * i + k] = out.eps_x[k];
        r[2 * i] = out.state_rate[0], r[2 * i + 1] = out.state_rate[1];
      } catch (const std::invalid_argument& x) {
        throw std::invalid_argument("row " + std::to_string(i) + ": " + x.what());
      } catch (const std::runtime_error& x) {
        throw std::runtime_error("row " + std::to_string(i) + ": " + x.what());
      }
    }
  }
  py::dict out;
  out["torque"] = torque;
  out["eps_x"] = eps;
  out["state_rate"] = rates;
  return out;
}

}  // namespace

void bind_laws(py::module_& m) {
  py::class_<Law>(m, "Law", "A law of the generated catalogue (etalon.law(key) or an entry of etalon.laws()).")
      .def_property_readonly("id", &Law::id)
      .def_property_readonly("equations", &Law::equations)
      .def_property_readonly("title", &Law::title)
      .def_property_readonly("reference_form", &Law::reference_form)
      .def_property_readonly("error_variable", [](const Law& l) { return to_string(l.error_variable()); })
      .def_property_readonly("gains", [](const Law& l) { return to_string(l.gain_structure()); })
      .def_property_readonly("states", &Law::state_count)
      .def_property_readonly("singular_at_180", &Law::singular_at_180)
      .def("record", &law_record, "The law's catalogue entry as a dict (as etalon.laws() lists it).")
      .def("__repr__", [](const Law& l) { return std::string("etalon.Law('") + l.id() + "', " + l.equations() + ")"; })
      .def(py::self == py::self);

  m.def("laws", [] {
    py::list list;
    for (const Law& law : Law::catalogue()) list.append(law_record(law));
    return list;
  }, "The generated catalogue, ordered by equation numbers: one dict per law with id, equations, title, "
     "reference_form, error_variable, gains (scalar, matrix or quaternion), states (0, or 2 for s, omega0), "
     "error_dimension, operations (of its kernel), singular_at_180 and inertial_error.");
  m.def("law", [](const std::string& key) { return Law::find(key); }, py::arg("key"),
        "The catalogue's law by id ('law_5_7_5_12') or equation numbers ('(5.7)-(5.12)'); ValueError naming the key "
        "and the ids otherwise.");

  py::class_<LawGains>(m, "Gains", "A law's gains of one structure: etalon.scalar_gains, matrix_gains or quaternion_gains.")
      .def_property_readonly("structure", [](const LawGains& g) { return to_string(g.structure()); })
      .def_property_readonly("packed", [](const LawGains& g) {
        return std::vector<double>(g.packed(), g.packed() + g.size());
      }, "The gains packed in the generated kernels' order.")
      .def("__repr__", [](const LawGains& g) { return "etalon.Gains(" + g.describe() + ")"; });
  m.def("scalar_gains", [](double p0, double q0) { return LawGains(ScalarGains(p0, q0)); }, py::arg("p0"), py::arg("q0"),
        "Scalar gains p0, q0 (both finite and > 0; ValueError naming the value otherwise).");
  m.def("matrix_gains", [](const py::handle& p0, const py::handle& p_v, const py::handle& q0, const py::handle& q_v) {
    return LawGains::matrix(vector_of<3>(p0, "p0"), vector_of<3>(p_v, "p_v"), vector_of<3>(q0, "q0"), vector_of<3>(q_v, "q_v"));
  }, py::arg("p0"), py::arg("p_v"), py::arg("q0"), py::arg("q_v"),
        "Matrix gains P0 = diag(p0) + K(p_v), Q0 = diag(q0) + K(q_v) of (1.1), (1.2): p0, q0 > 0.");
  m.def("quaternion_gains", [](const py::handle& p, const py::handle& q) {
    return LawGains::quaternion(vector_of<4>(p, "p"), vector_of<4>(q, "q"));
  }, py::arg("p"), py::arg("q"),
        "Quaternion gains p, q (scalar first) of (1.3), (1.4); ValueError unless asymptotically stable.");

  py::class_<InertiaTensor>(m, "Inertia", "A validated inertia tensor J (kg m^2).")
      .def(py::init([](const py::handle& J) { return inertia_of(J); }), py::arg("J"))
      .def_property_readonly("matrix", [](const InertiaTensor& J) { return to_numpy(J.matrix()); })
      .def_property_readonly("principal_moments", [](const InertiaTensor& J) { return to_numpy(J.principal_moments()); });

  m.def("evaluate", &evaluate, py::arg("law"), py::arg("gains"), py::arg("inertia"), py::arg("lambda_"),
        py::arg("omega_x"), py::arg("program_lambda"), py::arg("program_omega") = py::none(),
        py::arg("program_eps") = py::none(), py::arg("states") = py::none(), py::arg("external_torque") = py::none(),
        "The law's generated kernel over n rows: lambda_ (n x 4, scalar first, unit), omega_x (n x 3, rad/s), the "
        "program lambda, omega_Z, eps_Z (n x 4, n x 3, n x 3; zeros by default), the states s, omega0 (n x 2; the "
        "law's start by default) and the external torque M_X it compensates (n x 3; zeros). A 1-D array is one row for "
        "all n. Returns {'torque': U_X (n x 3, N m), 'eps_x': n x 3, 'state_rate': n x 2}. The loop runs in C++ "
        "without the GIL; a refused row is ValueError naming the row and the value.");

  py::class_<OnboardController>(m, "OnboardController",
                                "The sec. 5 controller at a finite rate. update() raises etalon.ControllerDivergence when "
                                "a state it integrates leaves its range; reset() starts it afresh.")
      .def(py::init([](const py::handle& law, const LawGains& gains, const py::handle& J, const py::handle& lambda0) {
             return OnboardController(find_law(law), gains, inertia_of(J), from_vector4(vector_of<4>(lambda0, "lambda0")));
           }),
           py::arg("law"), py::arg("gains"), py::arg("inertia"), py::arg("lambda0"))
      .def("update",
           [](OnboardController& c, double dt, const py::handle& omega_measured, const py::handle& program_lambda,
              const py::handle& program_omega, const py::handle& program_eps, const py::handle& M) {
             const auto zero_or = [](const py::handle& v, const char* what) {
               return v.is_none() ? Eigen::Vector3d::Zero().eval() : vector_of<3>(v, what);
             };
             const ProgramSample program{from_vector4(vector_of<4>(program_lambda, "program_lambda")),
                                         zero_or(program_omega, "program_omega"), zero_or(program_eps, "program_eps")};
             return to_numpy(c.update(dt, vector_of<3>(omega_measured, "omega_measured"), program,
                                      zero_or(M, "external_torque")));
           },
           py::arg("dt"), py::arg("omega_measured"), py::arg("program_lambda"), py::arg("program_omega") = py::none(),
           py::arg("program_eps") = py::none(), py::arg("external_torque") = py::none(),
           "One sample dt after the previous one: advances the attitude and states, returns U_X (N m) to hold over "
           "[t, t + dt).")
      .def("reset",
           [](OnboardController& c, const py::handle& attitude, const py::handle& rate) {
             c.reset(from_vector4(vector_of<4>(attitude, "attitude")), vector_of<3>(rate, "rate"));
           },
           py::arg("attitude"), py::arg("rate"), "Restart from an attitude fix and the measured rate (the states to their start).")
      .def_property_readonly("attitude", [](const OnboardController& c) { return to_numpy(to_vector4(c.lambda())); },
                             "The controller's attitude estimate lambda (scalar first).")
      .def_property_readonly("states", [](const OnboardController& c) { return to_numpy(c.states()); },
                             "The controller states s, omega0.");
}

}  // namespace etalon::python
