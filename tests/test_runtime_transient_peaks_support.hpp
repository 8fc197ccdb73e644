#pragma once
// Shared by the gain-design suites: the demanding scenario of test_runtime_scenario.hpp as a
// DesignScenario, and peaks measured on a simulated closed loop (independent of the exact
// reconstruction in transient_peaks.cpp).
#include "runtime/design/transient_peaks.hpp"
#include "runtime/simulation/closed_loop.hpp"
#include "runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_scenario.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace etalon::test {

// 170° error about a skew axis, rate error ≈ 0.27 rad/s, coning program, non-diagonal J,
// time-, attitude- and rate-dependent disturbance (compensated by the law).
inline DesignScenario demanding_scenario(Algorithm algorithm) {
  const InertiaTensor J(scenario_inertia());
  auto program = std::make_shared<ConingProgram>(scenario_program());
  return {algorithm, J, program, scenario_start(*program), scenario_disturbance(J)};
}

// The coning program's fastest angle rate, for PeakOptions::max_step.
inline PeakOptions scenario_peak_options() {
  PeakOptions o;
  o.max_step = 1.0 / 1.3;  // the program's largest frequency (rad/s): 16 points per radian
  return o;
}

// Peak of a sampled smooth function: the largest sample, raised by the parabola through it and its
// neighbours (error O(h³)); an end sample is taken as it is.
inline double sampled_peak(const std::vector<double>& g) {
  const auto it = std::max_element(g.begin(), g.end());
  const std::size_t i = static_cast<std::size_t>(it - g.begin());
  if (i == 0 || i + 1 == g.size()) return *it;
  const double curvature = g[i + 1] - 2 * g[i] + g[i - 1];
  if (!(curvature < 0)) return *it;
  return g[i] - (g[i + 1] - g[i - 1]) * (g[i + 1] - g[i - 1]) / (8 * curvature);
}

struct SimulatedPeaks {
  double rate = 0, accel = 0, torque = 0;  // interpolated
  double rate_sample = 0, accel_sample = 0, torque_sample = 0;  // largest samples
  std::vector<LoopSample> samples;
};

// Closed loop (runtime/closed_loop.hpp, Fehlberg 7(8) at 1e-12) sampled every `interval`; the
// rate error from the simulated ω_X and the program, ε_X = ω̇_X from Euler's equations with the
// applied torque (rigid_body.hpp), the torque as applied.
inline SimulatedPeaks simulated_peaks(const DesignScenario& sc, const ScalarGains& gains,
                                      double t_end, double interval) {
  const ExternalTorque M = sc.disturbance
                               ? sc.disturbance
                               : ExternalTorque([](double, const Eigen::Quaterniond&,
                                                   const Eigen::Vector3d&) -> Eigen::Vector3d {
                                   return Eigen::Vector3d::Zero();
                                 });
  SimulatedPeaks out;
  out.samples = simulate_closed_loop({sc.algorithm, gains, sc.inertia}, *sc.program, M, sc.initial,
                                     t_end, interval, {1e-12, 1e-12});
  std::vector<double> rate, accel, torque;
  for (const LoopSample& s : out.samples) {
    const ProgramSample p = sc.program->at(s.t);
    Eigen::Vector3d error;
    if (sc.algorithm == Algorithm::delta_5_1_5_6) {
      error = s.omega_x - p.omega_z;
    } else {
      const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;
      error = s.omega_x - (nu.conjugate() * pure(p.omega_z) * nu).vec();
    }
    rate.push_back(error.norm());
    accel.push_back(
        angular_acceleration(sc.inertia, s.omega_x, s.torque, M(s.t, s.lambda, s.omega_x)).norm());
    torque.push_back(s.torque.norm());
  }
  out.rate = sampled_peak(rate);
  out.accel = sampled_peak(accel);
  out.torque = sampled_peak(torque);
  out.rate_sample = *std::max_element(rate.begin(), rate.end());
  out.accel_sample = *std::max_element(accel.begin(), accel.end());
  out.torque_sample = *std::max_element(torque.begin(), torque.end());
  return out;
}

}  // namespace etalon::test
