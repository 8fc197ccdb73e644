#pragma once
// A law of the generated catalogue, as flight code uses it: looked up once (by id or equation
// numbers), then evaluated through its generated kernel with checked inputs. Its formulas live only
// in generated/; this front end converts, validates and checks the outputs.
#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace etalon {

using generated::ErrorVariable;

// The error variable's name: "nu_v", "theta_xi", "nu_star_v", "theta_x", "N", "N_star" (ν_v, Θ_ξ,
// ν*_v, Θ_X, N, N* of sec. 2).
const char* to_string(ErrorVariable variable);

// Controller states (s, ω0) of the regular laws, in RegularStates order; unused entries stay 0.
using LawStates = Eigen::Vector2d;

struct LawOutput {
  Eigen::Vector3d eps_x;       // ε_X, required absolute angular acceleration, body axes
  Eigen::Vector3d torque;      // U_X (2.9), body axes
  Eigen::Vector2d state_rate;  // (ṡ, ω̇0) for the regular laws; zero without states
};

// The reference form's homogeneous variable and its rate at one instant: μ = N − 1 (or N* − 1),
// four components, for (1.3), (1.4); y or z (first three, the fourth 0) for (1.1), (1.2).
struct ErrorState {
  Eigen::Vector4d x;
  Eigen::Vector4d x_dot;
};

// Singular and regular laws. ν_v, Θ_ξ, ν*_v, Θ_X laws divide by ν0 = (λ̄°∘λ)0 = cos(φ/2) (the
// Gibbs vector Θ = ν_v/ν0 is undefined at φ = 180°, the ν_v laws take it through their reference
// form): singular_at_180(). They fail safe: Law::evaluate and Law::error refuse, with
// std::invalid_argument naming |ν0|, the margin and the law, any state with |ν0| < margin
// (singularity_margin(), 1e-3 unless set by with_singularity_margin), so no torque is formed from a
// near-zero divisor. Their closed loop is the linear reference form only while ν0 keeps its sign:
// start them well inside the hemisphere (the cross-check uses 150°).
//
// The N, N* laws (sec. 2.3, 5) never refuse: they divide by nothing that vanishes on the unit
// sphere. At φ = 180° (ν0 = 0) their μ = N − 1 (or N* − 1) is finite and the reference form drives
// it to 0 like any other start. With ν0 < 0 (φ > 180°: λ and −λ are the same attitude, but not the
// same quaternion) the law, which has no memory, still drives N (N*) → +1, never → −1: given such
// a λ it would turn the body the long way round (by φ, not by the shorter 360° − φ), and from
// λ = −λ° exactly it would need N to pass through 0 (s → ∞). The onboard controller and the
// simulators therefore start every run with λ in λ°'s hemisphere (ν0 ≥ 0; in_hemisphere_of,
// onboard_controller.hpp), so the body turns the short way.
class Law {
 public:
  static constexpr double default_singularity_margin = 1e-3;

  explicit Law(const generated::LawEntry& entry) : entry_(&entry) {}
  // By id ("law_5_7_5_12") or equation numbers ("(5.7)-(5.12)"); std::invalid_argument naming the
  // key and the catalogue's ids otherwise.
  static Law find(const std::string& id_or_equations);
  // Every law of generated/catalogue.hpp, ordered by equation numbers.
  static std::vector<Law> catalogue();

  const char* id() const noexcept { return entry_->id; }
  const char* equations() const noexcept { return entry_->equations; }
  const char* title() const noexcept { return entry_->title; }
  const char* reference_form() const noexcept { return entry_->reference_form; }
  ErrorVariable error_variable() const noexcept { return entry_->error_variable; }
  GainStructure gain_structure() const noexcept { return entry_->gains; }
  int state_count() const noexcept { return entry_->state_count; }
  int error_dimension() const noexcept { return entry_->error_dimension; }
  int operations() const noexcept { return entry_->operations; }
  // δ variants (ν_v, Θ_ξ, N: error in inertial axes, rate error δω_X = ω_X − ω_Z°) or Δ variants
  // (ν*_v, Θ_X, N*: error in body axes, rate error Δω_X = ω_X − ν̄*∘ω_Z°∘ν*).
  bool inertial_error() const noexcept {
    return error_variable() == ErrorVariable::nu_v || error_variable() == ErrorVariable::theta_xi ||
           error_variable() == ErrorVariable::N;
  }
  const generated::LawEntry& entry() const noexcept { return *entry_; }
  // True for the laws whose error variable is ν_v, Θ_ξ, ν*_v or Θ_X (they divide by ν0).
  bool singular_at_180() const noexcept {
    return error_variable() == ErrorVariable::nu_v || error_variable() == ErrorVariable::theta_xi ||
           error_variable() == ErrorVariable::nu_star_v || error_variable() == ErrorVariable::theta_x;
  }
  // The smallest |ν0| a singular law accepts (default 1e-3); unused by the regular laws.
  double singularity_margin() const noexcept { return margin_; }
  // The same law with another margin: finite and in [0, 1), else std::invalid_argument naming it.
  // With 0 a singular law evaluates up to ν0 = 0 itself, where its kernel's division gives a
  // non-finite value that evaluate() reports as std::runtime_error (never returned as a torque).
  Law with_singularity_margin(double margin) const;
  // The states at the start of sec. 5: s(0) = 1, ω0(0) = 0 (zeros without states).
  LawStates initial_states() const;

  // The law at the body state (λ, ω_X), the program sample, the controller states, the gains and
  // the external torque M_X it compensates. Throws std::invalid_argument naming the input unless
  // λ and λ° are unit within unit_quaternion_tolerance (the kernel then sees them normalized), rates, ε_Z° and M finite, s finite and > 0, ω0 finite, the gains of the
  // law's structure and, for a singular law, |ν0| ≥ singularity_margin() ("law law_99_1 is singular
  // at phi = 180 deg: |nu0| = 1.7e-05 is below its margin 0.001"); std::runtime_error naming the
  // output if the kernel returns a non-finite value.
  LawOutput evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                     const ProgramSample& program, const LawStates& states, const LawGains& gains,
                     const InertiaTensor& inertia, const Eigen::Vector3d& M) const;
  // The reference form's variable and its rate (generated error kernel), same checks.
  ErrorState error(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                   const ProgramSample& program, const LawStates& states,
                   const LawGains& gains) const;

  // The same law of the catalogue (whatever its singularity margin).
  friend bool operator==(const Law& a, const Law& b) { return a.entry_ == b.entry_; }
  friend bool operator!=(const Law& a, const Law& b) { return !(a == b); }

 private:
  bool surely_valid(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                    const ProgramSample& program, const LawStates& states,
                    const LawGains& gains) const;
  // The checks above, each naming its value; out of line, run only when surely_valid fails.
  [[gnu::noinline, gnu::cold]] void require_inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& states,
                      const LawGains& gains) const;
  const generated::LawEntry* entry_;
  double margin_ = default_singularity_margin;
};

}  // namespace etalon
