#pragma once
// The controlled rigid body of sec. 2, the plant the simulators integrate:
// kinematics (5.1) 2 λ̇ = λ∘ω_X and Euler's equations J ω̇_X + ω_X × J ω_X = U_X + M_X.
#include "etalon/runtime/flight/inertia_tensor.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

// λ̇ = ½ λ∘ω_X, scalar first. λ need not be exactly unit (an integrator's state drifts).
Eigen::Vector4d attitude_rate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x);

// ω̇_X = J⁻¹ (U_X + M_X − ω_X × J ω_X), body axes.
Eigen::Vector3d angular_acceleration(const InertiaTensor& inertia, const Eigen::Vector3d& omega_x,
                                     const Eigen::Vector3d& control_torque,
                                     const Eigen::Vector3d& external_torque);

}  // namespace etalon
