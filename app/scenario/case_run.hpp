#pragma once
// Running one scenario case (app/scenario/case_scenario.hpp) the two ways etalon can: the runtime closed
// loop (continuous law, or the OnboardController at the file's "controller" rate) and the
// continuous law closed on Simbody; both against the exact transient of the law's reference form.
// `etalon simulate`, `etalon crosscheck SCENARIO` and `etalon report --scenario` share them.
#include "app/scenario/case_scenario.hpp"
#include "verify/crosscheck.hpp"

#include <Eigen/Core>

#include <vector>

namespace etalon::app {

// The runtime loop's samples every output_interval, with the exact μ(t) beside them.
struct SimulatedCase {
  std::vector<LoopSample> samples;
  std::vector<Eigen::Vector4d> exact_mu;   // the exact transient at samples[k].t
  double max_mu_error = 0, max_mu_error_time = 0;   // over every sample of the run, not only those kept
  double max_torque = 0;                   // max |U_X|, N m, over every sample
  double final_error_deg = 0;              // φ at the end
  double end_time = 0;                     // s, the run's last sample
  std::size_t run_samples = 0;             // samples of the whole run (controller steps or outputs)
  double saturated_time = 0;               // s the actuators delivered less than commanded (each
                                           // interval between samples by the mean of their flags)
  bool passed(double tolerance) const { return max_mu_error <= tolerance; }
};

// The runtime loop on the case. A sampled controller that meets a state outside its range throws
// etalon::ControllerDivergence (runtime/flight/controller_divergence.hpp): a run outcome.
SimulatedCase simulate_case(const ScenarioCase& c);

// The continuous law on Simbody (verify/crosscheck.hpp), the case's rows every output_interval.
CrosscheckResult crosscheck_on_simbody(const ScenarioCase& c);

// The attitude error φ between body and program, degrees in [0, 180] (λ and −λ alike), by atan2
// from ν* = λ̄°∘λ = cos(φ/2) + e sin(φ/2) (accurate near 0, where acos is not).
double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program);

}  // namespace etalon::app
