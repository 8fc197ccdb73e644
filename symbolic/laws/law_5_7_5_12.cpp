// (5.7)-(5.12): the regular scalar-gain onboard algorithm, Δ variant — attitude error ν* and the true
// relative rate Δω_X in body axes; claimed closed loop: reference form (1.4) for N* = ν*/s.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_5_7_5_12 final : public Law {
 public:
  std::string equations() const override { return "(5.7)-(5.12)"; }
  std::string title() const override {
    return "regular quaternion algorithm, scalar gains, Delta variant (error in body axes)";
  }
  LawShape shape() const override { return {ErrorVariable::N_star, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.8) ν* = λ̄°∘λ
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    // (5.8) ν̄*∘ω_Z°∘ν*, and later ν̄*∘ε_Z°∘ν*, as v + ν0 t − ν_v × t with t = v × 2ν_v
    const Vec3 two_nu_v = prog.define("two_nu_v", "(5.8)", ex(2) * nu.v);
    const Vec3 t_omega = prog.define("t_omega", "(5.8)", cross(b.omega_z, two_nu_v));
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)",
                                       b.omega_z + nu.w * t_omega - cross(nu.v, t_omega));
    const Vec3 d_omega = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    // (5.9)
    const ex s_dot = prog.define("s_dot", "(5.9)", -half * b.omega0 * b.s);
    const ex rate_term = prog.define("rate_term", "(5.9)",
                                     dot(d_omega, d_omega) - b.omega0 * b.omega0);
    const ex omega0_dot = prog.define(
        "omega0_dot", "(5.9)",
        -2 * b.q0 * (1 - b.s * nu.w) - b.p0 * b.omega0 + half * rate_term);
    // (5.10) Δε_X = −2 q0 s ν*_v − (p0 + ω0) Δω_X + ω_X × Δω_X
    const ex position_gain = prog.define("position_gain", "(5.10)", -2 * b.q0 * b.s);
    const ex rate_gain = prog.define("rate_gain", "(5.10)", b.p0 + b.omega0);
    const Vec3 d_eps = prog.define("Delta_eps", "(5.10)",
                                   position_gain * nu.v - rate_gain * d_omega +
                                       cross(b.omega_x, d_omega));
    // (5.11) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X
    const Vec3 t_eps = prog.define("t_eps", "(5.11)", cross(b.eps_z, two_nu_v));
    const Vec3 eps_x = prog.define("eps_x", "(5.11)",
                                   b.eps_z + nu.w * t_eps - cross(nu.v, t_eps) + d_eps);
    // (5.12) U_X = J ε_X + ω_X × J ω_X − M_X, the torque (2.9)
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(5.12)");
    return {nu, d_omega, d_eps, eps_x, torque, {s_dot, omega0_dot}};
  }

  std::string special_case_of() const override { return "(2.22)+(2.23)"; }

  // Its prints in sec. 2: the four-dimensional (2.20) and the split (2.26), (2.27).
  // (N*)⁻¹ = s ν̄* by (2.28); ΔΩ_X = ω0 + Δω_X.
  std::vector<Print> prints() const override {
    const ex half = ex(1) / 2;
    Print p20{"(2.20)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                return ex(-2) * b.q0 * (Quat::from_scalar(1) - b.s * conj(o.nu_star)) -
                       b.p0 * Quat{b.omega0, r} +
                       Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0)) +
                       Quat::from_vector(cross(b.omega_x, r) - b.omega0 * r);
              },
              "", "", ""};
    Print p26{"(2.27)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                const ex w = -2 * b.q0 * (1 - b.s * o.nu_star.w) - b.p0 * b.omega0 +
                             half * (dot(r, r) - b.omega0 * b.omega0);
                return Quat{w, ex(-2) * b.q0 * b.s * o.nu_star.v - (b.p0 + b.omega0) * r +
                                   cross(b.omega_x, r)};
              },
              "(2.26)", "the bare omega0 = read as d(omega0)/dt =, s' as ds/dt (overdots lost)", ""};
    return {p20, p26};
  }
  std::vector<std::pair<std::string, std::string>> readings() const override {
    return {{"(5.9)", "s' read as ds/dt"}};
  }
};

ETALON_REGISTER_LAW(Law_5_7_5_12);

}  // namespace
}  // namespace etalon::symbolic
