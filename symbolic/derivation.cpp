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

// Inverse of the control matrix A (entries polynomial over powers of s) as D·adj(P)/det(P), P = D·A,
// with det and cofactors reduced on the unit spheres: polynomial work only, no rational gcds.
GiNaC::matrix inverse_on_spheres(const GiNaC::matrix& A, const ControlledBody& b) {
  const auto constraints = b.unit_constraints();
  const unsigned n = A.rows();
  int k = 0;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      const ex den = GiNaC::normal(A(i, j)).denom();
      if (!GiNaC::is_a<GiNaC::numeric>(den.subs(b.s == 1)))
        throw std::logic_error("control matrix has a denominator other than a power of s");
      k = std::max(k, den.degree(b.s));
    }
  const ex D = GiNaC::pow(b.s, k);
  GiNaC::matrix P(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) P(i, j) = GiNaC::normal(A(i, j) * D);
  const ex det = reduce_modulo(P.determinant(), constraints);
  if (det.is_zero()) throw std::logic_error("control matrix is singular on the unit spheres");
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

DerivedControl derive_control(const ControlledBody& b, const ReferenceForm& form, const Quat& p,
                              const Quat& q) {
  const auto start = std::chrono::steady_clock::now();
  DerivedControl d;
  const Quat N = form.variable(b);

  // (2.21): d‖N‖/dt − ω0 ‖N‖ = 0 is linear in the unknown ṡ.
  const symbol S("S");
  {
    const VectorField field = closed_loop_field(b, Vec3{}, S, 0);
    const ex eq = time_derivative(norm(N), field) - b.omega0 * norm(N);
    const ex coeff = eq.diff(S);
    if (!coeff.diff(S).is_zero()) throw std::logic_error("(2.21) is not linear in s_dot");
    d.s_dot = simplify_on_spheres(-eq.subs(S == 0) / coeff, b);
  }

  // (2.9) into Euler's equations with ε unknown; ω0's rate unknown.
  const symbol W("W"), e1("e1"), e2("e2"), e3("e3");
  const Vec3 eps{{e1, e2, e3}};
  const Vec3 torque =
      symmetric_times(b.J, eps) + cross(b.omega_x, symmetric_times(b.J, b.omega_x)) - b.M;
  const Vec3 omega_dot = b.angular_acceleration(torque);
  const VectorField field = closed_loop_field(b, omega_dot, d.s_dot, W);
  const Quat N_dot = time_derivative(N, field);
  const Quat R = form.residual(N, N_dot, time_derivative(N_dot, field), p, q);

  const std::vector<symbol> u{W, e1, e2, e3};
  GiNaC::matrix A(4, 4), rhs(4, 1);
  GiNaC::exmap zero;
  for (const auto& ui : u) zero[ui] = 0;
  for (int i = 0; i < 4; ++i) {
    const ex Ri = GiNaC::expand(R[i]);
    for (int j = 0; j < 4; ++j) {
      const ex a = Ri.coeff(u[j], 1);
      if (Ri.degree(u[j]) > 1 || a.has(W) || a.has(e1) || a.has(e2) || a.has(e3))
        throw std::logic_error("reference form residual is not affine in the control");
      A(i, j) = simplify_on_spheres(a, b);
    }
    rhs(i, 0) = simplify_on_spheres(-Ri.subs(zero), b);
  }
  const GiNaC::matrix A_inv = inverse_on_spheres(A, b);
  std::array<ex, 4> sol;
  for (int i = 0; i < 4; ++i) {
    ex acc = 0;
    for (int j = 0; j < 4; ++j) acc += A_inv(i, j) * rhs(j, 0);
    sol[i] = simplify_on_spheres(acc, b);
  }
  d.omega0_dot = sol[0];
  for (int i = 0; i < 3; ++i) d.eps_x[i] = sol[i + 1];
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace etalon::symbolic
