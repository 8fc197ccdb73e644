// (2.22)+(2.23): the regular quaternion-gain law, Δ variant — the four-dimensional acceleration
// (2.18) split into its scalar part (the rate of ω0, (2.22)) and vector part (Δε_X, (2.23)), with
// s = |N*|⁻¹ (2.28) integrated on board. Error ν* = λ̄°∘λ and true relative rate Δω_X in body axes;
// claimed closed loop: reference form (1.4), N̈* + Ṅ*∘p* + (N* − 1)∘q* = 0, N* = ν*/s, with general
// quaternion gains p* = p0* + p_v*, q* = q0* + q_v*. At p_v* = q_v* = 0 it is (5.7)-(5.12).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_2_22_2_23 final : public Law {
 public:
  std::string equations() const override { return "(2.22)+(2.23)"; }
  std::string title() const override {
    return "regular quaternion algorithm, quaternion gains, Delta variant (error in body axes)";
  }
  LawShape shape() const override { return {ErrorVariable::N_star, GainStructure::quaternion}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    // (5.8) ν* = λ̄°∘λ, Δω_X = ω_X − ν̄*∘ω_Z°∘ν*
    const Quat nu = prog.define("nu_star", "(5.8)", conj(b.lambda_p) * b.lambda);
    const Vec3 two_nu_v = prog.define("two_nu_v", "(5.8)", ex(2) * nu.v);
    const Vec3 t_omega = prog.define("t_omega", "(5.8)", cross(b.omega_z, two_nu_v));
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(5.8)",
                                       b.omega_z + nu.w * t_omega - cross(nu.v, t_omega));
    const Vec3 d_omega = prog.define("Delta_omega", "(5.8)", b.omega_x - omega_z_x);
    // (2.22) ṡ = −½ ω0 s
    const ex s_dot = prog.define("s_dot", "(2.22)", -half * b.omega0 * b.s);
    // (2.18) with (2.28): 1 − (N*)⁻¹ = 1 − s ν̄*, since (N*)⁻¹ = s ν̄* for the unit ν* = s N*
    const Quat inverse_error = prog.define("inverse_error", "(2.28)",
                                           Quat::from_scalar(1) - b.s * conj(nu));
    // (2.18) the position term (1 − (N*)⁻¹)∘q* and the rate term ΔΩ_X∘p*, ΔΩ_X = ω0 + Δω_X
    const Quat position_term = prog.define("position_term", "(2.18)", inverse_error * b.q);
    const Quat rate_term = prog.define("rate_term", "(2.18)",
                                       Quat{b.omega0, d_omega} * b.p);
    const ex norm_term = prog.define("norm_term", "(2.18)",
                                     dot(d_omega, d_omega) - b.omega0 * b.omega0);
    // (2.22) ω̇0: the scalar part of (2.18)
    const ex omega0_dot = prog.define("omega0_dot", "(2.22)",
                                      -2 * position_term.w - rate_term.w + half * norm_term);
    // (2.23) Δε_X: the vector part of (2.18), −2(...)_v − (...)_v − ω0 Δω_X + ω_X × Δω_X
    const Vec3 d_eps = prog.define("Delta_eps", "(2.23)",
                                   ex(-2) * position_term.v - rate_term.v - b.omega0 * d_omega +
                                       cross(b.omega_x, d_omega));
    // (2.8) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X
    const Vec3 t_eps = prog.define("t_eps", "(2.8)", cross(b.eps_z, two_nu_v));
    const Vec3 eps_x = prog.define("eps_x", "(2.8)",
                                   b.eps_z + nu.w * t_eps - cross(nu.v, t_eps) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(2.9)");
    return {nu, d_omega, d_eps, eps_x, torque, {s_dot, omega0_dot}};
  }

  // The law's other prints: the four-dimensional control (2.16) and acceleration (2.18), and the
  // split (2.22), (2.23) term by term as printed. ΔΩ_X = ω0 + Δω_X; (N*)⁻¹ = s ν̄* by (2.28).
  std::vector<Print> prints() const override {
    const ex half = ex(1) / 2;
    // (2.16) ΔU_X = −2(1 − (N*)⁻¹)∘q* − ΔΩ_X∘p* + ½(|Δω|² − ω0²), with or without the −ω0 Δω_X
    // that d(ΔΩ_X)/dt = ΔU_X (docs/math.md §3) gives; then the 4-D (2.6) ΔE_X = ΔU_X + ω_X × Δω_X.
    auto control_2_16 = [half](bool with_omega0_term) {
      return [half, with_omega0_term](const ControlledBody& b, Program&, const LawOutputs& o) {
        const Vec3& r = o.rate_error;
        Quat u = ex(-2) * ((Quat::from_scalar(1) - b.s * conj(o.nu_star)) * b.q) -
                 Quat{b.omega0, r} * b.p +
                 Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0));
        if (with_omega0_term) u = u - Quat::from_vector(b.omega0 * r);
        return u + Quat::from_vector(cross(b.omega_x, r));
      };
    };
    Print p16{"(2.16)", {}, nullptr, control_2_16(false), "",
              "Delta U_X read as d(Delta Omega_X)/dt (docs/math.md sec. 3), turned into Delta E_X by the "
              "4-D (2.6) Delta E_X = Delta U_X + omega_X x Delta omega_X", ""};
    Print p16c{"(2.16), with -omega0 Delta omega_X", {}, nullptr, control_2_16(true), "",
               p16.reading, "(2.16)"};
    Print p18{"(2.18)", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const Vec3& r = o.rate_error;
                return ex(-2) * ((Quat::from_scalar(1) - b.s * conj(o.nu_star)) * b.q) -
                       Quat{b.omega0, r} * b.p +
                       Quat::from_scalar(half * (dot(r, r) - b.omega0 * b.omega0)) +
                       Quat::from_vector(cross(b.omega_x, r) - b.omega0 * r);
              },
              "", "", ""};
    Print p22{"(2.23), as printed", {}, nullptr,
              [half](const ControlledBody& b, Program&, const LawOutputs& o) {
                const ex& n0 = o.nu_star.w;
                const Vec3& n = o.nu_star.v;
                const Vec3& r = o.rate_error;
                const ex w = -2 * b.q.w * (1 - b.s * n0) + 2 * dot(b.q.v, n) * b.s - b.p.w * b.omega0 +
                             half * (dot(r, r) - b.omega0 * b.omega0) + dot(b.p.v, r);
                const Vec3 v = ex(-2) * (1 - b.s * n0) * b.q.v -
                               ex(2) * b.s * (b.q.w * n + cross(n, b.q.v)) - b.omega0 * b.p.v -
                               (b.p.w + b.omega0) * r + cross(b.p.v + b.omega_x, r);
                return Quat{w, v};
              },
              "(2.22), as printed",
              "the bare omega0 = read as d(omega0)/dt =, s' as ds/dt (overdots lost)", ""};
    return {p16, p16c, p18, p22};
  }
  std::vector<std::pair<std::string, std::string>> readings() const override {
    return {{"(2.22)", "the bare omega0 = read as d(omega0)/dt =, s' as ds/dt (overdots lost)"}};
  }
};

ETALON_REGISTER_LAW(Law_2_22_2_23);

}  // namespace
}  // namespace etalon::symbolic
