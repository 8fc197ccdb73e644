// (5.1)-(5.6): the regular scalar-gain onboard algorithm, δ variant — rate error δω_X = ω_X − ω_Z° as
// a column difference; claimed closed loop: reference form (1.3) for N = λ∘λ̄°/s.
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_5_1_5_6 final : public Law {
 public:
  std::string equations() const override { return "(5.1)-(5.6)"; }
  std::string title() const override {
    return "regular quaternion algorithm, scalar gains, delta variant (error in inertial axes)";
  }
  LawShape shape() const override { return {ErrorVariable::N, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.2) ν* = λ̄°∘λ, δω_X = ω_X − ω_Z°
    const Quat nu = prog.define("nu_star", "(5.2)", conj(b.lambda_p) * b.lambda);
    const Vec3 d_omega = prog.define("delta_omega", "(5.2)", b.omega_x - b.omega_z);
    // (5.3)
    const ex s_dot = prog.define("s_dot", "(5.3)", -half * b.omega0 * b.s);
    const ex rate_term = prog.define("rate_term", "(5.3)",
                                     dot(d_omega, d_omega) - b.omega0 * b.omega0);
    const ex omega0_dot = prog.define(
        "omega0_dot", "(5.3)",
        -2 * b.q0 * (1 - b.s * nu.w) - b.p0 * b.omega0 + half * rate_term);
    // (5.4) δε_X = −2 q0 s ν*_v − (p0 + ω0) δω_X − ω_X × δω_X
    const ex position_gain = prog.define("position_gain", "(5.4)", -2 * b.q0 * b.s);
    const ex rate_gain = prog.define("rate_gain", "(5.4)", b.p0 + b.omega0);
    const Vec3 d_eps = prog.define("delta_eps", "(5.4)",
                                   position_gain * nu.v - rate_gain * d_omega -
                                       cross(b.omega_x, d_omega));
    // (5.5) ε_X = ε_Z° + δε_X
    const Vec3 eps_x = prog.define("eps_x", "(5.5)", b.eps_z + d_eps);
    // (5.6) U_X = J ε_X + ω_X × J ω_X − M_X, the torque (2.9)
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(5.6)");
    return {nu, d_omega, d_eps, eps_x, torque, {s_dot, omega0_dot}};
  }

  std::string special_case_of() const override { return "(2.17)"; }

  // Its prints in sec. 2: the four-dimensional (2.19) and the split (2.24), (2.25).
  // (N*)⁻¹ = s ν̄* by (2.28); δΩ_X = ω0 + δω_X.
  std::vector<Print> prints() const override {
    const ex half = ex(1) / 2;
    Print p19{"(2.19)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                return ex(-2) * b.q0 * (Quat::from_scalar(1) - b.s * conj(o.nu_star)) -
                       b.p0 * Quat{b.omega0, r} +
                       Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0)) -
                       Quat::from_vector(b.omega0 * r + cross(b.omega_x, r));
              },
              "", "", ""};
    Print p24{"(2.25)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                const ex w = -2 * b.q0 * (1 - b.s * o.nu_star.w) - b.p0 * b.omega0 +
                             half * (dot(r, r) - b.omega0 * b.omega0);
                return Quat{w, ex(-2) * b.q0 * b.s * o.nu_star.v - (b.p0 + b.omega0) * r -
                                   cross(b.omega_x, r)};
              },
              "(2.24)", "the bare omega0 = read as d(omega0)/dt =, s' as ds/dt (overdots lost)", ""};
    return {p19, p24};
  }
  std::vector<std::pair<std::string, std::string>> readings() const override {
    return {{"(5.3)", "s' read as ds/dt"}};
  }
};

ETALON_REGISTER_LAW(Law_5_1_5_6);

}  // namespace
}  // namespace etalon::symbolic
