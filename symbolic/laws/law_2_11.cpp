// (2.11), onboard (5.13): the vector-part law, scalar gains, δ variant — error ν_v in inertial axes,
// rate error δω_X = ω_X − ω_Z° (column difference); claimed closed loop: reference form (1.1) with
// the scalar gains (2.10), ÿ + p0 ẏ + q0 y = 0, y = ν_v. Singular at φ = 180° (divides by ν0).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_11 final : public Law {
 public:
  std::string equations() const override { return "(2.11)"; }
  std::string title() const override {
    return "vector-part law, scalar gains, delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::nu_v, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.2) ν* = λ̄°∘λ, δω_X = ω_X − ω_Z°
    const Quat nu = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    // (2.11), left of the "=": δε_X = (ν0*)⁻¹(½|δω|² − 2q0) ν*_v − p0 δω_X − ω_X × δω_X
    const ex gain = prog.define("position_gain", "(2.11)",
                                (half * dot(d_omega, d_omega) - 2 * b.q0) / nu.w);
    const Vec3 d_eps = prog.define("delta_eps", "(2.11)",
                                   gain * nu.v - b.p0 * d_omega - cross(b.omega_x, d_omega));
    // (2.7) ε_X = ε_Z° + δε_X
    const Vec3 eps_x = prog.define("eps_x", "(2.7)", b.eps_z + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, std::vector<ex>{}};
  }

  std::vector<Print> prints() const override {
    return {{"(2.11), right of the =", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               // (½|δω|² − 2q0) Θ_X − p0 δω_X − ω_X × δω_X, Θ_X = ν*_v/ν0*
               const Vec3 theta = ex(1) / o.nu_star.w * o.nu_star.v;
               return (ex(1) / 2 * dot(o.rate_error, o.rate_error) - 2 * b.q0) * theta -
                      b.p0 * o.rate_error - cross(b.omega_x, o.rate_error);
             }},
            {"(5.13)", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               return ((ex(1) / 2 * dot(o.rate_error, o.rate_error) - 2 * b.q0) / o.nu_star.w) *
                          o.nu_star.v -
                      b.p0 * o.rate_error - cross(b.omega_x, o.rate_error);
             }}};
  }
};

ETALON_REGISTER_LAW(Law_2_11);

}  // namespace
}  // namespace etalon::symbolic
