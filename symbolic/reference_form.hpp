#pragma once
// The reference (эталонные) forms of sec. 1 in the error variables (MATH.md §3-§4):
//   (1.1)  ÿ + P0 ẏ + K(p_v) ẏ + Q0 y + K(q_v) y = 0,    y = ν_v or Θ_ξ = ν_v/ν0,  ν  = λ∘λ̄°
//   (1.2)  z̈ + P0* ż − K(p_v*) ż + Q0* z − K(q_v*) z = 0, z = ν*_v or Θ_X,       ν* = λ̄°∘λ
//   (1.3)  N̈ + p∘Ṅ + q∘(N − 1) = 0,      N  = Λ∘λ̄° = ν/s
//   (1.4)  N̈* + Ṅ*∘p* + (N* − 1)∘q* = 0,  N* = λ̄°∘Λ = ν*/s
// with Λ = λ/s the non-normalized attitude quaternion whose norm the controller state s tracks (2.28).
#include "symbolic/controlled_body.hpp"
#include "symbolic/law_shape.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

class ReferenceForm {
 public:
  explicit ReferenceForm(ErrorVariable variable) : variable_(variable) {}

  ErrorVariable error_variable() const { return variable_; }
  std::string number() const { return reference_form_number(variable_); }
  int dimension() const { return error_dimension(variable_); }
  // The unit error quaternion ν (δ variants) or ν* (Δ variants).
  Quat unit_error(const ControlledBody& b) const;
  // The form's homogeneous variable x: y or z for (1.1), (1.2); μ = N − 1 or N* − 1 for (1.3), (1.4).
  std::vector<ex> homogeneous_variable(const ControlledBody& b) const;
  // The same from a given unit error quaternion (ν or ν*) and state s (error coordinates).
  std::vector<ex> homogeneous_variable(const Quat& unit_error, const ex& s) const;
  // The program's share of ε_X: ε_Z° (2.7) for the δ variants, ν̄*∘ε_Z°∘ν* (2.8) for the Δ variants.
  Vec3 program_acceleration(const ControlledBody& b) const;
  // The same with the unit error ν* given (for the Δ variants; ignored for δ).
  Vec3 program_acceleration(const ControlledBody& b, const Quat& nu_star) const;
  // Left-hand side of the form for x, ẋ, ẍ with the body's gains.
  std::vector<ex> residual(const std::vector<ex>& x, const std::vector<ex>& x_dot,
                           const std::vector<ex>& x_ddot, const ControlledBody& b) const;

 private:
  ErrorVariable variable_;
};

}  // namespace etalon::symbolic
