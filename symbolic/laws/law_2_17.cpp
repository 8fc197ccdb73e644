// (2.17): the regular quaternion-gain law, δ variant — the four-dimensional acceleration
// δE_X = −2Λ⁻¹∘q∘(Λ − λ°) − Λ⁻¹∘p∘Λ∘δΩ_X + ½(|δω|² − ω0²) − ω0 δω_X − ω_X × δω_X with Λ = λ/s,
// split into the rate of ω0 (scalar part) and δε_X (vector part) the way (2.22)+(2.23) come from
// (2.18); the paper prints no such split for (2.17). Rate error δω_X = ω_X − ω_Z° (column
// difference); claimed closed loop: reference form (1.3), N̈ + p∘Ṅ + q∘(N − 1) = 0, N = ν/s, with
// general quaternion gains p, q. At p_v = q_v = 0 it is (5.1)-(5.6).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

// ν = λ∘λ̄° and δω_ξ = λ∘δω_X∘λ̄, the quantities (2.15) is printed in, as steps of `prog` (defined
// by the first print that needs them, so its printed form reads in them).
std::pair<Quat, Vec3> inertial_error(const ControlledBody& b, Program& prog, const Vec3& rate_error) {
  for (const Step& s : prog.steps())
    if (s.name == "nu") return {Quat{s.lhs[0], {{s.lhs[1], s.lhs[2], s.lhs[3]}}}, prog.vec("delta_omega_xi")};
  const Quat nu = prog.define("nu", "(2.15)", b.lambda * conj(b.lambda_p));
  const Vec3 r_xi = prog.define("delta_omega_xi", "(2.15)", (b.lambda * Quat::from_vector(rate_error) * conj(b.lambda)).v);
  return {nu, r_xi};
}

class Law_2_17 final : public Law {
 public:
  std::string equations() const override { return "(2.17)"; }
  std::string title() const override {
    return "regular quaternion algorithm, quaternion gains, delta variant (error in inertial axes)";
  }
  LawShape shape() const override { return {ErrorVariable::N, GainStructure::quaternion}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.2) ν* = λ̄°∘λ, δω_X = ω_X − ω_Z°
    const Quat nu = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    // ṡ = −½ ω0 s, as in (2.22), (2.24)
    const ex s_dot = prog.define("s_dot", "(2.17)", -half * b.omega0 * b.s);
    // (2.17) Λ⁻¹∘p∘Λ = λ̄∘p∘λ and Λ⁻¹∘q∘Λ = λ̄∘q∘λ: the gains' vector parts in body axes
    const Vec3 p_v = prog.define("p_v_in_body", "(2.17)", rotate_by_conjugate(b.lambda, b.p.v));
    const Vec3 q_v = prog.define("q_v_in_body", "(2.17)", rotate_by_conjugate(b.lambda, b.q.v));
    // (2.17) with (2.28): Λ⁻¹∘q∘(Λ − λ°) = (λ̄∘q∘λ)∘(1 − s ν̄*), since λ̄∘λ° = ν̄*
    const Quat inverse_error = prog.define("inverse_error", "(2.28)",
                                           Quat::from_scalar(1) - b.s * conj(nu));
    const Quat position_term = prog.define("position_term", "(2.17)",
                                           Quat{b.q.w, q_v} * inverse_error);
    // (2.17) the rate term (λ̄∘p∘λ)∘δΩ_X, δΩ_X = ω0 + δω_X
    const Quat rate_term = prog.define("rate_term", "(2.17)", Quat{b.p.w, p_v} * Quat{b.omega0, d_omega});
    const ex norm_term = prog.define("norm_term", "(2.17)",
                                     dot(d_omega, d_omega) - b.omega0 * b.omega0);
    // ω̇0: the scalar part of (2.17)
    const ex omega0_dot = prog.define("omega0_dot", "(2.17)",
                                      -2 * position_term.w - rate_term.w + half * norm_term);
    // δε_X: the vector part of (2.17)
    const Vec3 d_eps = prog.define("delta_eps", "(2.17)",
                                   ex(-2) * position_term.v - rate_term.v - b.omega0 * d_omega -
                                       cross(b.omega_x, d_omega));
    // (2.7) ε_X = ε_Z° + δε_X
    const Vec3 eps_x = prog.define("eps_x", "(2.7)", b.eps_z + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, {s_dot, omega0_dot}};
  }

  // The law's other prints: the four-dimensional control (2.15) and acceleration (2.17) as printed.
  // Λ = λ/s (so Λ⁻¹ = s λ̄ for the unit λ), N = Λ∘λ̄° = ν/s with ν = λ∘λ̄°, N⁻¹ = s ν̄;
  // δΩ_X = ω0 + δω_X, δΩ_ξ = λ∘δΩ_X∘λ̄ = ω0 + λ∘δω_X∘λ̄.
  std::vector<Print> prints() const override {
    const ex half = ex(1) / 2;
    // (2.15) δU_ξ = −2q∘(1 − N⁻¹) − p∘δΩ_ξ + ½(|δω|² − ω0²), with or without the −ω0 δω_ξ that
    // d(δΩ_ξ)/dt = δU_ξ (docs/math.md §3) gives; then the 4-D (2.5) δE_X = Λ⁻¹∘δU_ξ∘Λ − ω_X × δω_X.
    auto control_2_15 = [half](bool with_omega0_term) {
      return [half, with_omega0_term](const ControlledBody& b, Program& prog, const LawOutputs& o) {
        const Vec3& r = o.rate_error;
        const auto [nu, r_xi] = inertial_error(b, prog, r);
        Quat u = ex(-2) * (b.q * (Quat::from_scalar(1) - b.s * conj(nu))) - b.p * Quat{b.omega0, r_xi} +
                 Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0));
        if (with_omega0_term) u = u - Quat::from_vector(b.omega0 * r_xi);
        return conj(b.lambda) * u * b.lambda - Quat::from_vector(cross(b.omega_x, r));
      };
    };
    Print p15{"(2.15)", {}, nullptr, control_2_15(false), "",
              "delta U_xi read as d(delta Omega_xi)/dt (docs/math.md sec. 3), turned into delta E_X by the "
              "4-D (2.5) delta E_X = Lambda^-1 o delta U_xi o Lambda - omega_X x delta omega_X", ""};
    Print p15c{"(2.15), with -omega0 delta omega_xi", {}, nullptr, control_2_15(true), "",
               p15.reading, "(2.15)"};
    Print p17{"(2.17)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                const Quat Lambda = ex(1) / b.s * b.lambda;
                const Quat Lambda_inv = b.s * conj(b.lambda);
                return ex(-2) * (Lambda_inv * b.q * (Lambda - b.lambda_p)) -
                       Lambda_inv * b.p * Lambda * Quat{b.omega0, r} +
                       Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0)) -
                       Quat::from_vector(b.omega0 * r + cross(b.omega_x, r));
              },
              "", "", ""};
    return {p15, p15c, p17};
  }
};

ETALON_REGISTER_LAW(Law_2_17);

}  // namespace
}  // namespace etalon::symbolic
