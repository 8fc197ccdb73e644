#pragma once
// A smooth external torque M_X(t, λ, ω_X) for the Simbody cross-check: Simbody applies it to the
// body as a separate force, and the law is told the same M (an ExternalTorque,
// runtime/flight/external_torque.hpp) so that (5.6)/(5.12) compensate it.
#include "etalon/runtime/flight/external_torque.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

// Constant, time-periodic, attitude-dependent and rate-dependent parts, body axes:
//   M_X = bias + amplitude · sin(frequency t)
//         + gradient · c × (J c),   c = R(λ)ᵀ direction_xi  (gravity-gradient shape; gradient ~ 3n²)
//         + rate_gain · ω_X
// J is the body's inertia tensor, direction_xi a unit vector fixed in ξ.
struct SampleDisturbance {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
  double frequency = 0;
  double gradient = 0;
  Eigen::Vector3d direction_xi = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rate_gain = Eigen::Matrix3d::Zero();

  Eigen::Vector3d operator()(double t, const Eigen::Quaterniond& lambda,
                             const Eigen::Vector3d& omega_x) const;
};

}  // namespace etalon
