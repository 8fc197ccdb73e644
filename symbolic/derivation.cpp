#include "symbolic/derivation.hpp"

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/error_coordinates.hpp"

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
GiNaC::matrix inverse_on_spheres(const GiNaC::matrix& A,
                                 const std::vector<std::pair<symbol, ex>>& constraints) {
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
  const ErrorCoordinates ec(b);
  const auto constraints = ec.constraints();
  d.to_body = ec.to_body();
  const bool regular = !b.state_symbols().empty();
  const std::vector<ex> x = form.homogeneous_variable(ec.n(), b.s);
  const symbol S("S"), W("W"), u1("u1"), u2("u2"), u3("u3");
  const Vec3 u{{u1, u2, u3}};

  // (2.21): d‖N‖/dt − ω0 ‖N‖ = 0 is linear in the unknown ṡ (N = 1 + μ).
  if (regular) {
    const Quat N{x[0] + 1, {{x[1], x[2], x[3]}}};
    const VectorField field = ec.field(Vec3{}, {S, 0});
    const ex eq = time_derivative(norm(N), field) - b.omega0 * norm(N);
    const ex coeff = eq.diff(S);
    if (!coeff.diff(S).is_zero()) throw DerivationFailure("(2.21) is not linear in s_dot");
    d.state_rates.push_back(simplify_on_spheres(-eq.subs(S == 0) / coeff, constraints));
  }

  // The control: u of (L3) and, for the regular laws, ω0's rate W, from the form's residual.
  std::vector<ex> rates = d.state_rates;
  std::vector<symbol> unknowns;
  if (regular) rates.push_back(W), unknowns.push_back(W);
  for (const symbol& e : {u1, u2, u3}) unknowns.push_back(e);
  const VectorField field = ec.field(u, rates);
  std::vector<ex> x_dot, x_ddot;
  for (const ex& xi : x) x_dot.push_back(time_derivative(xi, field));
  for (const ex& xi : x_dot) x_ddot.push_back(time_derivative(xi, field));
  const std::vector<ex> R = form.residual(x, x_dot, x_ddot, b);

  const unsigned n = static_cast<unsigned>(unknowns.size());
  if (R.size() != n)
    throw DerivationFailure(form.number() + " has " + std::to_string(R.size()) +
                            " equations for " + std::to_string(n) + " unknown controls");
  GiNaC::matrix A(n, n), rhs(n, 1);
  GiNaC::exmap zero;
  for (const auto& ui : unknowns) zero[ui] = 0;
  for (unsigned i = 0; i < n; ++i) {
    const ex Ri = GiNaC::expand(R[i]);
    for (unsigned j = 0; j < n; ++j) {
      const ex a = Ri.coeff(unknowns[j], 1);
      bool has_control = Ri.degree(unknowns[j]) > 1;
      for (const auto& uk : unknowns) has_control = has_control || a.has(uk);
      if (has_control) throw DerivationFailure("the reference form's residual is not affine in the control");
      A(i, j) = simplify_on_spheres(a, constraints);
    }
    rhs(i, 0) = simplify_on_spheres(-Ri.subs(zero), constraints);
  }
  const GiNaC::matrix A_inv = inverse_on_spheres(A, constraints);
  std::vector<ex> sol(n);
  for (unsigned i = 0; i < n; ++i) {
    ex acc = 0;
    for (unsigned j = 0; j < n; ++j) acc += A_inv(i, j) * rhs(j, 0);
    sol[i] = simplify_on_spheres(acc, constraints);
  }
  const unsigned k = n - 3;   // u follows ω̇0 when there is one
  if (k == 1) d.state_rates.push_back(sol[0]);
  for (int i = 0; i < 3; ++i) d.control[i] = sol[k + i];
  // (2.5)/(2.6) and (2.7)/(2.8): the stabilizing and the total acceleration.
  d.stabilizing = ec.stabilizing(d.control);
  const Vec3 share = form.program_acceleration(b, ec.nu_star());
  for (int i = 0; i < 3; ++i) {
    d.stabilizing[i] = simplify_on_spheres(d.stabilizing[i], constraints);
    d.eps_x[i] = simplify_on_spheres(share[i] + d.stabilizing[i], constraints);
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace etalon::symbolic
