#pragma once
// Bridges between Eigen::Quaterniond and the scalar-first layout of docs/math.md sec. 1 and generated/.
// Eigen's quaternion product is the Hamilton product a∘b of docs/math.md; Eigen stores (x, y, z, w), so
// every conversion to or from raw arrays goes through here.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

// The one quaternion-norm tolerance of the runtime: a quaternion counts as unit when its tensor
// |q| = (q0² + q1² + q2² + q3²)^{1/2} is this close to 1. Every entry point that takes an attitude
// (Law::evaluate/error, OnboardController's constructor, reset and update, the simulators) refuses
// a quaternion beyond it and works with q/|q| within it, so what was accepted once is accepted
// again after any number of steps.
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

// The quaternion a0 + v (a 3-vector is the quaternion with zero scalar part, docs/math.md sec. 1).
Eigen::Quaterniond make_quaternion(double a0, const Eigen::Vector3d& v);
inline Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return make_quaternion(0.0, v); }
// q̄∘v∘q: v re-expressed in the frame q turns into (e.g. ω_Z° in body axes with q = ν*, (5.8)).
inline Eigen::Vector3d rotate_by_conjugate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  return (q.conjugate() * pure(v) * q).vec();
}

// Throws std::invalid_argument naming `name` unless q is finite and | |q| − 1 | ≤ tolerance.
const Eigen::Quaterniond& require_unit(const Eigen::Quaterniond& q, const char* name);
// require_unit, then q/|q|: the normalized attitude entry points work with.
Eigen::Quaterniond normalized_unit(const Eigen::Quaterniond& q, const char* name);

// q or −q (the same attitude), whichever has a non-negative 4-D dot product with `reference`:
// the hemisphere choice that puts the error quaternion λ̄°∘λ at ν0 ≥ 0 (φ ≤ 180°) at the start
// of a run (OnboardController, the continuous and Simbody loops, the exact transient).
Eigen::Quaterniond in_hemisphere_of(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference);

// The attitude error angle φ ∈ [0, π] between λ and λ° (λ and −λ alike), by atan2 from
// ν* = λ̄°∘λ = cos(φ/2) + e sin(φ/2) (accurate near 0, where acos is not). Radians.
double error_angle(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program);

// exp(ω dt / 2): the exact solution increment of 2 q̇ = q∘ω for ω held constant over dt,
// q(t + dt) = q(t)∘rotation_increment(ω, dt). Unit by construction.
Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& omega, double dt);

// The attitude increment over [0, tau] of 2 q̇ = q∘ω(t) for the rate interpolated linearly
// between two gyro samples, ω(t) = ω_a + (ω_b − ω_a) t / dt: exp(φ/2) with the rotation vector
// from the Bortz equation φ̇ = ω + ½ φ × ω to third order,
//   φ(τ) = ω_a τ + c τ²/2 + (τ³/12) ω_a × c,   c = (ω_b − ω_a)/dt,
// so φ(dt) = (ω_a + ω_b) dt/2 + (dt²/12) ω_a × ω_b (the two-sample coning correction). Its error
// is O(dt³) per step for a smooth rate (second order over a run). Unit by construction.
Eigen::Quaterniond coning_increment(const Eigen::Vector3d& omega_a, const Eigen::Vector3d& omega_b,
                                    double dt, double tau);

}  // namespace etalon
