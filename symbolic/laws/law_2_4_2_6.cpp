// (2.4)+(2.6): the Gibbs-vector law, matrix gains, Δ variant — error Θ_X = ν*_v/ν0* in body axes,
// rate error Δω_X = ω_X − ν̄*∘ω_Z°∘ν*; claimed closed loop: reference form (1.2),
// Θ̈ + [P0* − K(p_v*)] Θ̇ + [Q0* − K(q_v*)] Θ = 0. Singular at φ = 180° (Θ undefined).
// The printed (2.4) uses S(Θ) of Part 1, not printed in Part 2: the steps below are the law derived
// from (1.2) with (L2), (L3): Θ̇ = ½ G Δω, G = E + K(Θ) + ΘΘᵀ, G⁻¹ = (E − K(Θ))/(1 + Θ²), and
// Δu = 2 G⁻¹ r, r = −[P0* − K(p_v*)] Θ̇ − [Q0* − K(q_v*)] Θ − ½ Ġ Δω,
// Ġ Δω = Θ̇ × Δω + (Θ·Δω) Θ̇ + (Θ̇·Δω) Θ.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_4_2_6 final : public Law {
 public:
  std::string equations() const override { return "(2.4)+(2.6)"; }
  std::string title() const override {
    return "Gibbs-vector law, matrix gains, Delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::theta_x, GainStructure::matrix}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)", rotate_by_conjugate(nu, b.omega_z));
    const Vec3 d = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    const Vec3 theta = prog.define("theta", "(1.2)", ex(1) / nu.w * nu.v);
    const ex theta_d = prog.define("theta_Delta_omega", "(1.2)", dot(theta, d));
    const Vec3 theta_dot = prog.define("theta_dot", "(1.2)", half * (d + cross(theta, d) + theta_d * theta));
    const Vec3 G_dot_d = prog.define("G_dot_Delta_omega", "(1.2)",
                                     cross(theta_dot, d) + theta_d * theta_dot + dot(theta_dot, d) * theta);
    const Vec3 r = prog.define("rhs", "(1.2)",
                               -matrix_gain_times(b.P0, b.p_v, -1, theta_dot) -
                                   matrix_gain_times(b.Q0, b.q_v, -1, theta) - half * G_dot_d);
    const Vec3 u = prog.define("Delta_u", "(1.2)",
                               ex(2) / (1 + dot(theta, theta)) * (r - cross(theta, r)));
    // (2.6) Δε_X = Δu_X + ω_X × Δω_X; (2.8) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X
    const Vec3 d_eps = prog.define("Delta_eps", "(2.6)", u + cross(b.omega_x, d));
    const Vec3 eps_x = prog.define("eps_x", "(2.8)", rotate_by_conjugate(nu, b.eps_z) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d, d_eps, eps_x, torque, std::vector<ex>{}, std::nullopt, std::nullopt, u};
  }

  std::vector<Print> prints() const override { return {{"(2.4)", {"S(Theta_X)"}, nullptr}}; }
};

ETALON_REGISTER_LAW(Law_2_4_2_6);

}  // namespace
}  // namespace etalon::symbolic
