#pragma once
// Running one scenario case (app/scenario/case_scenario.hpp) the two ways etalon can: the runtime closed
// loop (continuous law, or the OnboardController at the file's "controller" rate) and the
// continuous law closed on Simbody; both against the exact transient of the law's reference form.
// `etalon simulate`, `etalon crosscheck SCENARIO` and `etalon report --scenario` share them.
#include "app/scenario/case_scenario.hpp"
#include "verify/crosscheck.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace etalon::app {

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

// The continuous law on Simbody (verify/crosscheck.hpp), the case's rows every output_interval.
CrosscheckResult crosscheck_on_simbody(const ScenarioCase& c);

// A baseline closed on Simbody (verify/simbody_closed_loop.hpp, its `control`), set beside the same
// baseline in the runtime loop (a second implementation of the same closed loop: they must agree)
// and beside its small-angle prediction (which it need not: a figure, not a check).
struct BaselineCrosscheck {
  struct Row {
    double t, phi_simbody_deg, phi_runtime_deg, phi_lin_deg;
    Eigen::Vector4d q;   // λ from Simbody
    Eigen::Vector3d w, u;
  };
  std::vector<Row> rows;             // every output_interval
  double max_runtime_deviation_deg = 0;  // max |φ_Simbody − φ_runtime| at the rows (the check)
  std::size_t rows_compared = 0;         // rows on the runtime loop's piece ends (baseline_loop.hpp)
  double max_phi_deviation_deg = 0;      // max |φ_Simbody − φ_lin| at the rows (the figure)
  double tolerance_deg = 0;
  long steps = 0;
  double wall_s = 0;
  bool passed() const { return max_runtime_deviation_deg <= tolerance_deg; }
};
// The agreement asked of Simbody and the runtime loop on a baseline's φ, degrees: under 10x the
// measured 1.8e-8 to 2.4e-8° of the four kinds from 170° and 2.8e-11° of the 179.5° chatter case.
inline constexpr double baseline_crosscheck_tolerance_deg = 2e-7;
BaselineCrosscheck crosscheck_baseline_on_simbody(const ScenarioCase& c);

// The attitude error φ between body and program, degrees in [0, 180] (λ and −λ alike), by atan2
// from ν* = λ̄°∘λ = cos(φ/2) + e sin(φ/2) (accurate near 0, where acos is not).
double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program);

}  // namespace etalon::app
