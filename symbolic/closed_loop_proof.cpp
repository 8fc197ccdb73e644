#include "symbolic/closed_loop_proof.hpp"

#include "symbolic/error_coordinates.hpp"
#include "symbolic/unit_sphere.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

namespace etalon::symbolic {
using GiNaC::ex_to;
using GiNaC::symbol;

ex simplify_on_spheres(const ex& e, const ControlledBody& body) {
  return simplify_on_spheres(e, body.unit_constraints());
}

ex simplify_on_spheres(const ex& e, const std::vector<std::pair<GiNaC::symbol, ex>>& c) {
  const ex nd = GiNaC::normal(e).numer_denom();
  return GiNaC::normal(reduce_modulo(nd.op(0), c) / reduce_modulo(nd.op(1), c));
}

namespace {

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
  if (!rep.euler_gives_eps) rep.nonzero_components.push_back("(L1) omega_dot - eps_x");
  rep.anchors = algebra_anchors();
  for (const auto& a : rep.anchors)
    if (!a.holds) rep.nonzero_components.push_back("anchor: " + a.name);

  // The algebraic path, in error coordinates (error_coordinates.hpp): the lemmas, the law's ν* and
  // rate-error steps and its ε_X = program share + stabilizing part, then the form's residual.
  rep.lemmas = prove_error_lemmas(b);
  bool algebraic = rep.euler_gives_eps;
  for (const auto& l : rep.lemmas)
    if (!l.holds) algebraic = false, rep.nonzero_components.push_back(l.name + " " + l.variant);
  const auto spheres = b.unit_constraints();
  const ErrorCoordinates ec(b);
  const std::vector<std::string> round_trip = ec.round_trip_failures();
  rep.coordinates_round_trip = round_trip.empty();
  for (const auto& f : round_trip) algebraic = false, rep.nonzero_components.push_back("round trip " + f);
  {
    const Quat nu = conj(b.lambda_p) * b.lambda;
    const Vec3 rate = inertial_error(form.error_variable())
                          ? b.omega_x - b.omega_z
                          : b.omega_x - rotate_by_conjugate(nu, b.omega_z);
    for (int i = 0; i < 4; ++i)
      if (!vanishes_on(prog.flatten(out.nu_star[i]) - nu[i], spheres))
        algebraic = false, rep.nonzero_components.push_back("nu_star step " + std::to_string(i));
    for (int i = 0; i < 3; ++i)
      if (!vanishes_on(prog.flatten(out.rate_error[i]) - rate[i], spheres))
        algebraic = false, rep.nonzero_components.push_back("rate_error step " + std::to_string(i));
    if (out.nu || out.rate_error_xi) {
      if (!inertial_error(form.error_variable()))
        throw std::logic_error(law.id() + ": inertial-axes error steps in a Delta law");
      const Quat nu_xi = b.lambda * conj(b.lambda_p);
      const Vec3 rate_xi = (b.lambda * Quat::from_vector(b.omega_x - b.omega_z) * conj(b.lambda)).v;
      for (int i = 0; out.nu && i < 4; ++i)
        if (!vanishes_on(prog.flatten((*out.nu)[i]) - nu_xi[i], spheres))
          algebraic = false, rep.nonzero_components.push_back("nu step " + std::to_string(i));
      for (int i = 0; out.rate_error_xi && i < 3; ++i)
        if (!vanishes_on(prog.flatten((*out.rate_error_xi)[i]) - rate_xi[i], spheres))
          algebraic = false, rep.nonzero_components.push_back("rate_error_xi step " + std::to_string(i));
    }
    GiNaC::lst stab{out.stabilizing[0], out.stabilizing[1], out.stabilizing[2]};
    const Vec3 share = form.program_acceleration(b);
    for (int i = 0; i < 3; ++i)
      if (!vanishes_on(prog.flatten_except(out.eps_x[i], stab) - out.stabilizing[i] - share[i], spheres))
        algebraic = false, rep.nonzero_components.push_back("eps_x - program share - stabilizing " +
                                                            std::to_string(i));
  }
  const LawInErrorCoordinates law_e = in_error_coordinates(out, prog, ec);
  Vec3 control;
  if (out.control) {
    // The stabilizing acceleration is (2.5)/(2.6) of the named control, in body coordinates with
    // the control kept as its step symbols; then the loop closes on that control.
    GiNaC::lst keep;
    for (int i = 0; i < 3; ++i) keep.append((*out.control)[i]);
    const Vec3& u = *out.control;
    const Vec3& rate = out.rate_error;
    const Vec3 linked = inertial_error(form.error_variable())
                            ? rotate_by_conjugate(b.lambda, u) - cross(b.omega_x, rate)   // (2.5)
                            : u + cross(b.omega_x, rate);                                   // (2.6)
    for (int i = 0; i < 3; ++i)
      if (!vanishes_on(prog.flatten_except(out.stabilizing[i] - linked[i], keep), spheres))
        algebraic = false, rep.nonzero_components.push_back("stabilizing - (2.5)/(2.6) of the control " +
                                                            std::to_string(i));
    for (int i = 0; i < 3; ++i) control[i] = in_error_coordinates(u[i], out, prog, ec);
  } else {
    control = ec.control(law_e.stabilizing);
  }
  // The field (L2), (L3) moves n, d and the states, not the body's other quaternion (λ for δ, λ° for
  // Δ): there d/dt(‖·‖²) = 0, so reducing the control and the state rates modulo that quaternion's
  // unit norm changes x, ẋ, ẍ and the residual only by multiples of ‖·‖² − 1 — the same residual on
  // the spheres, without carrying the δ laws' rotations λ∘…∘λ̄ (degree 8 in λ) through the
  // differentiation.
  std::vector<ex> state_rates_e;
  for (int i = 0; i < 3; ++i) control[i] = ec.reduce_on_fixed_sphere(control[i]);
  for (const ex& r : law_e.state_rates) state_rates_e.push_back(ec.reduce_on_fixed_sphere(r));
  const VectorField field_e = ec.field(control, state_rates_e);
  const std::vector<ex> xe = form.homogeneous_variable(ec.n(), b.s);
  std::vector<ex> xe_dot, xe_ddot;
  for (const ex& xi : xe) xe_dot.push_back(time_derivative(xi, field_e));
  for (const ex& xi : xe_dot) xe_ddot.push_back(time_derivative(xi, field_e));
  const std::vector<ex> Re = form.residual(xe, xe_dot, xe_ddot, b);
  const std::string var = to_string(law.shape().variable) + "_";
  bool residual_zero = true;
  for (std::size_t i = 0; i < Re.size(); ++i)
    if (!vanishes_on(Re[i], ec.constraints()))
      residual_zero = false, rep.nonzero_components.push_back(var + std::to_string(i));
  rep.residual_reduces_to_zero = algebraic && residual_zero;

