#pragma once
// The sensors a sampled controller reads, each kind one class behind one of these interfaces
// (GyroSensor, AttitudeSensor); the loops take them as the callables RateSensor and an attitude
// measurement, made here. A sensor keeps its state (bias walk, noise stream) between readings, so
// one instance serves one run, read in time order.
#include "etalon/runtime/simulation/simulation.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>

namespace etalon {

// What the controller reads of the body's rate ω_X (body axes, rad/s) at t.
class RateSensorModel {
 public:
  virtual ~RateSensorModel() = default;
  virtual Eigen::Vector3d read(double t, const Eigen::Vector3d& omega_x) = 0;
};

// An attitude fix: the measured λ at t for the true one.
class AttitudeSensorModel {
 public:
  virtual ~AttitudeSensorModel() = default;
  virtual Eigen::Quaterniond measure(double t, const Eigen::Quaterniond& truth) = 0;
};

// The loops' callables over a sensor (shared: the callable may be copied, the sensor's state is one).
inline RateSensor read_by(std::shared_ptr<RateSensorModel> sensor) {
  return [sensor = std::move(sensor)](double t, const Eigen::Vector3d& omega_x) { return sensor->read(t, omega_x); };
}
inline std::function<Eigen::Quaterniond(double, const Eigen::Quaterniond&)> measured_by(
    std::shared_ptr<AttitudeSensorModel> sensor) {
  return [sensor = std::move(sensor)](double t, const Eigen::Quaterniond& truth) { return sensor->measure(t, truth); };
}

}  // namespace etalon
