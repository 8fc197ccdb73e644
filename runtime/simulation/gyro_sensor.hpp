#pragma once
// A rate gyro as the sampled controller reads it (a RateSensor, simulation.hpp):
//   ω_measured(t_k) = (I + diag(s)) ω_X(t_k) + b(t_k) + σ n_k,
// s the scale-factor error per axis, b the bias (constant plus a random walk: b(t_k) = b(t_{k−1}) +
// q √(t_k − t_{k−1}) m_k, q in rad/s per √s), σ the white noise in rad/s PER SAMPLE (the standard
// deviation of each axis at each reading, whatever the rate; a density d in rad/s/√Hz at rate f
// is σ = d √f), n_k, m_k standard normal per axis.
#include "etalon/runtime/simulation/simulation.hpp"

#include "etalon/runtime/simulation/sensor_model.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <random>

namespace etalon {

struct GyroErrors {
  double noise_rad_s = 0;                                // σ per axis per sample
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();        // rad/s at t = 0
  double bias_walk = 0;                                  // q, rad/s per √s
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();  // relative, per axis
  bool any() const { return noise_rad_s > 0 || bias_walk > 0 || !bias.isZero(0) || !scale_factor.isZero(0); }
};

// std::invalid_argument naming the value unless every entry is finite, σ, q ≥ 0 and each scale
// factor error > −1 (a gyro that still reads the rate's sign).
void require_valid(const GyroErrors& errors);

class GyroSensor : public RateSensorModel {
 public:
  // Standard normals from std::mt19937_64 seeded with `seed` (Boost.Random's normal distribution:
  // the same readings on every platform).
  GyroSensor(const GyroErrors& errors, std::uint64_t seed);
  // Standard normals from the caller's source (a campaign's per-run stream).
  GyroSensor(const GyroErrors& errors, std::function<double()> normal);

  // The reading at t (called in time order, once per control step).
  Eigen::Vector3d operator()(double t, const Eigen::Vector3d& omega_x);
  Eigen::Vector3d read(double t, const Eigen::Vector3d& omega_x) override { return (*this)(t, omega_x); }
  const Eigen::Vector3d& bias() const noexcept { return bias_; }  // b at the last reading

 private:
  double draw();
  GyroErrors errors_;
  std::function<double()> normal_;
  std::mt19937_64 engine_;
  Eigen::Vector3d bias_;
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace etalon
