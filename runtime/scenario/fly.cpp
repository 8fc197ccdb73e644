#include "etalon/runtime/scenario/fly.hpp"

#include "etalon/runtime/scenario/run_figures.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/design/small_angle_prediction.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"

#include <algorithm>
#include <memory>
#include <cmath>
#include <optional>

namespace etalon {

double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program) {
  return error_angle(lambda, program) * 180 / 3.14159265358979323846;
}

namespace {

RateSensor case_gyro(const ScenarioCase& c) {
  if (!c.gyro.any()) return {};
  auto sensor = std::make_shared<GyroSensor>(c.gyro, c.gyro_seed);
  return [sensor](double t, const Eigen::Vector3d& omega) { return (*sensor)(t, omega); };
}

}  // namespace

// A baseline flown on the case, φ(t) against its small-angle prediction; the figures from the run's
// continuous solution (run_figures.hpp), the rows every output_interval.
SimulatedCase simulate_baseline_case(const ScenarioCase& c, const RateSensor& gyro, const AttitudeMeasurement& attitude) {
  const BaselineSpec& spec = *c.baseline;
  BaselineSetup setup{spec, c.setup.inertia, c.setup.plant};
  const double dt = c.rate_hz > 0 ? 1 / c.rate_hz : 0;
  SimulatedCase r;
  r.baseline = true;
  const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, c.setup.inertia, c.program->at(0), c.initial);
  RunFigures figures(*c.program, [&lin](double t) { return lin.phi_deg(t); }, baseline_settle_deg);
  auto row = [&](const LoopSample& s) {
    r.samples.push_back(s), r.phi_deg.push_back(figures.phi_deg(s)), r.predicted_phi_deg.push_back(lin.phi_deg(s.t));
  };
  if (dt > 0) {
    const auto stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(c.output_interval / dt)));
    fly_baseline_intervals(setup, *c.program, c.torque, c.initial, c.duration, dt, gyro, attitude, std::ref(figures), {},
                           [&](const LoopSample& s) {
                             if (r.run_samples++ % stride == 0) row(s);
                           });
  } else {
    OutputGrid grid(c.output_interval, c.duration);
    fly_baseline_intervals(setup, *c.program, c.torque, c.initial, c.duration, 0, gyro, attitude,
                           [&](const LoopInterval& piece) {
                             figures(piece);
                             grid(piece, row);
                           });
    r.run_samples = figures.intervals() + 1;
  }
  r.max_phi_deviation_deg = figures.max_phi_deviation_deg;
  r.max_torque = figures.peak_torque;
  r.saturated_time = figures.saturated_time;
  r.sign_switches = static_cast<int>(figures.sign_switches);
  r.predicted_settling_time =
      settling_time([&](double t) { return lin.phi_deg(t); }, baseline_settle_deg, c.duration,
                    std::min(0.01, 0.05 / (spec.omega_n * (spec.zeta + std::sqrt(spec.zeta * spec.zeta + 1)))));
  r.final_error_deg = figures.final_phi_deg;
  r.end_time = figures.end_time;
  r.settling_time = std::isfinite(figures.settling_time()) ? figures.settling_time() : r.end_time;
  return r;
}

SimulatedCase simulate_case(const ScenarioCase& c) {
  if (c.baseline) {
    AttitudeMeasurement attitude;
    if (c.fix_every > 0) {
      auto sensor = std::make_shared<AttitudeSensor>(c.fix_noise_rad, c.fix_seed);
      attitude = [sensor](double t, const Eigen::Quaterniond& l) { return (*sensor)(t, l); };
    }
    return simulate_baseline_case(c, case_gyro(c), attitude);
  }
  const Law& law = c.setup.law;
  const LawTransient exact(law, c.setup.gains,
                           transient_start(law, c.setup.gains, c.initial.lambda, c.initial.omega_x,
                                           c.program->at(0), law.initial_states()));
  // The figures from the run's continuous solution (run_figures.hpp), the rows every output_interval.
  RunFigures figures(*c.program, exact, law.error_variable(), baseline_settle_deg);
  SimulatedCase r;
  auto row = [&](const LoopSample& s) { r.samples.push_back(s), r.exact_mu.push_back(exact.mu(s.t)); };
  if (c.rate_hz > 0) {
    const double dt = 1 / c.rate_hz;
    AttitudeFixes fixes;
    if (c.fix_every > 0) {
      auto sensor = std::make_shared<AttitudeSensor>(c.fix_noise_rad, c.fix_seed);
      fixes = AttitudeFixes{c.fix_every, [sensor](double t, const Eigen::Quaterniond& l) { return (*sensor)(t, l); },
                            c.fix_gain, c.fix_bias_gain};
    }
    const auto stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(c.output_interval / dt)));
    fly_onboard_intervals(c.setup, *c.program, c.torque, c.initial, c.duration, dt, case_gyro(c), std::ref(figures), {},
                          fixes, [&](const LoopSample& s) {
                            if (r.run_samples++ % stride == 0) row(s);
                          });
  } else {
    // Output times on the extension of the step that holds them: the solution does not depend on them.
    OutputGrid grid(c.output_interval, c.duration);
    fly_closed_loop_intervals(c.setup, *c.program, c.torque, c.initial, c.duration, [&](const LoopInterval& piece) {
      figures(piece);
      grid(piece, row);
    });
    r.run_samples = figures.intervals() + 1;
  }
  r.max_mu_error = figures.max_mu_error, r.max_mu_error_time = figures.max_mu_error_time;
  r.max_torque = figures.peak_torque;
  r.saturated_time = figures.saturated_time;
  r.final_error_deg = figures.final_phi_deg;
  r.end_time = figures.end_time;
  return r;
}

}  // namespace etalon
