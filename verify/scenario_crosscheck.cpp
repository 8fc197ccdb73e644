#include "verify/scenario_crosscheck.hpp"

#include "etalon/runtime/design/small_angle_prediction.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace etalon {

BaselineCrosscheck crosscheck_baseline_on_engine(const RunSpec& c, Engine engine) {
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
  if (engine == Engine::mujoco) {
    require_mujoco_budget(c);
    config.timestep = mujoco_timestep(c);
  }
  BaselineCrosscheck r;
  r.engine = to_string(engine);
  r.tolerance_deg = baseline_crosscheck_tolerance_deg;
  const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, c.setup.inertia, c.program->at(0), c.initial);
  std::size_t j = 0;
  const ClosedLoopStats stats = run_on_engine(engine, config, [&](const ClosedLoopSample& x, bool at_output) {
    law->commit(x.lambda, x.program);  // the hysteretic switch, between accepted steps
    if (!at_output) return;
    const double phi = error_deg(x.lambda, x.program.lambda);
    // The runtime loop's row at the same time; none: the row is the engine's alone.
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

namespace {

// setup holds a baseline's linear specification, (5.7)-(5.12) with p0 = 2ζω_n, q0 = ω_n².
double baseline_fastest_rate(const RunSpec& c) {
  return fastest_rate(c.setup.law, c.setup.gains, c.initial, *c.program, c.duration);
}

CrosscheckScenario scenario_of(const RunSpec& c) {
  CrosscheckScenario sc = own_scenario(c.setup.inertia.matrix(), c.program, c.torque, c.initial);
  sc.duration = c.duration;
  sc.output_interval = c.output_interval;
  sc.mu_tolerance = c.mu_tolerance;
  sc.cases = {CrosscheckCase(c.setup.law, c.regime, c.setup.gains)};
  return sc;
}

}  // namespace

CrosscheckResult crosscheck_on_engine(const RunSpec& c, Engine engine) {
  const CrosscheckScenario sc = scenario_of(c);
  return run_crosscheck_case(sc, sc.cases.front(), engine);
}

double mujoco_timestep(const RunSpec& c) {
  if (!c.baseline) {
    const CrosscheckScenario sc = scenario_of(c);
    return mujoco_timestep(sc, sc.cases.front());
  }
  return mujoco_step_for(baseline_fastest_rate(c));
}

void require_mujoco_budget(const RunSpec& c) {
  if (!c.baseline) {
    const CrosscheckScenario sc = scenario_of(c);
    require_mujoco_budget(sc, sc.cases.front());
    return;
  }
  require_mujoco_steps(c.law_name(), c.duration, baseline_fastest_rate(c));
}

}  // namespace etalon
