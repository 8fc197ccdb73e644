#pragma once
// What distinguishes the laws of the paper besides their formulas: the error variable whose closed
// loop is a reference form (sec. 1), the structure of the gains, and the controller states. Every
// stage (prover, derivation, errata, generator, generated catalogue, runtime) reads these from here.
#include <string>

namespace etalon::symbolic {

// The variable a law drives to its reference form, docs/math.md §3-§4:
//   nu_v      ν_v,  ν = λ∘λ̄° (ξ axes)          -> (1.1)
//   theta_xi  Θ_ξ = ν_v/ν0                       -> (1.1)
//   nu_star_v ν*_v, ν* = λ̄°∘λ (X axes)          -> (1.2)
//   theta_x   Θ_X = ν*_v/ν*0                     -> (1.2)
//   N         N  = ν/s  (non-normalized, (2.28)) -> (1.3)
//   N_star    N* = ν*/s                          -> (1.4)
enum class ErrorVariable { nu_v, theta_xi, nu_star_v, theta_x, N, N_star };

// scalar: p0, q0 (the special case (2.10) of both others); matrix: P0 = diag(p0_1..3) + K(p_v),
// Q0 = diag(q0_1..3) + K(q_v); quaternion: p = p0 + p_v, q = q0 + q_v.
enum class GainStructure { scalar, matrix, quaternion };

// none, or the two auxiliary states of the regular laws: s = |N*|⁻¹ (2.28) and ω0, the scalar part
// of the four-dimensional rate Ω_X = ω0 + ω_X.
enum class ControllerStates { none, s_omega0 };

struct LawShape {
  ErrorVariable variable;
  GainStructure gains;
  ControllerStates states() const {
    return variable == ErrorVariable::N || variable == ErrorVariable::N_star
               ? ControllerStates::s_omega0
               : ControllerStates::none;
  }
};

std::string to_string(ErrorVariable v);    // "nu_v", ..., "N_star"
std::string to_string(GainStructure g);    // "scalar", "matrix", "quaternion"
std::string to_string(ControllerStates s); // "none", "s_omega0"
// "(1.1)" ... "(1.4)"
std::string reference_form_number(ErrorVariable v);
// True for the δ variants (error in inertial axes: ν_v, Θ_ξ, N), false for the Δ variants.
bool inertial_error(ErrorVariable v);
// Components of the form's homogeneous variable: 3 for (1.1), (1.2); 4 (μ = N − 1) for (1.3), (1.4).
int error_dimension(ErrorVariable v);

}  // namespace etalon::symbolic

namespace etalon::symbolic {
// Every value, in declaration order (the generated enums are printed from these).
inline constexpr ErrorVariable kErrorVariables[] = {ErrorVariable::nu_v,      ErrorVariable::theta_xi,
                                                    ErrorVariable::nu_star_v, ErrorVariable::theta_x,
                                                    ErrorVariable::N,         ErrorVariable::N_star};
inline constexpr GainStructure kGainStructures[] = {GainStructure::scalar, GainStructure::matrix,
                                                    GainStructure::quaternion};
}  // namespace etalon::symbolic
