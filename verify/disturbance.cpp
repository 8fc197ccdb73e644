#include "verify/disturbance.hpp"

#include <cmath>

namespace etalon {

Eigen::Vector3d SampleDisturbance::operator()(double t, const Eigen::Quaterniond& lambda,
                                              const Eigen::Vector3d& omega_x) const {
  const Eigen::Vector3d c = lambda.conjugate() * direction_xi;  // the ξ-fixed direction, body axes
  return bias + amplitude * std::sin(frequency * t) + gradient * c.cross(inertia * c) +
         rate_gain * omega_x;
}

}  // namespace etalon
