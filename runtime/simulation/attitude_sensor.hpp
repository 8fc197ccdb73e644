#pragma once
// An attitude sensor (a star tracker, say) as the loops feed the controller's fixes: the body's
// attitude turned by a small random rotation, λ_measured = λ∘exp(θ/2), θ with independent normal
// components of standard deviation `noise_rad` per axis (body axes).
#include "etalon/runtime/simulation/sensor_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <random>

namespace etalon {

class AttitudeSensor : public AttitudeSensorModel {
 public:
  // noise_rad finite and ≥ 0, else std::invalid_argument naming it. Normals from std::mt19937_64
  // seeded with `seed` (Boost.Random's normal distribution), or from the caller's source.
  AttitudeSensor(double noise_rad, std::uint64_t seed);
  AttitudeSensor(double noise_rad, std::function<double()> normal);

  Eigen::Quaterniond operator()(double t, const Eigen::Quaterniond& truth);
  Eigen::Quaterniond measure(double t, const Eigen::Quaterniond& truth) override { return (*this)(t, truth); }

 private:
  double draw();
  double noise_;
  std::function<double()> normal_;
  std::mt19937_64 engine_;
};

}  // namespace etalon
