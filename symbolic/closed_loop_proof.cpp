#include "symbolic/closed_loop_proof.hpp"

#include "symbolic/unit_sphere.hpp"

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

// Random exact values for every input: λ, λ° rational points of S³, a positive definite J.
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
  m[b.s] = r.uniform(1, 3);
  m[b.omega0] = r.uniform(-2, 2);
  m[b.p0] = r.uniform(1, 4);
  m[b.q0] = r.uniform(1, 4);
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

  ControlledBody b;
  Program prog(mutations);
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
  Vec3 omega_dot;
  for (int i = 0; i < 3; ++i) omega_dot[i] = prog.flatten(omega_dot_eps[i]);

  const VectorField field =
      closed_loop_field(b, omega_dot, prog.flatten(out.s_dot), prog.flatten(out.omega0_dot));
  const Quat N = form.variable(b);
  const Quat N_dot = time_derivative(N, field);
  const Quat N_ddot = time_derivative(N_dot, field);
  const Quat R = form.residual(N, N_dot, N_ddot, law.p(b), law.q(b));

  const std::string var = form.kind() == ReferenceForm::Kind::form_1_3 ? "N_" : "N*_";
  const auto constraints = b.unit_constraints();
  rep.residual_reduces_to_zero = true;
  for (int i = 0; i < 4; ++i) {
    const ex numerator = GiNaC::normal(R[i]).numer();
    if (!reduce_modulo(numerator, constraints).is_zero()) {
      rep.residual_reduces_to_zero = false;
      rep.nonzero_components.push_back(var + std::to_string(i));
    }
  }

  RationalSampler sampler(seed);
  rep.witness_points = witness_points;
  for (int k = 0; k < witness_points; ++k) {
    const GiNaC::exmap point = witness_point(b, sampler);
    bool zero = true;
    for (int i = 0; i < 4; ++i) {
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
