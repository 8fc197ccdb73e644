#include "etalon/runtime/flight/gravity_gradient.hpp"

#include "etalon/runtime/flight/quaternion.hpp"

namespace etalon {

Eigen::Vector3d GravityGradientTorque::operator()(double t, const Eigen::Quaterniond& lambda,
                                                  const Eigen::Vector3d&) const {
  require_unit(lambda, "gravity gradient attitude lambda");
  const double r = frame_.radius(t);
  const Eigen::Vector3d e = rotate_by_conjugate(lambda, frame_.radial_direction(t));  // e_X
  return 3 * frame_.orbit().mu() / (r * r * r) * e.cross(inertia_.matrix() * e);
}

}  // namespace etalon
