#pragma once
// Running one scenario case (app/scenario/case_scenario.hpp) the two ways etalon can: the runtime closed
// loop (continuous law, or the OnboardController at the file's "controller" rate) and the
// continuous law closed on Simbody; both against the exact transient of the law's reference form.
// `etalon simulate`, `etalon crosscheck SCENARIO` and `etalon report --scenario` share them.
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace etalon {

// The runtime loop's samples every output_interval, with the exact μ(t) beside them.
struct SimulatedCase {
  std::vector<LoopSample> samples;
  std::vector<Eigen::Vector4d> exact_mu;   // the exact transient at samples[k].t
  // The figures from the run's continuous solution (run_figures.hpp), not from the rows kept.
  double max_mu_error = 0, max_mu_error_time = 0;   // max |μ − μ_exact| and where
  double max_torque = 0;                   // max |U_X|, N m
  double final_error_deg = 0;              // φ at the end
  double end_time = 0;                     // s, the run's last sample
  std::size_t run_samples = 0;             // samples of the whole run: controller steps, or the
                                           // integrator's accepted steps and located switches, + 1
  double saturated_time = 0;               // s the actuators delivered less than commanded: the
                                           // measure of the saturated branch (switches located)
  // A baseline's run (ScenarioCase::baseline) has no exact transient (exact_mu empty, max_mu_error 0):
  // its φ(t) is set beside the small-angle prediction (small_angle_prediction.hpp) instead.
  bool baseline = false;
  std::vector<double> phi_deg, predicted_phi_deg;  // at samples[k].t (baselines)
  double max_phi_deviation_deg = 0;        // max |φ − φ_lin| over every sample (baselines)
  double settling_time = 0;                // the last downward crossing of settle_deg, linear between
                                           // samples (baselines); the end time if φ ends above it
  double predicted_settling_time = 0;      // the same for φ_lin (to 1e-9 s)
  int sign_switches = 0;                   // changes of the law's sign over the run (baselines)
  bool passed(double tolerance) const { return baseline || max_mu_error <= tolerance; }
};

// The angle a baseline's settling time is counted to in simulate and crosscheck (degrees).
inline constexpr double baseline_settle_deg = 1.0;

// The runtime loop on the case (a baseline: fly_baseline at the case's rate, or continuous). A sampled controller that meets a state outside its range throws
// etalon::ControllerDivergence (runtime/flight/controller_divergence.hpp): a run outcome.
SimulatedCase simulate_case(const ScenarioCase& c);
// A baseline case (c.baseline) flown with the given gyro and attitude sensor (a campaign run's own
// streams; simulate_case builds them from the file's seeds).
SimulatedCase simulate_baseline_case(const ScenarioCase& c, const RateSensor& gyro,
                                     const std::function<Eigen::Quaterniond(double, const Eigen::Quaterniond&)>& attitude);

// The attitude error φ between body and program, degrees in [0, 180] (λ and −λ alike), by atan2
// from ν* = λ̄°∘λ = cos(φ/2) + e sin(φ/2) (accurate near 0, where acos is not).
double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program);

}  // namespace etalon
