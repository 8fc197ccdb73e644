#include "app/scenario/case_run.hpp"

#include "etalon/runtime/campaign/run_figures.hpp"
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

namespace etalon::app {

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

BaselineCrosscheck crosscheck_baseline_on_simbody(const ScenarioCase& c) {
  const BaselineSpec& spec = *c.baseline;
  // The runtime loop first (continuous, the law's own model), its rows every output_interval on its
  // continuous solution.
  std::vector<LoopSample> runtime;
  OutputGrid grid(c.output_interval, c.duration);
  fly_baseline_intervals(BaselineSetup{spec, c.setup.inertia}, *c.program, c.torque, c.initial, c.duration, 0, {}, {},
                         [&](const LoopInterval& piece) {
                           grid(piece, [&runtime](const LoopSample& s) { runtime.push_back(s); });
                         });
  auto law = std::make_shared<BaselineLaw>(spec, c.setup.inertia);
  ClosedLoopConfig config;
  config.control = [law](double, const Eigen::Quaterniond& l, const Eigen::Vector3d& w, const ProgramSample& p,
                         const Eigen::Vector3d& M) { return law->torque_held(l, w, p, M); };
  config.inertia = c.setup.inertia.matrix();
  config.program = c.program;
  config.disturbance = c.torque;
  config.lambda0 = c.initial.lambda;
  config.omega_x0 = c.initial.omega_x;
  config.duration = c.duration;
  config.output_interval = c.output_interval;
  BaselineCrosscheck r;
  r.tolerance_deg = baseline_crosscheck_tolerance_deg;
  const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, c.setup.inertia, c.program->at(0), c.initial);
  std::size_t j = 0;
  const ClosedLoopStats stats = run_closed_loop(config, [&](const ClosedLoopSample& x, bool at_output) {
    law->commit(x.lambda, x.program);  // the hysteretic switch, between accepted steps
    if (!at_output) return;
    const double phi = error_deg(x.lambda, x.program.lambda);
    // The runtime loop's row at the same time; none: the row is Simbody's alone.
    while (j + 1 < runtime.size() && runtime[j + 1].t <= x.t + 1e-9) ++j;
    double phi_rt = NAN;
    if (std::abs(runtime[j].t - x.t) <= 1e-9 * std::max(1.0, x.t)) {
      phi_rt = error_deg(runtime[j].lambda, x.program.lambda);
      r.max_runtime_deviation_deg = std::max(r.max_runtime_deviation_deg, std::abs(phi - phi_rt));
      ++r.rows_compared;
    }
    const double predicted = lin.phi_deg(x.t);
    r.max_phi_deviation_deg = std::max(r.max_phi_deviation_deg, std::abs(phi - predicted));
    r.rows.push_back({x.t, phi, phi_rt, predicted, to_vector4(x.lambda), x.omega_x, x.law.torque});
  });
  r.steps = stats.steps;
  r.wall_s = stats.wall_s;
  return r;
}

CrosscheckResult crosscheck_on_simbody(const ScenarioCase& c) {
  CrosscheckScenario sc = own_scenario(c.setup.inertia.matrix(), c.program, c.torque, c.initial);
  sc.duration = c.duration;
  sc.output_interval = c.output_interval;
  sc.mu_tolerance = c.mu_tolerance;
  sc.cases = {CrosscheckCase(c.setup.law, c.regime, c.setup.gains)};
  return run_crosscheck_case(sc, sc.cases.front());
}

}  // namespace etalon::app
