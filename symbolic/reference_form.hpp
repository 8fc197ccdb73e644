#pragma once
// The reference (эталонные) forms of sec. 1 in the error variables (docs/math.md §3-§4):
//   (1.1)  ÿ + P0 ẏ + K(p_v) ẏ + Q0 y + K(q_v) y = 0,    y = ν_v or Θ_ξ = ν_v/ν0,  ν  = λ∘λ̄°
//   (1.2)  z̈ + P0* ż − K(p_v*) ż + Q0* z − K(q_v*) z = 0, z = ν*_v or Θ_X,       ν* = λ̄°∘λ
//   (1.3)  N̈ + p∘Ṅ + q∘(N − 1) = 0,      N  = Λ∘λ̄° = ν/s
//   (1.4)  N̈* + Ṅ*∘p* + (N* − 1)∘q* = 0,  N* = λ̄°∘Λ = ν*/s
// with Λ = λ/s the non-normalized attitude quaternion whose norm the controller state s tracks (2.28).
// The forms are transcribed here from the paper's formulas with their own operators (below), not
// through the helpers of quaternion.hpp the laws are built from: a mistake in a helper then shows in
// the proof instead of cancelling between a law and its form.
#include "symbolic/controlled_body.hpp"
#include "symbolic/law_shape.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

// The forms' operators, written out as docs/math.md §1 defines them: K(v) x with the skew matrix
// K(v) = [[0, −v3, v2], [v3, 0, −v1], [−v2, v1, 0]] (K(v) x = v × x), diag(d) x, and the Hamilton
// product a∘b = a0 b0 − a_v·b_v + a0 b_v + b0 a_v + a_v × b_v in components.
Vec3 skew_matrix_times(const Vec3& v, const Vec3& x);
Vec3 diagonal_times(const Vec3& d, const Vec3& x);
Quat hamilton_product(const Quat& a, const Quat& b);

// The gains a form is written in: diag(P0) + K(p_v), diag(Q0) + K(q_v) for (1.1), (1.2) (P0*, p_v*,
// ... for (1.2)); the quaternions p, q (p*, q*) for (1.3), (1.4).
struct FormGains {
  Vec3 P0, p_v, Q0, q_v;
  Quat p, q;
  static FormGains of(const ControlledBody& b) { return {b.P0, b.p_v, b.Q0, b.q_v, b.p, b.q}; }
};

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
  std::vector<ex> residual(const std::vector<ex>& x, const std::vector<ex>& x_dot,
                           const std::vector<ex>& x_ddot, const FormGains& gains) const;

 private:
  ErrorVariable variable_;
};

}  // namespace etalon::symbolic
