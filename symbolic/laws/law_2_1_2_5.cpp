// (2.1)+(2.5): the vector-part law, matrix gains, δ variant — error ν_v of ν = λ∘λ̄° in inertial
// axes, rate error δω_ξ = λ∘δω_X∘λ̄; claimed closed loop: reference form (1.1),
// ÿ + [P0 + K(p_v)] ẏ + [Q0 + K(q_v)] y = 0, y = ν_v. Singular at φ = 180° (divides by ν0).
// The printed (2.1) uses C(v) of Part 1, not printed in Part 2: the steps below are the law derived
// from (1.1) with the error equations (L2), (L3): ẏ = ½(ν0 E − K(ν_v)) δω_ξ, and
// δu_ξ = 2(ν0 E − K(ν_v))⁻¹ r, r = −[P0 + K(p_v)] ẏ − [Q0 + K(q_v)] ν_v + ¼(δω_ξ·ν_v) δω_ξ − ½ δω_ξ × ẏ,
// (ν0 E − K(v))⁻¹ r = ν0 r + (v·r) v/ν0 + v × r on ‖ν‖ = 1.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_1_2_5 final : public Law {
 public:
  std::string equations() const override { return "(2.1)+(2.5)"; }
  std::string title() const override {
    return "vector-part law, matrix gains, delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::nu_v, GainStructure::matrix}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    const Quat nu_star = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    // ν = λ∘λ̄° and δω_ξ = λ∘δω_X∘λ̄ in inertial axes
    const Quat nu = prog.define("nu", "(1.1)", b.lambda * conj(b.lambda_p));
    const Vec3 d = prog.define("delta_omega_xi", "(1.1)", rotate_by_conjugate(conj(b.lambda), d_omega));
    const Vec3 y_dot = prog.define("y_dot", "(1.1)", half * (nu.w * d + cross(d, nu.v)));
    const Vec3 r = prog.define("rhs", "(1.1)",
                               -matrix_gain_times(b.P0, b.p_v, +1, y_dot) -
                                   matrix_gain_times(b.Q0, b.q_v, +1, nu.v) +
                                   ex(1) / 4 * dot(d, nu.v) * d - half * cross(d, y_dot));
    const ex along = prog.define("nu_v_rhs", "(1.1)", dot(nu.v, r) / nu.w);
    const Vec3 u = prog.define("delta_u_xi", "(1.1)",
                               ex(2) * (nu.w * r + along * nu.v + cross(nu.v, r)));
    // (2.5) δε_X = λ̄∘δu_ξ∘λ − ω_X × δω_X; (2.7) ε_X = ε_Z° + δε_X
    const Vec3 d_eps = prog.define("delta_eps", "(2.5)",
                                   rotate_by_conjugate(b.lambda, u) - cross(b.omega_x, d_omega));
    const Vec3 eps_x = prog.define("eps_x", "(2.7)", b.eps_z + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu_star, d_omega, d_eps, eps_x, torque, std::vector<ex>{}, nu, d, u};
  }

  std::vector<Print> prints() const override { return {{"(2.1)", {"C(v)"}, nullptr}}; }
};

ETALON_REGISTER_LAW(Law_2_1_2_5);

}  // namespace
}  // namespace etalon::symbolic
