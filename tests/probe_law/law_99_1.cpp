// A test-only law of a second shape: error variable ν*_v, scalar gains, no controller states;
// claimed closed loop: reference form (1.2) with the scalar gains of (2.10), z̈ + p0 ż + q0 z = 0,
// z = ν*_v. It exists to show that a law of another shape than (5.1)-(5.12) goes through the same
// prover, generator, runtime and Simbody paths. Derived here from the error equations (docs/math.md §3):
//   2ν̇* = ν*∘Δω_X  ⇒  ż = ½(ν0 Δω + z × Δω),  ν̇0 = −½ z·Δω;
//   z̈ = −p0 ż − q0 z  ⇔  (ν0 E + K(z)) Δu = b,  b = −2p0 ż − 2q0 z + ½(z·Δω) Δω − ż × Δω,
//   (ν0 E + K(z))⁻¹ b = ν0 b + (z·b) z/ν0 − z × b  on ‖ν*‖ = 1 (singular at ν0 = 0, φ = 180°);
//   Δε_X = Δu + ω_X × Δω_X (2.6), ε_X = ν̄*∘ε_Z°∘ν* + Δε_X (2.8), torque (2.9).
#include "symbolic/law.hpp"
#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {
namespace {

class Law_99_1 final : public Law {
 public:
  std::string equations() const override { return "(99.1)"; }
  std::string title() const override {
    return "test-only probe: nu*_v law, scalar gains, no controller states";
  }
  LawShape shape() const override { return {ErrorVariable::nu_star_v, GainStructure::scalar}; }

  LawOutputs build(const ControlledBody& b, Program& prog) const override {
    const ex half = ex(1) / 2;
    const Quat nu = prog.define("nu_star", "(99.1)", conj(b.lambda_p) * b.lambda);
    const Vec3 omega_z_x = prog.define("omega_z_in_body", "(99.1)", rotate_by_conjugate(nu, b.omega_z));
    const Vec3 d_omega = prog.define("Delta_omega", "(99.1)", b.omega_x - omega_z_x);
    const Vec3 z_dot = prog.define("z_dot", "(99.1)", half * (nu.w * d_omega + cross(nu.v, d_omega)));
    const ex along = prog.define("z_dot_Delta_omega", "(99.1)", dot(nu.v, d_omega));
    const Vec3 rhs = prog.define("rhs", "(99.1)",
                                 ex(-2) * b.p0 * z_dot - ex(2) * b.q0 * nu.v + half * along * d_omega -
                                     cross(z_dot, d_omega));
    const ex z_rhs = prog.define("z_rhs", "(99.1)", dot(nu.v, rhs) / nu.w);
    const Vec3 d_u = prog.define("Delta_u", "(99.1)", nu.w * rhs + z_rhs * nu.v - cross(nu.v, rhs));
    const Vec3 d_eps = prog.define("Delta_eps", "(99.1)", d_u + cross(b.omega_x, d_omega));
    const Vec3 eps_x = prog.define("eps_x", "(99.1)", rotate_by_conjugate(nu, b.eps_z) + d_eps);
    const Vec3 torque = define_control_torque(prog, b, eps_x, "(99.1)");
    return {nu, d_omega, d_eps, eps_x, torque, std::vector<ex>{}};
  }
};

ETALON_REGISTER_LAW(Law_99_1);

}  // namespace
}  // namespace etalon::symbolic
