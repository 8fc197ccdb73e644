#include "app/scenario/case_run.hpp"

#include "runtime/design/exact_transient.hpp"
#include "runtime/simulation/closed_loop.hpp"
#include "runtime/simulation/onboard_loop.hpp"

#include "runtime/simulation/attitude_sensor.hpp"
#include "runtime/simulation/gyro_sensor.hpp"

#include <algorithm>
#include <memory>
#include <cmath>

namespace etalon::app {

double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program) {
  return error_angle(lambda, program) * 180 / 3.14159265358979323846;
}

SimulatedCase simulate_case(const ScenarioCase& c) {
  const Law& law = c.setup.law;
  std::vector<LoopSample> samples;
  std::size_t stride = 1;
  if (c.rate_hz > 0) {
    const double dt = 1 / c.rate_hz;
    RateSensor gyro;
    if (c.gyro.any()) {
      auto sensor = std::make_shared<GyroSensor>(c.gyro, c.gyro_seed);
      gyro = [sensor](double t, const Eigen::Vector3d& omega) { return (*sensor)(t, omega); };
    }
    AttitudeFixes fixes;
    if (c.fix_every > 0) {
      auto sensor = std::make_shared<AttitudeSensor>(c.fix_noise_rad, c.fix_seed);
      fixes = AttitudeFixes{c.fix_every, [sensor](double t, const Eigen::Quaterniond& l) { return (*sensor)(t, l); },
                            c.fix_gain, c.fix_bias_gain};
    }
    fly_onboard(c.setup, *c.program, c.torque, c.initial, c.duration, dt, gyro,
                [&samples](const LoopSample& s) { samples.push_back(s); }, {}, fixes);
    stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(c.output_interval / dt)));
  } else {
    samples = simulate_closed_loop(c.setup, *c.program, c.torque, c.initial, c.duration, c.output_interval);
  }
  const LawTransient exact(law, c.setup.gains,
                           transient_start(law, c.setup.gains, c.initial.lambda, c.initial.omega_x,
                                           c.program->at(0), law.initial_states()));
  SimulatedCase r;
  r.run_samples = samples.size();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const LoopSample& s = samples[k];
    const Eigen::Vector4d mu = exact.mu(s.t);
    const double e = (s.mu - mu).norm();
    if (!(e <= r.max_mu_error)) r.max_mu_error = std::isnan(e) ? INFINITY : e, r.max_mu_error_time = s.t;
    r.max_torque = std::max(r.max_torque, s.torque.norm());
    if (k > 0) r.saturated_time += 0.5 * (s.t - samples[k - 1].t) * ((samples[k - 1].saturated ? 1 : 0) + (s.saturated ? 1 : 0));
    if (k % stride == 0) r.samples.push_back(s), r.exact_mu.push_back(mu);
  }
  const LoopSample& last = samples.back();
  r.final_error_deg = error_deg(last.lambda, c.program->at(last.t).lambda);
  r.end_time = last.t;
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
