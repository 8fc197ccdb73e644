#pragma once
// The controlled rigid body of MATH.md §2 as symbols: attitude λ, body rate ω_X, full symmetric
// inertia tensor J (six symbols), free external torque M_X, free program motion (λ°, ω_Z°, ε_Z°),
// controller states s, ω0 and scalar gains p0, q0. Also the closed-loop vector field along which time
// derivatives are taken by the chain rule.
#include "symbolic/quaternion.hpp"

#include <string>
#include <utility>
#include <vector>

namespace etalon::symbolic {

struct Input {
  GiNaC::symbol symbol;
  std::string c_name;   // how the generated function reads it, e.g. "lambda[0]"
};

class ControlledBody {
 public:
  ControlledBody();

  Quat lambda;        // λ: body X relative to inertial ξ (unit)
  Vec3 omega_x;       // ω_X
  Quat lambda_p;      // λ°: program Z relative to ξ (unit)
  Vec3 omega_z;       // ω_Z°
  Vec3 eps_z;         // ε_Z° = dω_Z°/dt
  ex s, omega0;       // controller states
  ex p0, q0;          // gains
  std::array<ex, 6> J;  // J11 J22 J33 J12 J13 J23
  Vec3 M;             // M_X

  // Inputs of the generated function, in signature order.
  const std::vector<Input>& inputs() const { return inputs_; }
  const GiNaC::symbol& sym(const std::string& c_name) const;
  // λ0 and λ°0 with the rest of their quaternions: the unit-norm constraints of (5.1) and (4.1).
  std::vector<std::pair<GiNaC::symbol, ex>> unit_constraints() const;

  // Euler's equations J ω̇ + ω × Jω = U + M solved for ω̇ with the given torque (no ω̇ = ε assumed).
  Vec3 angular_acceleration(const Vec3& torque) const;

 private:
  std::vector<Input> inputs_;
};

// dx/dt along a vector field: pairs (state symbol, its rate).
using VectorField = std::vector<std::pair<GiNaC::symbol, ex>>;
ex time_derivative(const ex& f, const VectorField& field);
Quat time_derivative(const Quat& f, const VectorField& field);

// The closed-loop field: (5.1) 2λ̇ = λ∘ω_X, Euler's ω̇_X, (4.1) 2λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z°, and the
// controller's ṡ, ω̇0. ε_Z° and M_X stay free: the laws hold for any program and any disturbance.
VectorField closed_loop_field(const ControlledBody& body, const Vec3& omega_dot, const ex& s_dot,
                              const ex& omega0_dot);

}  // namespace etalon::symbolic
