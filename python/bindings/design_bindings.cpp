// Design (sec. 3): gains from roots and from damping, the stability tests, the exact transients.
#include "python/bindings/bindings.hpp"
#include "python/bindings/python_values.hpp"

#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/gain_design.hpp"
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/design/quaternion_roots.hpp"
#include "etalon/runtime/design/quaternion_transient.hpp"
#include "etalon/runtime/design/stability.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/quaternion.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

namespace etalon::python {

namespace {

// The instants t, checked finite.
std::vector<double> instants(const py::handle& t) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(t);
  if (!a || a.ndim() > 1) throw std::invalid_argument("t must be a number or a 1-D array of times (s)");
  std::vector<double> v(a.data(), a.data() + a.size());
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("t has the time " + std::to_string(x) + ": not finite");
  return v;
}

// μ(t), μ̇(t) of any transient with mu_and_rate, at every instant (the GIL released).
template <class Transient>
py::tuple sampled(const Transient& transient, const py::handle& t) {
  const std::vector<double> times = instants(t);
  py::array_t<double> mu = new_matrix(times.size(), 4), rate = new_matrix(times.size(), 4);
  double *m = mu.mutable_data(), *r = rate.mutable_data();
  {
    py::gil_scoped_release free;
    for (std::size_t i = 0; i < times.size(); ++i) {
      Eigen::Vector4d x, x_dot;
      transient.mu_and_rate(times[i], x, x_dot);
      for (int k = 0; k < 4; ++k) m[4 * i + k] = x[k], r[4 * i + k] = x_dot[k];
    }
  }
  return py::make_tuple(mu, rate);
}


}  // namespace

