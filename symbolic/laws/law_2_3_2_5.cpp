// (2.3)+(2.5): the Gibbs-vector law, matrix gains, δ variant — error Θ_ξ = ν_v/ν0 in inertial axes,
// rate error δω_ξ = λ∘δω_X∘λ̄; claimed closed loop: reference form (1.1),
// Θ̈ + [P0 + K(p_v)] Θ̇ + [Q0 + K(q_v)] Θ = 0. Singular at φ = 180° (Θ undefined).
// The printed (2.3) uses S(Θ) of Part 1, not printed in Part 2: the steps below are the law derived
// from (1.1) with (L2), (L3): Θ̇ = ½ G δω_ξ, G = E − K(Θ) + ΘΘᵀ, G⁻¹ = (E + K(Θ))/(1 + Θ²), and
// δu_ξ = 2 G⁻¹ r, r = −[P0 + K(p_v)] Θ̇ − [Q0 + K(q_v)] Θ − ½ Ġ δω_ξ,
// Ġ δω = −Θ̇ × δω + (Θ·δω) Θ̇ + (Θ̇·δω) Θ.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_3_2_5 final : public Law {
 public:
  std::string equations() const override { return "(2.3)+(2.5)"; }
  std::string title() const override {
    return "Gibbs-vector law, matrix gains, delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::theta_xi, GainStructure::matrix}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    const Quat nu_star = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    const Quat nu = prog.define("nu", "(1.1)", b.lambda * conj(b.lambda_p));
    const Vec3 d = prog.define("delta_omega_xi", "(1.1)", rotate_by_conjugate(conj(b.lambda), d_omega));
    const Vec3 theta = prog.define("theta", "(1.1)", ex(1) / nu.w * nu.v);
    const ex theta_d = prog.define("theta_delta_omega", "(1.1)", dot(theta, d));
    const Vec3 theta_dot = prog.define("theta_dot", "(1.1)", half * (d + cross(d, theta) + theta_d * theta));
    const Vec3 G_dot_d = prog.define("G_dot_delta_omega", "(1.1)",
                                     -cross(theta_dot, d) + theta_d * theta_dot + dot(theta_dot, d) * theta);
    const Vec3 r = prog.define("rhs", "(1.1)",
                               -matrix_gain_times(b.P0, b.p_v, +1, theta_dot) -
                                   matrix_gain_times(b.Q0, b.q_v, +1, theta) - half * G_dot_d);
    const Vec3 u = prog.define("delta_u_xi", "(1.1)",
                               ex(2) / (1 + dot(theta, theta)) * (r + cross(theta, r)));
    // (2.5) δε_X = λ̄∘δu_ξ∘λ − ω_X × δω_X; (2.7) ε_X = ε_Z° + δε_X
    const Vec3 d_eps = prog.define("delta_eps", "(2.5)",
                                   rotate_by_conjugate(b.lambda, u) - cross(b.omega_x, d_omega));
    const Vec3 eps_x = prog.define("eps_x", "(2.7)", b.eps_z + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu_star, d_omega, d_eps, eps_x, torque, std::vector<ex>{}, nu, d, u};
  }

  std::vector<Print> prints() const override { return {{"(2.3)", {"S(Theta_xi)"}, nullptr}}; }
};

ETALON_REGISTER_LAW(Law_2_3_2_5);

}  // namespace
}  // namespace etalon::symbolic
