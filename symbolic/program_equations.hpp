#pragma once
// Formal checks of the program-motion formulas of sec. 4 (GiNaC, exact): each printed formula
// against what (4.1), 2 λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z°, gives. One row per check, for the errata table.
//   (4.4)   the printed ε_Z° makes (4.1) reproduce Θ̈ + p°Θ̇ + q°Θ = u° for Θ = λ°_v/λ°_0;
//   (4.5)   the printed E_Z° makes 2Ṅ = N∘Ω, Ω̇ = E reproduce N̈ + Ṅ∘p° + (N − 1)∘q° = U°;
//   orbit   the orbital λ° satisfies (4.1) with ω_Z° = ϑ̇ i2, ϑ̇ = c r⁻², and the printed ε_Z° is
//           d(c r⁻²)/dt along the true-anomaly ODE, r = p/(1 + e cos ϑ);
//   (4.2)   λ°(t0)∘[cos(φ/2) + e_Z sin(φ/2)] satisfies (4.1) with ω_Z° = |ω°| e_Z constant;
//   (4.2)   its e_ξ form is the same motion when e_ξ = λ*°∘e_Z∘λ̄*° (ω*_Z° = λ̄*°∘ω*_ξ°∘λ*°);
//   (4.3)   λ°(t0) of (4.3) gives λ°(t0 + T) = λ*°.
// Time derivatives are taken by the chain rule along (4.1); cos and sin of the angles are symbols
// with their derivative rules, so every residual is rational and normal() decides it (modulo the
// unit constraints stated in each row). Each check takes the printed formula as an argument so
// the tests can hand it mutants (a flipped sign, a dropped factor 2) that it must reject.
#include "symbolic/quaternion.hpp"

#include <functional>
#include <string>
#include <vector>

namespace etalon::symbolic {

// The fields of an errata-table row (errata_table.hpp's ErrataRow without source and corrected).
struct ProgramEquationCheck {
  std::string equation;    // "(4.4)", "(4.5)", "sec. 4 orbital frame", "(4.2)", "(4.3)"
  std::string part;        // what of it: "eps_Z", "kinematics", "e_xi form", ...
  std::string status;      // "agrees" or "differs"
  std::string difference;  // the residual (printed − derived), simplified; "0" when it agrees
  std::string reading;     // how the transcription was read ("" if as printed)
  std::string checked;     // what was checked, in one line
  bool agrees() const { return status == "agrees"; }
};

// ε_Z° after (4.4) from Θ, ω_Z°, u°, p°, q°.
using GibbsProgramAcceleration =
    std::function<Vec3(const Vec3& theta, const Vec3& omega, const Vec3& u, const ex& p, const ex& q)>;
// E_Z° after (4.5) from N, Ω_Z°, U°, p°, q° (N⁻¹ = N̄/‖N‖).
using QuaternionProgramAcceleration =
    std::function<Quat(const Quat& N, const Quat& Omega, const Quat& U, const Quat& p, const Quat& q)>;
// ε_Z° (its i2 component) of the orbital frame from c, e, p, r, sin ϑ, ϑ̇.
using OrbitalProgramAcceleration =
    std::function<ex(const ex& c, const ex& e, const ex& p, const ex& r, const ex& sin_theta, const ex& theta_dot)>;

Vec3 printed_gibbs_program_acceleration(const Vec3& theta, const Vec3& omega, const Vec3& u,
                                        const ex& p, const ex& q);
Quat printed_quaternion_program_acceleration(const Quat& N, const Quat& Omega, const Quat& U,
                                             const Quat& p, const Quat& q);
ex printed_orbital_program_acceleration(const ex& c, const ex& e, const ex& p, const ex& r,
                                        const ex& sin_theta, const ex& theta_dot);

ProgramEquationCheck check_gibbs_reference_program(
    const GibbsProgramAcceleration& eps = printed_gibbs_program_acceleration);
ProgramEquationCheck check_quaternion_reference_program(
    const QuaternionProgramAcceleration& E = printed_quaternion_program_acceleration);
// Two rows: the kinematics (ω_Z° = ϑ̇ i2) and the printed ε_Z°.
std::vector<ProgramEquationCheck> check_orbital_program(
    const OrbitalProgramAcceleration& eps = printed_orbital_program_acceleration);

// The readings of (4.2)-(4.3) a test can mutate.
struct EulerRotationReading {
  int initial_sign = -1;         // (4.3): λ°(t0) = λ*°∘[cos(φ*/2) + sign·e_Z sin(φ*/2)]
  bool xi_by_conjugate = false;  // e_ξ = λ̄*°∘e_Z∘λ*° instead of λ*°∘e_Z∘λ̄*°
};
// Three rows: (4.2) e_Z form satisfies (4.1); (4.2) e_ξ form is the same motion; (4.3) reaches λ*°.
std::vector<ProgramEquationCheck> check_euler_rotation(const EulerRotationReading& reading = {});

// Every check above with the printed formulas, in the order of sec. 4.
std::vector<ProgramEquationCheck> check_program_equations();

}  // namespace etalon::symbolic
