// (2.13), onboard (5.15): the Gibbs-vector law, scalar gains, δ variant — error Θ_ξ = ν_v/ν0 in
// inertial axes, rate error δω_X = ω_X − ω_Z°; claimed closed loop: reference form (1.1) with the
// scalar gains (2.10), Θ̈ + p0 Θ̇ + q0 Θ = 0. Singular at φ = 180° (Θ undefined). The steps are the
// second line of (2.13); its first line prints ω_X × Δω_X where the second has ω_X × δω_X (see
// `etalon errata`).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

// (2.13)/(2.14) first line: −2q0(1 + Θ²)⁻¹ Θ_X − (p0 + Θ_X·r) r ± ω_X × r', with the rate r' of
// the gyroscopic term given (the print has Δω there for the δ law).
Vec3 first_line(const ControlledBody& b, const Quat& nu, const Vec3& r, const Vec3& r_gyro, int sign) {
  const Vec3 theta = ex(1) / nu.w * nu.v;
  return ex(-2) * b.q0 / (1 + dot(theta, theta)) * theta - (b.p0 + dot(theta, r)) * r +
         ex(sign) * cross(b.omega_x, r_gyro);
}

// (5.15)/(5.16): −q0(1 + cos φ) Θ_X − (p0 + Θ_X·r) r ± ω_X × r, cos φ = ν0² − |ν_v|².
Vec3 onboard(const ControlledBody& b, const Quat& nu, const Vec3& r, int sign) {
  const Vec3 theta = ex(1) / nu.w * nu.v;
  const ex cos_phi = nu.w * nu.w - dot(nu.v, nu.v);
  return -b.q0 * (1 + cos_phi) * theta - (b.p0 + dot(theta, r)) * r + ex(sign) * cross(b.omega_x, r);
}

class Law_2_13 final : public Law {
 public:
  std::string equations() const override { return "(2.13)"; }
  std::string title() const override {
    return "Gibbs-vector law, scalar gains, delta variant (singular at 180 deg)";
  }
  LawShape shape() const override { return {ErrorVariable::theta_xi, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    // (5.2) ν* = λ̄°∘λ, δω_X = ω_X − ω_Z°
    const Quat nu = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    // (2.13), second line: δε_X = −2q0 ν0* ν*_v − [p0 + (ν0*)⁻¹(ν*_v·δω_X)] δω_X − ω_X × δω_X
    const ex rate_gain = prog.define("rate_gain", "(2.13)", b.p0 + dot(nu.v, d_omega) / nu.w);
    const Vec3 d_eps = prog.define("delta_eps", "(2.13)",
                                   ex(-2) * b.q0 * nu.w * nu.v - rate_gain * d_omega -
                                       cross(b.omega_x, d_omega));
    const Vec3 eps_x = prog.define("eps_x", "(2.7)", b.eps_z + d_eps);   // (2.7)
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, std::vector<ex>{}};
  }

  std::vector<Print> prints() const override {
    return {{"(2.13), left of the = (omega_X x Delta omega_X as printed)", {},
             [](const ControlledBody& b, Program& prog, const LawOutputs& o) {
               // Δω_X = ω_X − ν̄*∘ω_Z°∘ν*, a step so that the printed form reads in it
               const Vec3 Delta = prog.define("Delta_omega", "(2.13)",
                                              b.omega_x - rotate_by_conjugate(o.nu_star, b.omega_z));
               return first_line(b, o.nu_star, o.rate_error, Delta, -1);
             }},
            {"(2.13), left of the =, with delta omega_X in the last term", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               return first_line(b, o.nu_star, o.rate_error, o.rate_error, -1);
             },
             nullptr, "", "", "(2.13), left of the = (omega_X x Delta omega_X as printed)"},
            {"(5.15)", {},
             [](const ControlledBody& b, Program&, const LawOutputs& o) {
               return onboard(b, o.nu_star, o.rate_error, -1);
             }}};
  }
};

ETALON_REGISTER_LAW(Law_2_13);

}  // namespace
}  // namespace etalon::symbolic