  // The witness path, in body coordinates and independent of the lemmas: the form's variable
  // differentiated twice along the true closed loop, ω̇_X from Euler's equations with the law's
  // torque (as symbols W, then their values), evaluated exactly at random rational points.
  // ω̇_X = P_i / Q over the common denominator Q (1 when Euler's equations cancel, det J otherwise).
  std::array<ex, 3> P;
  ex Q = 1;
  for (int i = 0; i < 3; ++i) Q = GiNaC::lcm(Q, GiNaC::normal(omega_dot_eps[i]).denom());
  for (int i = 0; i < 3; ++i) P[i] = prog.flatten(GiNaC::normal(omega_dot_eps[i] * Q));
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

  RationalSampler sampler(seed);
  rep.witness_points = witness_points;
  for (int k = 0; k < witness_points; ++k) {
    GiNaC::exmap point = witness_point(b, sampler);
    const GiNaC::numeric q = exact_value(Q, point);
    for (int j = 0; j < 3; ++j) point[W[j]] = exact_value(P[j], point) / q;
    bool zero = true;
    for (int i = 0; i < dim; ++i) {
      // R[i].subs(point), evaluated once per shared subexpression (unit_sphere.hpp).
      GiNaC::numeric v;
      try {
        v = exact_value(R[i], point);
      } catch (const GiNaC::pole_error&) {   // a vanishing denominator, as from subs
        throw;
      } catch (const std::logic_error&) {
        throw std::logic_error("witness left a symbol in the residual of " + law.id());
      }
      zero = zero && v.is_zero();
    }
    if (!zero) ++rep.witness_nonzero;
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

}  // namespace etalon::symbolic