void bind_design(py::module_& m) {
  m.def("gains_from_roots", [](const py::handle& z1, const py::handle& z2) {
    const QuaternionGainPair g = gains_from_roots(vector_of<4>(z1, "z1"), vector_of<4>(z2, "z2"));
    return py::make_tuple(to_numpy(g.p), to_numpy(g.q));
  }, py::arg("z1"), py::arg("z2"),
  "Modal design (sec. 3.2): the quaternion gains (p, q) whose equation (3.9) z^2 + p z + q = 0 has exactly the "
  "roots z1, z2 (scalar first). ValueError naming z1, z2 for non-finite or similar roots.");
  m.def("quaternion_roots", [](const py::handle& p, const py::handle& q) {
    const QuaternionRoots r = quaternion_roots(vector_of<4>(p, "p"), vector_of<4>(q, "q"));
    py::dict out;
    out["z1"] = to_numpy(r.z1);
    out["z2"] = to_numpy(r.z2);
    out["structure"] = to_string(r.structure);
    return out;
  }, py::arg("p"), py::arg("q"),
  "The roots of (3.9) for quaternion gains p, q, by (3.10)-(3.11): {'z1', 'z2' (scalar first), 'structure': "
  "'distinct', 'repeated' or 'sphere' (p, q real with p0^2 < 4 q0: a whole sphere of roots)}.");
  m.def("stability_tests", [](const py::handle& p_arg, const py::handle& q_arg) {
    const Eigen::Vector4d p = vector_of<4>(p_arg, "p"), q = vector_of<4>(q_arg, "q");
    const StabilityVerdict v = stability_tests(p, q);
    const CharacteristicQuartic k = characteristic_quartic(p, q);
    const HurwitzDeterminants d = hurwitz_determinants(k);
    py::dict out;
    out["roots"] = v.roots;
    out["routh_hurwitz"] = v.routh_hurwitz;
    out["sufficient_3_15"] = v.sufficient_3_15;
    out["quartic"] = py::make_tuple(k.k3, k.k2, k.k1, k.k0);
    out["hurwitz"] = py::make_tuple(d.d1, d.d2, d.d3, d.d4);
    return out;
  }, py::arg("p"), py::arg("q"),
  "Asymptotic stability of (1.7) with quaternion gains p, q three ways (sec. 3.2): 'roots' (z10 < 0 and z20 < 0), "
  "'routh_hurwitz' (the printed conditions after (3.14)), 'sufficient_3_15'; with the quartic's k3, k2, k1, k0 and "
  "the Hurwitz determinants D1..D4. An unstable pair is a verdict, not an error.");
  m.def("gains_from_damping", [](double zeta, double omega_n) {
    const ScalarGains g = gains_from_damping(zeta, omega_n);
    return py::make_tuple(g.p0(), g.q0());
  }, py::arg("zeta"), py::arg("omega_n"), "Scalar gains p0 = 2 zeta omega_n, q0 = omega_n^2 (zeta, omega_n > 0).");
  m.def("settling_time", [](double p0, double q0, double band) { return settling_time(ScalarGains(p0, q0), band); },
        py::arg("p0"), py::arg("q0"), py::arg("band"),
        "Canonical settling time (s) of mu'' + p0 mu' + q0 mu = 0 to the band (a fraction of |mu(0)|, 0 < band < 1).");

  m.def("scalar_transient", [](double p0, double q0, const py::handle& mu0, const py::handle& mu_dot0,
                               const py::handle& t) {
    return sampled(ScalarTransient(ScalarGains(p0, q0), vector_of<4>(mu0, "mu0"), vector_of<4>(mu_dot0, "mu_dot0")), t);
  }, py::arg("p0"), py::arg("q0"), py::arg("mu0"), py::arg("mu_dot0"), py::arg("t"),
  "The exact transient of mu'' + p0 mu' + q0 mu = 0 (sec. 3.1, (3.2)-(3.7)) per component: (mu, mu_dot), each "
  "len(t) x 4.");
  m.def("quaternion_transient", [](const py::handle& p, const py::handle& q, const py::handle& mu0,
                                   const py::handle& mu_dot0, const py::handle& t) {
    return sampled(QuaternionTransient(vector_of<4>(p, "p"), vector_of<4>(q, "q"), vector_of<4>(mu0, "mu0"),
                                       vector_of<4>(mu_dot0, "mu_dot0")), t);
  }, py::arg("p"), py::arg("q"), py::arg("mu0"), py::arg("mu_dot0"), py::arg("t"),
  "The exact transient of (1.7) mu'' + p mu' + q mu = 0 with quaternion gains ((3.8)): (mu, mu_dot), each len(t) x 4.");
  m.def("law_transient", [](const std::string& law_key, const LawGains& gains, const py::handle& lambda0,
                            const py::handle& omega_x0, const py::handle& program_lambda0, const py::handle& t,
                            const py::handle& program_omega0, const py::handle& program_eps0) {
    const Law law = Law::find(law_key);
    const auto zero_or = [](const py::handle& v, const char* what) {
      return v.is_none() ? Eigen::Vector3d::Zero().eval() : vector_of<3>(v, what);
    };
    const ProgramSample program{from_vector4(vector_of<4>(program_lambda0, "program_lambda0")),
                                zero_or(program_omega0, "program_omega0"), zero_or(program_eps0, "program_eps0")};
    const TransientStart start = transient_start(law, gains, from_vector4(vector_of<4>(lambda0, "lambda0")),
                                                 vector_of<3>(omega_x0, "omega_x0"), program);
    return sampled(LawTransient(law, gains, start), t);
  }, py::arg("law"), py::arg("gains"), py::arg("lambda0"), py::arg("omega_x0"), py::arg("program_lambda0"),
  py::arg("t"), py::arg("program_omega0") = py::none(), py::arg("program_eps0") = py::none(),
  "The exact solution of the law's reference form from the start (lambda0, omega_x0) against the program sample "
  "at t = 0 (its error variable by the generated error kernel, (3.7)): (mu, mu_dot), each len(t) x 4 (the fourth "
  "component 0 for the vector forms (1.1), (1.2)). These are the ref0..ref3 columns of etalon.fly().");
}

}  // namespace etalon::python
