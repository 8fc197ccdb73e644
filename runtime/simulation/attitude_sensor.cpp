#include "etalon/runtime/simulation/attitude_sensor.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <boost/random/normal_distribution.hpp>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace etalon {

namespace {

double checked_noise(double noise) {
  if (!(std::isfinite(noise) && noise >= 0))
    throw std::invalid_argument("attitude sensor noise must be finite and >= 0 rad, got " + format_number(noise));
  return noise;
}

}  // namespace

AttitudeSensor::AttitudeSensor(double noise_rad, std::uint64_t seed) : noise_(checked_noise(noise_rad)), engine_(seed) {}

AttitudeSensor::AttitudeSensor(double noise_rad, std::function<double()> normal)
    : noise_(checked_noise(noise_rad)), normal_(std::move(normal)) {}

double AttitudeSensor::draw() {
  if (normal_) return normal_();
  return boost::random::normal_distribution<double>()(engine_);
}

Eigen::Quaterniond AttitudeSensor::operator()(double, const Eigen::Quaterniond& truth) {
  if (!(noise_ > 0)) return truth;
  Eigen::Vector3d theta;
  for (int i = 0; i < 3; ++i) theta[i] = noise_ * draw();
  return (truth * rotation_increment(theta, 1.0)).normalized();  // exp(θ/2)
}

}  // namespace etalon
