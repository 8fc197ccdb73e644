#include "etalon/runtime/flight/quaternion.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

Eigen::Vector4d to_vector4(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Quaterniond from_vector4(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return to_vector4(from_vector4(a) * from_vector4(b));
}

Eigen::Vector4d quaternion_inverse(const Eigen::Vector4d& a) {
  return Eigen::Vector4d(a[0], -a[1], -a[2], -a[3]) / a.squaredNorm();
}

void to_array(const Eigen::Quaterniond& q, double out[4]) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

Eigen::Quaterniond from_array(const double in[4]) { return {in[0], in[1], in[2], in[3]}; }

Eigen::Quaterniond make_quaternion(double a0, const Eigen::Vector3d& v) {
  return {a0, v.x(), v.y(), v.z()};
}

const Eigen::Quaterniond& require_unit(const Eigen::Quaterniond& q, const char* name) {
  const Eigen::Vector4d v = to_vector4(q);
  if (!v.allFinite())
    throw std::invalid_argument(std::string(name) + " must be finite, got " + format_vector(v));
  const double tensor = v.norm();
  if (!(std::abs(tensor - 1.0) <= unit_quaternion_tolerance))
    throw std::invalid_argument(std::string(name) + " must be a unit quaternion, got " +
                                format_vector(v) + " with |" + name +
                                "| = " + format_number(tensor) + " (unit within " +
                                format_number(unit_quaternion_tolerance) + ")");
  return q;
}

Eigen::Quaterniond normalized_unit(const Eigen::Quaterniond& q, const char* name) {
  return require_unit(q, name).normalized();
}

Eigen::Quaterniond in_hemisphere_of(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference) {
  if (q.dot(reference) >= 0) return q;
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& omega, double dt) {
  require_finite(omega, "omega");
  require_finite(dt, "dt");
  // exp(v) = cos|v| + v sin|v| / |v|, v = ω dt / 2; the series of sin(x)/x keeps small |v| exact.
  const Eigen::Vector3d v = 0.5 * dt * omega;
  const double x = v.norm();
  if (x < 1e-4) return make_quaternion(std::cos(x), (1.0 - x * x / 6.0) * v);
  // One argument reduction for both (glibc's sincos gives sin's and cos's results to the bit).
  double sin_x = 0, cos_x = 0;
  ::sincos(x, &sin_x, &cos_x);
  return make_quaternion(cos_x, (sin_x / x) * v);
}


Eigen::Quaterniond coning_increment(const Eigen::Vector3d& omega_a, const Eigen::Vector3d& omega_b,
                                    double dt, double tau) {
  require_finite(omega_a, "omega_a");
  require_finite(omega_b, "omega_b");
  require_positive(dt, "dt");
  require_finite(tau, "tau");
  const Eigen::Vector3d c = (omega_b - omega_a) / dt;
  const Eigen::Vector3d phi =
      tau * omega_a + 0.5 * tau * tau * c + (tau * tau * tau / 12.0) * omega_a.cross(c);
  return rotation_increment(phi, 1.0);
}

double error_angle(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program) {
  const Eigen::Quaterniond nu = program.conjugate() * lambda;
  return 2 * std::atan2(nu.vec().norm(), std::abs(nu.w()));
}

}  // namespace etalon
