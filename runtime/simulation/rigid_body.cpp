#include "etalon/runtime/simulation/rigid_body.hpp"

#include "etalon/runtime/flight/quaternion.hpp"

namespace etalon {

Eigen::Vector4d attitude_rate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x) {
  return 0.5 * to_vector4(lambda * pure(omega_x));
}

Eigen::Vector3d angular_acceleration(const InertiaTensor& inertia, const Eigen::Vector3d& omega_x,
                                     const Eigen::Vector3d& control_torque,
                                     const Eigen::Vector3d& external_torque) {
  const Eigen::Vector3d gyroscopic = omega_x.cross(inertia.matrix() * omega_x);
  return inertia.inverse() * (control_torque + external_torque - gyroscopic);
}

}  // namespace etalon
