#include "etalon/runtime/simulation/gyro_sensor.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <boost/random/normal_distribution.hpp>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace etalon {

void require_valid(const GyroErrors& e) {
  if (!(std::isfinite(e.noise_rad_s) && e.noise_rad_s >= 0))
    throw std::invalid_argument("gyro noise must be finite and >= 0 rad/s, got " + format_number(e.noise_rad_s));
  if (!(std::isfinite(e.bias_walk) && e.bias_walk >= 0))
    throw std::invalid_argument("gyro bias walk must be finite and >= 0 rad/s/sqrt(s), got " + format_number(e.bias_walk));
  require_finite(e.bias, "gyro bias");
  require_finite(e.scale_factor, "gyro scale factor");
  if (!(e.scale_factor.minCoeff() > -1))
    throw std::invalid_argument("gyro scale factor errors must be > -1, got " + format_vector(e.scale_factor));
}

GyroSensor::GyroSensor(const GyroErrors& errors, std::uint64_t seed)
    : errors_(errors), engine_(seed), bias_(errors.bias) {
  require_valid(errors_);
}

GyroSensor::GyroSensor(const GyroErrors& errors, std::function<double()> normal)
    : errors_(errors), normal_(std::move(normal)), bias_(errors.bias) {
  require_valid(errors_);
}

double GyroSensor::draw() {
  if (normal_) return normal_();
  return boost::random::normal_distribution<double>()(engine_);
}

Eigen::Vector3d GyroSensor::operator()(double t, const Eigen::Vector3d& omega_x) {
  if (errors_.bias_walk > 0 && started_ && t > last_t_) {
    const double s = errors_.bias_walk * std::sqrt(t - last_t_);
    for (int i = 0; i < 3; ++i) bias_[i] += s * draw();
  }
  started_ = true;
  last_t_ = t;
  Eigen::Vector3d m = omega_x + errors_.scale_factor.cwiseProduct(omega_x) + bias_;
  if (errors_.noise_rad_s > 0)
    for (int i = 0; i < 3; ++i) m[i] += errors_.noise_rad_s * draw();
  return m;
}

}  // namespace etalon
