#pragma once
// Adapters between Simbody's Free-mobilizer conventions and the project's (docs/math.md sec. 1).
//
// Simbody, MobilizedBody::Free with ground as parent and coincident frames:
//   q[0..3]  quaternion of B in G, scalar first (not kept exactly unit between projections),
//   u[0..2]  angular velocity w_GB expressed in GROUND axes,
//   body torques handed to applyBodyTorque() are in GROUND axes.
// Project: λ is the attitude of X (body) in ξ (inertial = ground), v_ξ = λ∘v_X∘λ̄, so R(λ) = R_GB;
//   ω_X = R_GBᵀ w_GB, U_X in body axes, torque_G = R_GB U_X.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Simbody.h>

namespace etalon::simbody_frames {

inline SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// Inertia about the body origin (= mass centre), body axes, from the full symmetric matrix.
// Simbody's six-argument form takes the matrix entries themselves (xx yy zz xy xz yz).
inline SimTK::Inertia to_simbody_inertia(const Eigen::Matrix3d& J) {
  return SimTK::Inertia(J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2));
}

// λ from the integrated mobilizer quaternion: normalised, sign kept (it is continuous in time,
// unlike a quaternion re-extracted from the rotation matrix).
inline Eigen::Quaterniond attitude(const SimTK::MobilizedBody::Free& body, const SimTK::State& state) {
  const SimTK::Vec7& q = body.getQ(state);
  Eigen::Quaterniond lambda(q[0], q[1], q[2], q[3]);
  lambda.normalize();
  return lambda;
}

// ω_X = R_GBᵀ w_GB (state realized to Velocity).
inline Eigen::Vector3d body_rate_in_body_axes(const SimTK::MobilizedBody& body,
                                              const SimTK::State& state) {
  const SimTK::Rotation& R_GB = body.getBodyRotation(state);
  return to_eigen(~R_GB * body.getBodyAngularVelocity(state));
}

// Angular acceleration in body axes, ω̇_X = R_GBᵀ ẇ_GB (the transport term ω×ω vanishes);
// state realized to Acceleration.
inline Eigen::Vector3d body_acceleration_in_body_axes(const SimTK::MobilizedBody& body,
                                                      const SimTK::State& state) {
  const SimTK::Rotation& R_GB = body.getBodyRotation(state);
  return to_eigen(~R_GB * body.getBodyAngularAcceleration(state));
}

// Adds the body-axes torque U_X to bodyForcesInG as torque_G = R_GB U_X (state realized to Position).
inline void apply_body_axes_torque(const SimTK::MobilizedBody& body, const SimTK::State& state,
                                   const Eigen::Vector3d& torque_x,
                                   SimTK::Vector_<SimTK::SpatialVec>& bodyForcesInG) {
  const SimTK::Rotation& R_GB = body.getBodyRotation(state);
  body.applyBodyTorque(state, R_GB * to_simtk(torque_x), bodyForcesInG);
}

// Sets q from λ (origin at ground origin) and u from ω_X (zero translational velocity).
inline void set_attitude_and_rate(const SimTK::MobilizedBody::Free& body, SimTK::State& state,
                                  const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x) {
  const Eigen::Quaterniond l = lambda.normalized();
  body.setQ(state, SimTK::Vec7(l.w(), l.x(), l.y(), l.z(), 0, 0, 0));
  const Eigen::Vector3d w_g = l.toRotationMatrix() * omega_x;
  body.setU(state, SimTK::Vec6(w_g.x(), w_g.y(), w_g.z(), 0, 0, 0));
}

}  // namespace etalon::simbody_frames
