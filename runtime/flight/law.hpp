#pragma once
// A law of the generated catalogue, as flight code uses it: looked up once (by id or equation
// numbers), then evaluated through its generated kernel with checked inputs. Its formulas live only
// in generated/; this front end converts, validates and checks the outputs.
#include "generated/law_interface.hpp"
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/law_gains.hpp"
#include "runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace etalon {

using generated::ErrorVariable;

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

class Law {
 public:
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
  // The states at the start of sec. 5: s(0) = 1, ω0(0) = 0 (zeros without states).
  LawStates initial_states() const;

  // The law at the body state (λ, ω_X), the program sample, the controller states, the gains and
  // the external torque M_X it compensates. Throws std::invalid_argument naming the input unless
  // λ and λ° are unit, rates, ε_Z° and M finite, s finite and > 0, ω0 finite, and the gains of the
  // law's structure; std::runtime_error naming the output if the kernel returns a non-finite value.
  LawOutput evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                     const ProgramSample& program, const LawStates& states, const LawGains& gains,
                     const InertiaTensor& inertia, const Eigen::Vector3d& M) const;
  // The reference form's variable and its rate (generated error kernel), same checks.
  ErrorState error(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                   const ProgramSample& program, const LawStates& states,
                   const LawGains& gains) const;

  friend bool operator==(const Law& a, const Law& b) { return a.entry_ == b.entry_; }
  friend bool operator!=(const Law& a, const Law& b) { return !(a == b); }

 private:
  void require_inputs(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& states,
                      const LawGains& gains) const;
  const generated::LawEntry* entry_;
};

}  // namespace etalon
