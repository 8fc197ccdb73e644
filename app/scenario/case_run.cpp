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

// A baseline flown on the case, φ(t) against its small-angle prediction.
SimulatedCase simulate_baseline_case(const ScenarioCase& c, const RateSensor& gyro, const AttitudeMeasurement& attitude) {
  const BaselineSpec& spec = *c.baseline;
  BaselineSetup setup{spec, c.setup.inertia, c.setup.plant};
  const double dt = c.rate_hz > 0 ? 1 / c.rate_hz : 0;
  SimulatedCase r;
  r.baseline = true;
  const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, c.setup.inertia, c.program->at(0), c.initial);
  double next_output = 0, settled_at = 0, last_phi = 0;
  int last_sign = 0;
  std::optional<LoopSample> previous;
  fly_baseline(setup, *c.program, c.torque, c.initial, c.duration, dt, gyro, attitude, [&](const LoopSample& s) {
    const double phi = error_deg(s.lambda, c.program->at(s.t).lambda), predicted = lin.phi_deg(s.t);
    r.max_phi_deviation_deg = std::max(r.max_phi_deviation_deg, std::abs(phi - predicted));
    r.max_torque = std::max(r.max_torque, s.torque.norm());
    // Settling: the last downward crossing of the threshold, linear between the two samples.
    if (phi > baseline_settle_deg) {
      settled_at = INFINITY;
    } else if (previous && last_phi > baseline_settle_deg) {
      settled_at = previous->t + (s.t - previous->t) * (last_phi - baseline_settle_deg) / (last_phi - phi);
    }
    last_phi = phi;
    if (previous) {
      r.saturated_time += 0.5 * (s.t - previous->t) * ((previous->saturated ? 1 : 0) + (s.saturated ? 1 : 0));
      if (s.sign != last_sign) ++r.sign_switches;
    }
    last_sign = s.sign;
    ++r.run_samples;
    // Rows every output_interval: the continuous loop's accepted steps are not on the grid, so the
    // first step at or after each output time is kept (sampled: exactly the output times).
    if (s.t >= next_output - 1e-9 * std::max(1.0, next_output) || s.t == c.duration) {
      r.samples.push_back(s), r.phi_deg.push_back(phi), r.predicted_phi_deg.push_back(predicted);
      next_output += c.output_interval;
    }
    previous = s;
  });
  r.predicted_settling_time =
      settling_time([&](double t) { return lin.phi_deg(t); }, baseline_settle_deg, c.duration,
                    std::min(0.01, 0.05 / (spec.omega_n * (spec.zeta + std::sqrt(spec.zeta * spec.zeta + 1)))));
  r.final_error_deg = error_deg(previous->lambda, c.program->at(previous->t).lambda);
  r.end_time = previous->t;
  if (!std::isfinite(settled_at)) settled_at = r.end_time;
  r.settling_time = settled_at;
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
    const auto count = static_cast<std::size_t>(std::floor(c.duration / c.output_interval * (1 + 1e-9)));
    std::size_t k = 1;
    fly_closed_loop_intervals(c.setup, *c.program, c.torque, c.initial, c.duration, [&](const LoopInterval& piece) {
      figures(piece);
      if (r.samples.empty()) row(piece.start());
      for (; k <= count; ++k) {
        const double tk = std::min(static_cast<double>(k) * c.output_interval, c.duration);
        if (tk > piece.end().t) break;
        row(tk == piece.end().t ? piece.end() : piece.at(tk));
      }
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
  // The runtime loop first (continuous, the law's own model), kept at every sample.
  std::vector<LoopSample> runtime;
  fly_baseline(BaselineSetup{spec, c.setup.inertia}, *c.program, c.torque, c.initial, c.duration, 0, {}, {},
               [&runtime](const LoopSample& s) { runtime.push_back(s); });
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
    // The runtime loop's sample at the same time (its steps end on every multiple of
    // baseline_piece_s and at the end); none: the row is Simbody's alone.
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
