#include "symbolic/derivation.hpp"

#include "symbolic/closed_loop_proof.hpp"

#include "symbolic/unit_sphere.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::symbol;

namespace {

// Inverse of the control matrix A as D·adj(P)/det(P), P = D·A with D the lcm of the entries'
// denominators (powers of s, of ν0 for Θ), det and cofactors reduced on the unit spheres:
// polynomial work only, no rational gcds.
GiNaC::matrix inverse_on_spheres(const GiNaC::matrix& A, const ControlledBody& b) {
  const auto constraints = b.unit_constraints();
  const unsigned n = A.rows();
  ex D = 1;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) D = GiNaC::lcm(D, GiNaC::normal(A(i, j)).denom());
  GiNaC::matrix P(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) P(i, j) = GiNaC::normal(A(i, j) * D);
  const ex det = reduce_modulo(P.determinant(), constraints);
  if (det.is_zero()) throw DerivationFailure("the control matrix is singular on the unit spheres");
  GiNaC::matrix inv(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      GiNaC::matrix minor(n - 1, n - 1);
      for (unsigned r = 0, mr = 0; r < n; ++r) {
        if (r == j) continue;
        for (unsigned c = 0, mc = 0; c < n; ++c)
          if (c != i) minor(mr, mc++) = P(r, c);
        ++mr;
      }
      const ex cof = ((i + j) % 2 ? -1 : 1) * minor.determinant();
      inv(i, j) = D * reduce_modulo(cof, constraints) / det;
    }
  return inv;
}

}  // namespace

DerivedControl derive_control(const ControlledBody& b, const ReferenceForm& form) {
  const auto start = std::chrono::steady_clock::now();
  DerivedControl d;
  const auto states = b.state_symbols();
  const std::vector<ex> x = form.homogeneous_variable(b);

  // (2.21): d‖N‖/dt − ω0 ‖N‖ = 0 is linear in the unknown ṡ (N = 1 + μ).
  const symbol S("S"), W("W");
  if (!states.empty()) {
    const Quat N{x[0] + 1, {{x[1], x[2], x[3]}}};
    const VectorField field = closed_loop_field(b, Vec3{}, {S, 0});
    const ex eq = time_derivative(norm(N), field) - b.omega0 * norm(N);
    const ex coeff = eq.diff(S);
    if (!coeff.diff(S).is_zero()) throw DerivationFailure("(2.21) is not linear in s_dot");
    d.state_rates.push_back(simplify_on_spheres(-eq.subs(S == 0) / coeff, b));
  }

  // (2.9) into Euler's equations with ε unknown; for the regular laws ω0's rate W is unknown too.
  const symbol e1("e1"), e2("e2"), e3("e3");
  const Vec3 eps{{e1, e2, e3}};
  const Vec3 torque =
      symmetric_times(b.J, eps) + cross(b.omega_x, symmetric_times(b.J, b.omega_x)) - b.M;
  const Vec3 omega_dot = b.angular_acceleration(torque);
  std::vector<ex> rates = d.state_rates;
  std::vector<symbol> u;
  if (!states.empty()) rates.push_back(W), u.push_back(W);
  for (const symbol& e : {e1, e2, e3}) u.push_back(e);
  const VectorField field = closed_loop_field(b, omega_dot, rates);
  std::vector<ex> x_dot, x_ddot;
  for (const ex& xi : x) x_dot.push_back(time_derivative(xi, field));
  for (const ex& xi : x_dot) x_ddot.push_back(time_derivative(xi, field));
  const std::vector<ex> R = form.residual(x, x_dot, x_ddot, b);

  const unsigned n = static_cast<unsigned>(u.size());
  if (R.size() != n)
    throw DerivationFailure(form.number() + " has " + std::to_string(R.size()) +
                            " equations for " + std::to_string(n) + " unknown controls");
  GiNaC::matrix A(n, n), rhs(n, 1);
  GiNaC::exmap zero;
  for (const auto& ui : u) zero[ui] = 0;
  for (unsigned i = 0; i < n; ++i) {
    const ex Ri = GiNaC::expand(R[i]);
    for (unsigned j = 0; j < n; ++j) {
      const ex a = Ri.coeff(u[j], 1);
      bool has_control = Ri.degree(u[j]) > 1;
      for (const auto& uk : u) has_control = has_control || a.has(uk);
      if (has_control) throw DerivationFailure("the reference form's residual is not affine in the control");
      A(i, j) = simplify_on_spheres(a, b);
    }
    rhs(i, 0) = simplify_on_spheres(-Ri.subs(zero), b);
  }
  const GiNaC::matrix A_inv = inverse_on_spheres(A, b);
  std::vector<ex> sol(n);
  for (unsigned i = 0; i < n; ++i) {
    ex acc = 0;
    for (unsigned j = 0; j < n; ++j) acc += A_inv(i, j) * rhs(j, 0);
    sol[i] = simplify_on_spheres(acc, b);
  }
  const unsigned k = n - 3;   // ε_X follows ω̇0 when there is one
  if (k == 1) d.state_rates.push_back(sol[0]);
  for (int i = 0; i < 3; ++i) d.eps_x[i] = sol[k + i];
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace etalon::symbolic
