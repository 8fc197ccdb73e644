#pragma once
// One run flown: the RunSpec (run_spec.hpp) in the runtime's closed loop (the continuous law, the
// OnboardController at the spec's rate, or a classical baseline either way) against the exact
// transient of the law's reference form (a baseline: its small-angle prediction). Every verb and
// every campaign run flies through fly(); the figures come from the run's continuous solution
// (run_figures.hpp), never from the rows kept.
#include "etalon/runtime/scenario/run_spec.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/lockstep.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace etalon {

// A run that left its envelope after it started: the loop left the finite numbers (LoopDivergence),
// the sampled controller met a state outside its range (ControllerDivergence), or the law refused
// a state the run reached. Not a caller's mistake: the inputs were flyable at the start.
struct RunDivergence {
  std::string state;             // "lambda", "omega_x", "s", "omega0", "torque", "mu" (the loops'),
                                 // "omega_x" beyond the step bound, "nu0" at a singular law's margin,
                                 // "law" (another refusal of the law's inputs)
  std::optional<double> value;   // the offending value, when there is one
  double time = 0;               // s
  std::string message;           // what the loop or controller said
  std::string likely_cause;      // the imperfection that drove it, when the run has any; else ""
};

struct FlownRun {
  // The rows every output_interval (FlyOptions::keep_rows), on the run's own solution.
  std::vector<LoopSample> samples;
  std::vector<Eigen::Vector4d> exact_mu;           // the exact transient at samples[k].t (paper laws)
  std::vector<double> phi_deg, predicted_phi_deg;  // φ and its small-angle prediction (baselines)
  bool baseline = false;
  // Set when the run diverged; the figures are then those up to the divergence.
  std::optional<RunDivergence> diverged;
  bool completed() const noexcept { return !diverged; }

  // The start.
  double phi0_deg = 0;      // φ(0), degrees in [0, 180]
  double rate0 = 0;         // |Δω_X(0)|, rad/s (the body's rate relative to the program's)
  // The figures of the whole run (run_figures.hpp).
  double max_mu_error = 0, max_mu_error_time = 0;  // max |μ − μ_exact| and where (0 for a baseline)
  double max_torque = 0;                 // max |U_X|, N m
  double peak_rate = 0;                  // max |Δω_X|, rad/s
  double final_error_deg = 0;            // φ at the end (or at the divergence)
  double final_rate = 0;                 // |Δω_X| there
  double end_time = 0;                   // s
  std::uint64_t run_samples = 0;         // controller steps, or accepted steps and located switches, + 1
  double saturated_time = 0;             // s on a saturated actuator branch
  double settling_time = INFINITY;       // the last downward crossing of spec.settle_deg (∞: never)
  double predicted_settling_time = INFINITY;  // the same on the predicted φ(t)
  double max_phi_deviation_deg = 0;      // max |φ − φ_predicted|, degrees
  int sign_switches = 0;                 // a baseline's sign changes
  // The exactness claim: max |μ − μ_exact| within `tolerance` (a baseline makes none).
  bool passed(double tolerance) const { return completed() && (baseline || max_mu_error <= tolerance); }
};

// The angle a scenario's settling time is counted to (RunSpec::settle_deg's default), degrees.
inline constexpr double baseline_settle_deg = 1.0;

struct FlyOptions {
  bool keep_rows = true;  // false: figures only (a campaign's run keeps nothing of the trajectory)
  // The sampled controller's gyro and attitude sensor; empty: built from the spec's errors and seeds.
  RateSensor gyro{};
  AttitudeMeasurement attitude{};
  // The lockstep group the loop's steps are taken by (lockstep.hpp; the campaign engine's lanes),
  // to the same bits: the continuous loop's RKF78 steps, the sampled loop's plant steps; null: the
  // run takes its own. Unused by the baselines.
  StepSeat* seat = nullptr;
};

// The checks before the run: std::invalid_argument naming the value for a spec that cannot fly
// (no program, a duration, interval or rate outside its range, gains the law refuses or that leave
// its reference form unstable, a start the law refuses, a sampled step beyond the onboard bound at
// the start, a baseline's ζ, ω_n, δ). fly() makes them first.
void require_flyable(const RunSpec& spec);

// Flies the spec. std::invalid_argument (require_flyable) before the run; after it started, nothing
// the run meets throws: a divergence is FlownRun::diverged, with the figures up to it.
FlownRun fly(const RunSpec& spec, const FlyOptions& options = {});

// The attitude error φ between body and program, degrees in [0, 180] (λ and −λ alike), by atan2
// from ν* = λ̄°∘λ = cos(φ/2) + e sin(φ/2) (accurate near 0, where acos is not).
double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program);

}  // namespace etalon
