#pragma once
// Model of the external torque M_X(t, λ, ω_X), body axes: the onboard controller is told M_X and
// (5.6)/(5.12) compensate it; the simulators and design scenarios apply the same model to the body.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>

namespace etalon {

using ExternalTorque = std::function<Eigen::Vector3d(double t, const Eigen::Quaterniond& lambda,
                                                     const Eigen::Vector3d& omega_x)>;

}  // namespace etalon
