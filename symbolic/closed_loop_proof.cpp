#include "symbolic/closed_loop_proof.hpp"

#include "symbolic/unit_sphere.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::ex_to;
using GiNaC::symbol;

ex simplify_on_spheres(const ex& e, const ControlledBody& body) {
  const ex nd = GiNaC::normal(e).numer_denom();
  const auto c = body.unit_constraints();
  return GiNaC::normal(reduce_modulo(nd.op(0), c) / reduce_modulo(nd.op(1), c));
}

namespace {

// A numerator of e, by clearing the denominators of its expanded terms (their lcm is a product of
// powers of s and, for a torque that breaks Euler's cancellation, det J): zero exactly when e is,
// without the large rational gcd that normal() would compute for a residual that does not vanish.
ex numerator_of(const ex& e) {
  const ex x = GiNaC::expand(e);
  ex L = 1;
  auto add_term = [&](const ex& t) { L = GiNaC::lcm(L, t.denom()); };
  if (GiNaC::is_a<GiNaC::add>(x))
    for (const auto& t : x) add_term(t);
  else
    add_term(x);
  const ex n = GiNaC::expand(x * L);
  return n.denom().is_equal(1) ? n : GiNaC::normal(e).numer();
}

// Random exact values for every input: λ, λ° rational points of S³, a positive definite J, positive
// diagonal gains; no value an integer (RationalSampler).
GiNaC::exmap witness_point(const ControlledBody& b, RationalSampler& r) {
  GiNaC::exmap m;
  auto put_quat = [&](const Quat& q) {
    const auto u = r.unit_quaternion();
    for (int i = 0; i < 4; ++i) m[q[i]] = u[i];
  };
  auto put_vec = [&](const Vec3& v, int lo, int hi) {
    for (int i = 0; i < 3; ++i) m[v[i]] = r.uniform(lo, hi);
  };
  put_quat(b.lambda);
  put_quat(b.lambda_p);
  put_vec(b.omega_x, -2, 2);
  put_vec(b.omega_z, -2, 2);
  put_vec(b.eps_z, -2, 2);
  put_vec(b.M, -2, 2);
  for (const auto& st : b.state_symbols()) m[st] = ex(st).is_equal(b.s) ? r.uniform(1, 3) : r.uniform(-2, 2);
  // Positive diagonal parts, free vector parts; the identity holds for any gains.
  const auto gains = b.gain_symbols();
  for (const auto& g : gains) m[g] = r.uniform(-2, 2);
  for (const ex& g : {b.p0, b.q0, b.P0[0], b.P0[1], b.P0[2], b.Q0[0], b.Q0[1], b.Q0[2]})
    if (GiNaC::is_a<symbol>(g)) m[g] = r.uniform(1, 4);
  for (int i = 0; i < 3; ++i) m[b.J[i]] = r.uniform(10, 20);   // diagonally dominant: det J > 0
  for (int i = 3; i < 6; ++i) m[b.J[i]] = r.uniform(-2, 2);
  return m;
}

}  // namespace

