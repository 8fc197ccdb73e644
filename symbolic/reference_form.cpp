#include "symbolic/reference_form.hpp"

#include <stdexcept>

namespace etalon::symbolic {

namespace {
Vec3 vec(const std::vector<ex>& c) { return Vec3{{c[0], c[1], c[2]}}; }
Quat quat(const std::vector<ex>& c) { return Quat{c[0], {{c[1], c[2], c[3]}}}; }
std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }
std::vector<ex> components(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }
}  // namespace

Quat ReferenceForm::unit_error(const ControlledBody& b) const {
  return inertial_error(variable_) ? b.lambda * conj(b.lambda_p) : conj(b.lambda_p) * b.lambda;
}

std::vector<ex> ReferenceForm::homogeneous_variable(const ControlledBody& b) const {
  return homogeneous_variable(unit_error(b), b.s);
}

std::vector<ex> ReferenceForm::homogeneous_variable(const Quat& nu, const ex& s) const {
  switch (variable_) {
    case ErrorVariable::nu_v:
    case ErrorVariable::nu_star_v: return components(nu.v);
    case ErrorVariable::theta_xi:
    case ErrorVariable::theta_x: return components(ex(1) / nu.w * nu.v);   // Θ = ν_v/ν0
    case ErrorVariable::N:
    case ErrorVariable::N_star: return components(ex(1) / s * nu - Quat::from_scalar(1));
  }
  throw std::logic_error("unknown error variable");
}

Vec3 ReferenceForm::program_acceleration(const ControlledBody& b) const {
  return program_acceleration(b, conj(b.lambda_p) * b.lambda);
}

Vec3 ReferenceForm::program_acceleration(const ControlledBody& b, const Quat& nu) const {
  if (inertial_error(variable_)) return b.eps_z;                     // (2.7)
  return (conj(nu) * Quat::from_vector(b.eps_z) * nu).v;             // (2.8)
}

std::vector<ex> ReferenceForm::residual(const std::vector<ex>& x, const std::vector<ex>& xd,
                                        const std::vector<ex>& xdd, const ControlledBody& b) const {
  if (static_cast<int>(x.size()) != dimension())
    throw std::logic_error("reference form " + number() + ": wrong dimension");
  switch (variable_) {
    case ErrorVariable::nu_v:
    case ErrorVariable::theta_xi:   // (1.1)
      return components(vec(xdd) + matrix_gain_times(b.P0, b.p_v, +1, vec(xd)) +
                        matrix_gain_times(b.Q0, b.q_v, +1, vec(x)));
    case ErrorVariable::nu_star_v:
    case ErrorVariable::theta_x:    // (1.2)
      return components(vec(xdd) + matrix_gain_times(b.P0, b.p_v, -1, vec(xd)) +
                        matrix_gain_times(b.Q0, b.q_v, -1, vec(x)));
    case ErrorVariable::N:          // (1.3), x = μ = N − 1
      return components(quat(xdd) + b.p * quat(xd) + b.q * quat(x));
    case ErrorVariable::N_star:     // (1.4), x = μ* = N* − 1
      return components(quat(xdd) + quat(xd) * b.p + quat(x) * b.q);
  }
  throw std::logic_error("unknown error variable");
}

}  // namespace etalon::symbolic
