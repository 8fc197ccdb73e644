#include "verify/every_engine.hpp"

#include "etalon/runtime/scenario/fly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

RuntimeLoopFigure runtime_figure(const RunSpec& spec) {
  FlyOptions options;
  options.keep_rows = false;  // the figures are the run's, not its rows'
  const FlownRun run = fly(spec, options);
  RuntimeLoopFigure r;
  r.max_mu_error = run.max_mu_error;
  r.max_mu_error_time = run.max_mu_error_time;
  r.samples = static_cast<long>(run.run_samples);
  if (run.diverged) r.divergence = run.diverged->message;
  return r;
}

// The run the engines fly: the continuous law on the law's own model.
RunSpec continuous_on_own_model(const RunSpec& spec) {
  RunSpec c = spec;
  c.rate_hz = 0;
  c.setup.plant = PlantTruth{};
  c.gyro = GyroErrors{};
  c.fix_every = 0;
  return c;
}

}  // namespace

RunSpec run_spec_of(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  RunSpec spec(LoopSetup{c.law, c.gains, InertiaTensor(sc.inertia)});
  spec.program = program_motion(sc);
  spec.torque = sc.torque_model ? sc.torque_model : ExternalTorque(sc.disturbance);
  spec.initial = crosscheck_start(sc, c);
  spec.duration = sc.duration;
  spec.output_interval = sc.output_interval;
  spec.mu_tolerance = sc.mu_tolerance;
  spec.regime = c.regime;
  return spec;
}

EveryEngineCrosscheck crosscheck_every_engine(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  EveryEngineCrosscheck r;
  r.tolerance = sc.mu_tolerance;
  r.simbody = run_crosscheck_case(sc, c, Engine::simbody);
  r.mujoco = run_crosscheck_case(sc, c, Engine::mujoco);
  r.agreement = compare_engines(r.simbody, r.mujoco);
  r.runtime = runtime_figure(run_spec_of(sc, c));
  return r;
}

EveryEngineCrosscheck crosscheck_every_engine(const RunSpec& spec) {
  EveryEngineCrosscheck r;
  r.tolerance = spec.mu_tolerance;
  r.simbody = crosscheck_on_engine(spec, Engine::simbody);
  r.mujoco = crosscheck_on_engine(spec, Engine::mujoco);
  r.agreement = compare_engines(r.simbody, r.mujoco);
  r.runtime = runtime_figure(continuous_on_own_model(spec));
  return r;
}

BaselineEveryEngine crosscheck_baseline_every_engine(const RunSpec& spec) {
  BaselineEveryEngine r;
  r.simbody = crosscheck_baseline_on_engine(spec, Engine::simbody);
  r.mujoco = crosscheck_baseline_on_engine(spec, Engine::mujoco);
  r.tolerance_deg = std::max(r.simbody.tolerance_deg, r.mujoco.tolerance_deg);
  if (r.simbody.rows.size() != r.mujoco.rows.size())
    throw std::invalid_argument("crosscheck: " + spec.law_name() + ": " + std::to_string(r.simbody.rows.size()) +
                                " rows on Simbody, " + std::to_string(r.mujoco.rows.size()) + " on MuJoCo");
  for (std::size_t i = 0; i < r.simbody.rows.size(); ++i) {
    const double d = std::abs(r.simbody.rows[i].phi_engine_deg - r.mujoco.rows[i].phi_engine_deg);
    r.max_engine_deviation_deg = std::isnan(d) ? INFINITY : std::max(r.max_engine_deviation_deg, d);
    ++r.rows;
  }
  return r;
}

}  // namespace etalon
