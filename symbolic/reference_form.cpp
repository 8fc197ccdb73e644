#include "symbolic/reference_form.hpp"

#include <stdexcept>

namespace etalon::symbolic {

namespace {
Vec3 vec(const std::vector<ex>& c) { return Vec3{{c[0], c[1], c[2]}}; }
Quat quat(const std::vector<ex>& c) { return Quat{c[0], {{c[1], c[2], c[3]}}}; }
std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }
std::vector<ex> components(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }
}  // namespace

Vec3 skew_matrix_times(const Vec3& v, const Vec3& x) {
  return {{-v[2] * x[1] + v[1] * x[2], v[2] * x[0] - v[0] * x[2], -v[1] * x[0] + v[0] * x[1]}};
}

Vec3 diagonal_times(const Vec3& d, const Vec3& x) { return {{d[0] * x[0], d[1] * x[1], d[2] * x[2]}}; }

Quat hamilton_product(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          {{a[0] * b[1] + b[0] * a[1] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] + b[0] * a[2] + a[3] * b[1] - a[1] * b[3],
            a[0] * b[3] + b[0] * a[3] + a[1] * b[2] - a[2] * b[1]}}};
}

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
  return residual(x, xd, xdd, FormGains::of(b));
}

std::vector<ex> ReferenceForm::residual(const std::vector<ex>& x, const std::vector<ex>& xd,
                                        const std::vector<ex>& xdd, const FormGains& g) const {
  if (static_cast<int>(x.size()) != dimension() || xd.size() != x.size() || xdd.size() != x.size())
    throw std::logic_error("reference form " + number() + ": wrong dimension");
  switch (variable_) {
    case ErrorVariable::nu_v:
    case ErrorVariable::theta_xi:   // (1.1) ÿ + P0 ẏ + K(p_v) ẏ + Q0 y + K(q_v) y
      return components(vec(xdd) + diagonal_times(g.P0, vec(xd)) + skew_matrix_times(g.p_v, vec(xd)) +
                        diagonal_times(g.Q0, vec(x)) + skew_matrix_times(g.q_v, vec(x)));
    case ErrorVariable::nu_star_v:
    case ErrorVariable::theta_x:    // (1.2) z̈ + P0* ż − K(p_v*) ż + Q0* z − K(q_v*) z
      return components(vec(xdd) + diagonal_times(g.P0, vec(xd)) - skew_matrix_times(g.p_v, vec(xd)) +
                        diagonal_times(g.Q0, vec(x)) - skew_matrix_times(g.q_v, vec(x)));
    case ErrorVariable::N:          // (1.3) N̈ + p∘Ṅ + q∘(N − 1), x = μ = N − 1
      return components(quat(xdd) + hamilton_product(g.p, quat(xd)) + hamilton_product(g.q, quat(x)));
    case ErrorVariable::N_star:     // (1.4) N̈* + Ṅ*∘p* + (N* − 1)∘q*, x = μ* = N* − 1
      return components(quat(xdd) + hamilton_product(quat(xd), g.p) + hamilton_product(quat(x), g.q));
  }
  throw std::logic_error("unknown error variable");
}

}  // namespace etalon::symbolic
