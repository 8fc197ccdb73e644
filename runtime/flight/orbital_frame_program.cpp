#include "etalon/runtime/flight/orbital_frame_program.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>

namespace etalon {

OrbitalFrameProgram::OrbitalFrameProgram(const KeplerOrbit& orbit, const Eigen::Quaterniond& lambda0)
    : orbit_(orbit), lambda0_(require_unit(lambda0, "orbital program attitude lambda0")) {}

ProgramSample OrbitalFrameProgram::at(double t) const {
  const double theta = orbit_.true_anomaly(t);
  const double half = (theta - orbit_.true_anomaly0()) / 2;
  const double r = orbit_.radius_at(theta);
  const double c = orbit_.areal_constant();
  const double e = orbit_.eccentricity();
  const double p = orbit_.parameter();
  const Eigen::Quaterniond lambda = lambda0_ * make_quaternion(std::cos(half), {0, std::sin(half), 0});
  const Eigen::Vector3d omega(0, c / (r * r), 0);                                     // c r⁻² i2
  const Eigen::Vector3d eps(0, -2 * (e * c * c / p) * std::sin(theta) / (r * r * r), 0);  // sec. 4
  return {lambda, omega, eps};
}

Eigen::Vector3d OrbitalFrameProgram::radial_direction(double t) const {
  const Eigen::Quaterniond lambda = at(t).lambda;
  return (lambda * pure(Eigen::Vector3d::UnitZ()) * lambda.conjugate()).vec();  // Z3 in ξ
}

double OrbitalFrameProgram::radius(double t) const {
  return orbit_.radius_at(orbit_.true_anomaly(t));
}

}  // namespace etalon
