#pragma once
// Bridges between Eigen::Quaterniond and the scalar-first layout of MATH.md sec. 1 and generated/.
// Eigen's quaternion product is the Hamilton product a∘b of MATH.md; Eigen stores (x, y, z, w), so
// every conversion to or from raw arrays goes through here.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

// A quaternion counts as unit when its tensor |q| = (q0² + q1² + q2² + q3²)^{1/2} is this close to 1.
inline constexpr double unit_quaternion_tolerance = 1e-9;

// (q0, q1, q2, q3), scalar first.
Eigen::Vector4d to_vector4(const Eigen::Quaterniond& q);
Eigen::Quaterniond from_vector4(const Eigen::Vector4d& v);
void to_array(const Eigen::Quaterniond& q, double out[4]);
Eigen::Quaterniond from_array(const double in[4]);

// Hamilton product a∘b and inverse a⁻¹ = ā/‖a‖ of general (not necessarily unit) quaternions,
// scalar first, as the transients of sec. 3 use them.
Eigen::Vector4d quaternion_product(const Eigen::Vector4d& a, const Eigen::Vector4d& b);
Eigen::Vector4d quaternion_inverse(const Eigen::Vector4d& a);

// The quaternion a0 + v (a 3-vector is the quaternion with zero scalar part, MATH.md sec. 1).
Eigen::Quaterniond make_quaternion(double a0, const Eigen::Vector3d& v);
inline Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return make_quaternion(0.0, v); }
// q̄∘v∘q: v re-expressed in the frame q turns into (e.g. ω_Z° in body axes with q = ν*, (5.8)).
inline Eigen::Vector3d rotate_by_conjugate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  return (q.conjugate() * pure(v) * q).vec();
}

// Throws std::invalid_argument naming `name` unless q is finite and | |q| − 1 | ≤ tolerance.
const Eigen::Quaterniond& require_unit(const Eigen::Quaterniond& q, const char* name);

// exp(ω dt / 2): the exact solution increment of 2 q̇ = q∘ω for ω held constant over dt,
// q(t + dt) = q(t)∘rotation_increment(ω, dt). Unit by construction.
Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& omega, double dt);

}  // namespace etalon
