#pragma once
// The reference (эталонные) forms of sec. 1 in the quaternion error variables:
//   (1.3)  N̈ + p∘Ṅ + q∘(N − 1) = 0,      N  = Λ∘λ̄° = ν/s,   ν  = λ∘λ̄°
//   (1.4)  N̈* + Ṅ*∘p* + (N* − 1)∘q* = 0,  N* = λ̄°∘Λ = ν*/s, ν* = λ̄°∘λ
// with Λ = λ/s the non-normalized attitude quaternion whose norm the controller state s tracks (2.28).
#include "symbolic/controlled_body.hpp"

#include <string>

namespace etalon::symbolic {

class ReferenceForm {
 public:
  enum class Kind { form_1_3, form_1_4 };
  explicit ReferenceForm(Kind kind) : kind_(kind) {}

  Kind kind() const { return kind_; }
  std::string number() const { return kind_ == Kind::form_1_3 ? "(1.3)" : "(1.4)"; }
  // The unit error quaternion ν or ν* of the body's and the program's attitude.
  Quat unit_error(const ControlledBody& b) const;
  // The variable of the form: N = ν/s or N* = ν*/s.
  Quat variable(const ControlledBody& b) const { return ex(1) / b.s * unit_error(b); }
  // The program's share of ε_X: ε_Z° (2.7) for (1.3), ν̄*∘ε_Z°∘ν* (2.8) for (1.4), as Hamilton products.
  Vec3 program_acceleration(const ControlledBody& b) const;
  // Left-hand side of the form for N, Ṅ, N̈ and quaternion gains p, q (scalar gains: p = p0, q = q0).
  Quat residual(const Quat& N, const Quat& N_dot, const Quat& N_ddot, const Quat& p,
                const Quat& q) const;

 private:
  Kind kind_;
};

}  // namespace etalon::symbolic
