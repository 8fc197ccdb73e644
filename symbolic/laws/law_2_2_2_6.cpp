// (2.2)+(2.6): the vector-part law, matrix gains, Δ variant — error ν*_v in body axes, rate error
// Δω_X = ω_X − ν̄*∘ω_Z°∘ν*; claimed closed loop: reference form (1.2),
// z̈ + [P0* − K(p_v*)] ż + [Q0* − K(q_v*)] z = 0, z = ν*_v. Singular at φ = 180° (divides by ν0*).
// The printed (2.2) uses C(ν*) of Part 1, not printed in Part 2: the steps below are the law derived
// from (1.2) with (L2), (L3): ż = ½(ν0 E + K(ν_v)) Δω, Δu = 2(ν0 E + K(ν_v))⁻¹ r,
// r = −[P0* − K(p_v*)] ż − [Q0* − K(q_v*)] ν_v + ¼(Δω·ν_v) Δω − ½ ż × Δω,
// (ν0 E + K(v))⁻¹ r = ν0 r + (v·r) v/ν0 − v × r on ‖ν*‖ = 1.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_2_2_6 final : public Law {
 public:
  std::string equations() const override { return "(2.2)+(2.6)"; }
  std::string title() const override {
    return "vector-part law, matrix gains, Delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::nu_star_v, GainStructure::matrix}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)", rotate_by_conjugate(nu, b.omega_z));
    const Vec3 d = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    const Vec3 z_dot = prog.define("z_dot", "(1.2)", half * (nu.w * d + cross(nu.v, d)));
    const Vec3 r = prog.define("rhs", "(1.2)",
                               -matrix_gain_times(b.P0, b.p_v, -1, z_dot) -
                                   matrix_gain_times(b.Q0, b.q_v, -1, nu.v) +
                                   ex(1) / 4 * dot(d, nu.v) * d - half * cross(z_dot, d));
    const ex along = prog.define("nu_v_rhs", "(1.2)", dot(nu.v, r) / nu.w);
    const Vec3 u = prog.define("Delta_u", "(1.2)", ex(2) * (nu.w * r + along * nu.v - cross(nu.v, r)));
    // (2.6) Δε_X = Δu_X + ω_X × Δω_X; (2.8) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X
    const Vec3 d_eps = prog.define("Delta_eps", "(2.6)", u + cross(b.omega_x, d));
    const Vec3 eps_x = prog.define("eps_x", "(2.8)", rotate_by_conjugate(nu, b.eps_z) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d, d_eps, eps_x, torque, std::vector<ex>{}, std::nullopt, std::nullopt, u};
  }

  std::vector<Print> prints() const override { return {{"(2.2)", {"C(v*)"}, nullptr}}; }
};

ETALON_REGISTER_LAW(Law_2_2_2_6);

}  // namespace
}  // namespace etalon::symbolic
