#pragma once
// Shared by the gain-design suites: the demanding scenario of test_runtime_scenario.hpp as a
// DesignScenario, and peaks measured on a simulated closed loop (independent of the exact
// reconstruction in transient_peaks.cpp).
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace etalon::test {

// The laws a DesignScenario takes: regular (μ = N − 1 or N* − 1) with scalar gains. The calling
// test fails if the catalogue has none.
inline std::vector<Law> design_laws() {
  return laws_with(
      [](const Law& l) { return has_regular_error(l) && l.gain_structure() == GainStructure::scalar; },
      "with error variable N or N* and scalar gains (a DesignScenario's law)");
}

// 170° error about a skew axis, rate error ≈ 0.27 rad/s, coning program, non-diagonal J,
// time-, attitude- and rate-dependent disturbance (compensated by the law).
inline DesignScenario demanding_scenario(const Law& law) {
  const InertiaTensor J(scenario_inertia());
  auto program = std::make_shared<ConingProgram>(scenario_program());
  return {law, J, program, scenario_start(*program), scenario_disturbance(J)};
}

// The rate error of the law's variable, written out here: δω_X = ω_X − ω_Z° for N (error in
// inertial axes, (5.1)-(5.6)); Δω_X = ω_X − ν̄*∘ω_Z°∘ν*, ν* = λ̄°∘λ for N* (body axes, (5.7)-(5.12)).
inline Eigen::Vector3d rate_error(const Law& law, const Eigen::Quaterniond& lambda,
                                  const Eigen::Vector3d& omega_x, const ProgramSample& p) {
  if (law.error_variable() == ErrorVariable::N) return omega_x - p.omega_z;
  BOOST_TEST(law.error_variable() == ErrorVariable::N_star);
  const Eigen::Quaterniond nu = p.lambda.conjugate() * lambda;
  return omega_x - (nu.conjugate() * pure(p.omega_z) * nu).vec();
}

// The body rate that makes the law's rate error at (λ, program sample p) equal to `error`.
inline Eigen::Vector3d rate_for_error(const Law& law, const Eigen::Quaterniond& lambda,
                                      const ProgramSample& p, const Eigen::Vector3d& error) {
  return error - rate_error(law, lambda, Eigen::Vector3d::Zero(), p);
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
  out.samples = simulate_closed_loop({sc.law, gains, sc.inertia}, *sc.program, M, sc.initial,
                                     t_end, interval, {1e-12, 1e-12});
  std::vector<double> rate, accel, torque;
  for (const LoopSample& s : out.samples) {
    const ProgramSample p = sc.program->at(s.t);
    rate.push_back(rate_error(sc.law, s.lambda, s.omega_x, p).norm());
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
