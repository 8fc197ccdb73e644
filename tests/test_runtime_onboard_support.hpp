#pragma once
// The case the onboard-controller suites share (test_runtime_onboard_flight, _mid, _fixes): gains
// p0 = 1, q0 = 0.25 (critically damped), the scenario's program attitude λ°(0) and error axis
// (test_runtime_scenario.hpp), no external torque.
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>

namespace etalon::test::onboard {

inline const ScalarGains kGains(1.0, 0.25);
inline constexpr double kDeg = M_PI / 180.0;
inline const Eigen::Quaterniond kProgramAttitude = kScenarioAttitude;
inline const Eigen::Vector3d kErrorAxis = kScenarioErrorAxis;

inline LawGains gains_of(const Law& law) { return gains_for(law, kGains); }

inline ExternalTorque no_torque() {
  return [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) -> Eigen::Vector3d {
    return Eigen::Vector3d::Zero();
  };
}

// The rotation by phi_deg about kErrorAxis (any angle: over 180° gives a negative scalar part).
inline Eigen::Quaterniond error_rotation(double phi_deg) {
  const double half = 0.5 * phi_deg * kDeg;
  return make_quaternion(std::cos(half), std::sin(half) * kErrorAxis);
}

// The controller's state, bit for bit: what a refused call or a rejected update must leave alone.
struct Snapshot {
  Eigen::Vector4d lambda;
  LawStates states;
  Eigen::Vector3d previous_rate, bias;
  bool pending, enabled;
  double since_fix, bias_gain, bias_limit;
  explicit Snapshot(const OnboardController& c)
      : lambda(c.lambda().coeffs()), states(c.states()), previous_rate(c.previous_rate()), bias(c.bias()),
        pending(c.hemisphere_pending()), enabled(c.bias_estimate_enabled()), since_fix(c.time_since_fix()),
        bias_gain(c.bias_gain()), bias_limit(c.bias_limit()) {}
  bool operator==(const Snapshot& o) const {
    return (lambda.array() == o.lambda.array()).all() && (states.array() == o.states.array()).all() &&
           (previous_rate.array() == o.previous_rate.array()).all() && (bias.array() == o.bias.array()).all() &&
           pending == o.pending && enabled == o.enabled && since_fix == o.since_fix &&
           bias_gain == o.bias_gain && bias_limit == o.bias_limit;
  }
};

}  // namespace etalon::test::onboard
