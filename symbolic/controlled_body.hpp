#pragma once
// The controlled rigid body of docs/math.md §2 as symbols, for one law shape: attitude λ, body rate ω_X,
// full symmetric inertia tensor J (six symbols), free external torque M_X, free program motion
// (λ°, ω_Z°, ε_Z°), the gains of the shape's structure and, for the regular laws, the controller
// states s, ω0. Also the closed-loop vector field along which time derivatives are taken.
#include "symbolic/kernel_interface.hpp"
#include "symbolic/quaternion.hpp"

#include <string>
#include <utility>
#include <vector>

namespace etalon::symbolic {

struct Input {
  GiNaC::symbol symbol;
  std::string c_name;   // how the generated function reads it, e.g. "in.lambda[0]"
};

class ControlledBody {
 public:
  explicit ControlledBody(const LawShape& shape);

  LawShape shape;
  Quat lambda;        // λ: body X relative to inertial ξ (unit)
  Vec3 omega_x;       // ω_X
  Quat lambda_p;      // λ°: program Z relative to ξ (unit)
  Vec3 omega_z;       // ω_Z°
  Vec3 eps_z;         // ε_Z° = dω_Z°/dt
  std::array<ex, 6> J;  // J11 J22 J33 J12 J13 J23
  Vec3 M;             // M_X
  // Controller states: symbols for ControllerStates::s_omega0, else s = 1, ω0 = 0 (no state).
  ex s = 1, omega0 = 0;
  // Gains, every structure seen through the forms that use it: the quaternion p, q of (1.3), (1.4)
  // and the diagonal-plus-skew P0 + K(p_v), Q0 + K(q_v) of (1.1), (1.2). Scalar gains fill both
  // by (2.10): p = p0, P0 = p0 E, p_v = 0. p0, q0 are the scalar parts (scalar and quaternion gains).
  ex p0 = 0, q0 = 0;
  Quat p, q;
  Vec3 P0, p_v, Q0, q_v;
  // The error coordinates' symbols (error_coordinates.hpp): n, the unit error quaternion, and d,
  // the rate error. Not inputs: made once per body so every stage speaks of the same n and d.
  Quat n;
  Vec3 d;

  // Inputs of the generated function, in signature order (kernel_interface.hpp).
  const std::vector<Input>& inputs() const { return inputs_; }
  const GiNaC::symbol& sym(const std::string& c_name) const;
  // The symbols of the controller states, in RegularStates order (empty without states).
  std::vector<GiNaC::symbol> state_symbols() const;
  // The symbols of the gains, in the order of their input struct.
  std::vector<GiNaC::symbol> gain_symbols() const;
  // λ0 and λ°0 with the rest of their quaternions: the unit-norm constraints of (5.1) and (4.1).
  std::vector<std::pair<GiNaC::symbol, ex>> unit_constraints() const;

  // Euler's equations J ω̇ + ω × Jω = U + M solved for ω̇ with the given torque (no ω̇ = ε assumed).
  Vec3 angular_acceleration(const Vec3& torque) const;

 private:
  std::vector<Input> inputs_;
  std::vector<GiNaC::symbol> states_, gains_;
};

// dx/dt along a vector field: pairs (state symbol, its rate).
using VectorField = std::vector<std::pair<GiNaC::symbol, ex>>;
ex time_derivative(const ex& f, const VectorField& field);
Quat time_derivative(const Quat& f, const VectorField& field);

// The closed-loop field: (5.1) 2λ̇ = λ∘ω_X, Euler's ω̇_X, (4.1) 2λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z°, and the
// controller states' rates (as many as the body has states). ε_Z° and M_X stay free: the laws hold
// for any program and any disturbance.
VectorField closed_loop_field(const ControlledBody& body, const Vec3& omega_dot,
                              const std::vector<ex>& state_rates);

}  // namespace etalon::symbolic
