// (2.12), onboard (5.14): the vector-part law, scalar gains, Δ variant — error ν*_v in body axes,
// rate error Δω_X = ω_X − ν̄*∘ω_Z°∘ν*; claimed closed loop: reference form (1.2) with
// the scalar gains (2.10), z̈ + p0 ż + q0 z = 0, z = ν*_v. Singular at φ = 180° (divides by ν0).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_12 final : public Law {
 public:
  std::string equations() const override { return "(2.12)"; }
  std::string title() const override {
    return "vector-part law, scalar gains, Delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::nu_star_v, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.8) ν* = λ̄°∘λ, Δω_X = ω_X − ν̄*∘ω_Z°∘ν*
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)", rotate_by_conjugate(nu, b.omega_z));
    const Vec3 d_omega = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    // (2.12), left of the "=": Δε_X = (ν0*)⁻¹(½|Δω|² − 2q0*) ν*_v − p0* Δω_X + ω_X × Δω_X
    const ex gain = prog.define("position_gain", "(2.12)",
                                (half * dot(d_omega, d_omega) - 2 * b.q0) / nu.w);
    const Vec3 d_eps = prog.define("Delta_eps", "(2.12)",
                                   gain * nu.v - b.p0 * d_omega + cross(b.omega_x, d_omega));
    // (2.8) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X
    const Vec3 eps_x = prog.define("eps_x", "(2.8)", rotate_by_conjugate(nu, b.eps_z) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, std::vector<ex>{}};
  }

  std::vector<Print> prints() const override {
    return {{"(2.12), right of the =", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               // (½|Δω|² − 2q0*) Θ_X − p0* Δω_X + ω_X × Δω_X, Θ_X = ν*_v/ν0*
               const Vec3 theta = ex(1) / o.nu_star.w * o.nu_star.v;
               return (ex(1) / 2 * dot(o.rate_error, o.rate_error) - 2 * b.q0) * theta -
                      b.p0 * o.rate_error + cross(b.omega_x, o.rate_error);
             }},
            {"(5.14)", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               return ((ex(1) / 2 * dot(o.rate_error, o.rate_error) - 2 * b.q0) / o.nu_star.w) *
                          o.nu_star.v -
                      b.p0 * o.rate_error + cross(b.omega_x, o.rate_error);
             }}};
  }
};

ETALON_REGISTER_LAW(Law_2_12);

}  // namespace
}  // namespace etalon::symbolic
