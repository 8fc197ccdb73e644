// (2.14), onboard (5.16): the Gibbs-vector law, scalar gains, Δ variant — error Θ_X = ν*_v/ν0* in
// body axes, rate error Δω_X = ω_X − ν̄*∘ω_Z°∘ν*; claimed closed loop: reference form (1.2) with the
// scalar gains (2.10), Θ̈ + p0 Θ̇ + q0 Θ = 0. Singular at φ = 180° (Θ undefined). The steps are the
// second line of (2.14).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_14 final : public Law {
 public:
  std::string equations() const override { return "(2.14)"; }
  std::string title() const override {
    return "Gibbs-vector law, scalar gains, Delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::theta_x, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    // (5.8) ν* = λ̄°∘λ, Δω_X = ω_X − ν̄*∘ω_Z°∘ν*
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)", rotate_by_conjugate(nu, b.omega_z));
    const Vec3 d_omega = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    // (2.14), second line: Δε_X = −2q0* ν0* ν*_v − [p0* + (ν0*)⁻¹(ν*_v·Δω_X)] Δω_X + ω_X × Δω_X
    const ex rate_gain = prog.define("rate_gain", "(2.14)", b.p0 + dot(nu.v, d_omega) / nu.w);
    const Vec3 d_eps = prog.define("Delta_eps", "(2.14)",
                                   ex(-2) * b.q0 * nu.w * nu.v - rate_gain * d_omega +
                                       cross(b.omega_x, d_omega));
    const Vec3 eps_x = prog.define("eps_x", "(2.8)", rotate_by_conjugate(nu, b.eps_z) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, std::vector<ex>{}};
  }

  std::vector<Print> prints() const override {
    return {{"(2.14), left of the =", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               const Vec3 theta = ex(1) / o.nu_star.w * o.nu_star.v;
               const Vec3& r = o.rate_error;
               return ex(-2) * b.q0 / (1 + dot(theta, theta)) * theta - (b.p0 + dot(theta, r)) * r +
                      cross(b.omega_x, r);
             }},
            {"(5.16)", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               const Vec3 theta = ex(1) / o.nu_star.w * o.nu_star.v;
               const ex cos_phi = o.nu_star.w * o.nu_star.w - dot(o.nu_star.v, o.nu_star.v);
               const Vec3& r = o.rate_error;
               return -b.q0 * (1 + cos_phi) * theta - (b.p0 + dot(theta, r)) * r + cross(b.omega_x, r);
             }}};
  }
};

ETALON_REGISTER_LAW(Law_2_14);

}  // namespace
}  // namespace etalon::symbolic