ProofReport prove_closed_loop(const Law& law, const std::vector<Mutation>& mutations,
                              int witness_points, unsigned seed) {
  const auto start = std::chrono::steady_clock::now();
  ProofReport rep;
  rep.law_id = law.id();
  rep.equations = law.equations();
  const ReferenceForm form = law.reference_form();
  rep.reference_form = form.number();

  ControlledBody b(law.shape());
  Program prog(mutations, b);
  const LawOutputs out = law.build(b, prog);
  if (const auto unused = prog.unused_mutations(); !unused.empty())
    throw std::invalid_argument("mutation names no step of " + law.id() + ": " + unused.front());

  // L1: the law's torque (5.6)/(5.12) in Euler's equations, ε_X kept as its symbols.
  GiNaC::lst eps_syms{out.eps_x[0], out.eps_x[1], out.eps_x[2]};
  Vec3 torque;
  for (int i = 0; i < 3; ++i) torque[i] = prog.flatten_except(out.torque[i], eps_syms);
  const Vec3 omega_dot_eps = b.angular_acceleration(torque);
  rep.euler_gives_eps = true;
  for (int i = 0; i < 3; ++i)
    rep.euler_gives_eps = rep.euler_gives_eps && (omega_dot_eps[i] - out.eps_x[i]).is_zero();
  // ω̇_X = P_i / Q over the common denominator Q (1 when Euler's equations cancel, det J otherwise).
  std::array<ex, 3> P;
  ex Q = 1;
  for (int i = 0; i < 3; ++i) Q = GiNaC::lcm(Q, GiNaC::normal(omega_dot_eps[i]).denom());
  for (int i = 0; i < 3; ++i) P[i] = prog.flatten(GiNaC::normal(omega_dot_eps[i] * Q));

  // N is differentiated with ω̇_X as symbols W: the residual is affine in them.
  const GiNaC::symbol W1("W1"), W2("W2"), W3("W3");
  const Vec3 W{{W1, W2, W3}};
  std::vector<ex> state_rates;
  for (const ex& r : out.state_rates) state_rates.push_back(prog.flatten(r));
  const VectorField field = closed_loop_field(b, W, state_rates);
  const std::vector<ex> x = form.homogeneous_variable(b);
  std::vector<ex> x_dot, x_ddot;
  for (const ex& xi : x) x_dot.push_back(time_derivative(xi, field));
  for (const ex& xi : x_dot) x_ddot.push_back(time_derivative(xi, field));
  const std::vector<ex> R = form.residual(x, x_dot, x_ddot, b);
  const int dim = static_cast<int>(R.size());

  const std::string var = to_string(law.shape().variable) + "_";
  const auto constraints = b.unit_constraints();
  // When Euler's equations do not cancel (Q ≠ 1) the symbolic J makes the numerator huge. A remainder
  // that is non-zero for one rational J is non-zero for symbolic J, so try a fixed J first; only a
  // zero there falls through to the full symbolic reduction.
  GiNaC::exmap fixed_J;
  if (!Q.is_equal(1)) {
    const int values[6] = {13, 11, 7, 2, -1, 3};
    for (int i = 0; i < 6; ++i) fixed_J[b.J[i]] = values[i];
  }
  auto remainder = [&](const ex& Ri, const GiNaC::exmap& J) {
    // Q·R with Q·ω̇ = P substituted: polynomial up to powers of s.
    ex QR = GiNaC::expand(Ri.subs(GiNaC::lst{W1 == 0, W2 == 0, W3 == 0}) * Q.subs(J));
    for (int j = 0; j < 3; ++j) QR += GiNaC::expand(Ri.coeff(W[j], 1) * P[j].subs(J));
    return reduce_modulo(numerator_of(QR.subs(J)), constraints);
  };
  rep.residual_reduces_to_zero = true;
  for (int i = 0; i < dim; ++i) {
    const ex Ri = GiNaC::expand(R[i]);
    for (const auto& w : W.c)
      if (Ri.degree(w) > 1) throw std::logic_error("residual is not affine in the body acceleration");
    const bool zero = (fixed_J.empty() || remainder(Ri, fixed_J).is_zero()) &&
                      remainder(Ri, GiNaC::exmap{}).is_zero();
    if (!zero) {
      rep.residual_reduces_to_zero = false;
      rep.nonzero_components.push_back(var + std::to_string(i));
    }
  }

  RationalSampler sampler(seed);
  rep.witness_points = witness_points;
  for (int k = 0; k < witness_points; ++k) {
    GiNaC::exmap point = witness_point(b, sampler);
    const ex q = Q.subs(point);
    for (int j = 0; j < 3; ++j) point[W[j]] = P[j].subs(point) / q;
    bool zero = true;
    for (int i = 0; i < dim; ++i) {
      const ex v = R[i].subs(point);
      if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw std::logic_error("witness left a symbol in the residual of " + law.id());
      zero = zero && v.is_zero();
    }
    if (!zero) ++rep.witness_nonzero;
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace etalon::symbolic
