#include "etalon/runtime/campaign/run_outcome.hpp"

#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/scenario/run_figures.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/design/small_angle_prediction.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

namespace etalon {

namespace {
constexpr double kDeg = 180 / 3.14159265358979323846;
}  // namespace

const char* to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::converged: return "converged";
    case RunOutcome::not_converged: return "not_converged";
    case RunOutcome::failed: return "failed";
    case RunOutcome::refused: return "refused";
  }
  return "unknown";
}

RateSensor campaign_gyro(const Campaign& campaign, const RunDraw& draw) {
  GyroErrors e = campaign.gyro;
  e.bias += draw.gyro_bias;
  auto stream = std::make_shared<RandomStream>(campaign.seed, "gyro.noise", draw.run);
  auto sensor = std::make_shared<GyroSensor>(e, [stream] { return stream->normal(); });
  return [sensor](double t, const Eigen::Vector3d& omega) { return (*sensor)(t, omega); };
}

std::function<Eigen::Quaterniond(double, const Eigen::Quaterniond&)> campaign_attitude(const Campaign& campaign,
                                                                                      const RunDraw& draw) {
  if (campaign.fix_every == 0) return {};
  auto stream = std::make_shared<RandomStream>(campaign.seed, "attitude_sensor.noise", draw.run);
  auto sensor = std::make_shared<AttitudeSensor>(campaign.fix_noise_rad, [stream] { return stream->normal(); });
  return [sensor](double t, const Eigen::Quaterniond& l) { return (*sensor)(t, l); };
}

namespace {

// Flies the run (`fly` hands `figures` every interval), reduces it into `r` and judges it by the
// criteria; an exception during the run makes it failed, with its message and the figures so far.
template <class Fly>
RunResult flown(const Campaign& campaign, const RunFigures& figures, RunResult& r, Fly&& fly) {
  auto into = [&] {
    r.settling_time = figures.settling_time();
    r.peak_rate = figures.peak_rate;
    r.peak_torque = figures.peak_torque;
    r.max_mu_error = figures.max_mu_error;
    r.final_error_deg = figures.final_phi_deg;
    r.final_rate = figures.final_rate;
    r.end_time = figures.end_time;
    r.samples = figures.intervals() + (figures.empty() ? 0 : 1);
    r.saturated_time = figures.saturated_time;
    r.predicted_settling_time = figures.predicted_settling_time();
    r.max_phi_deviation_deg = figures.max_phi_deviation_deg;
    r.sign_switches = figures.sign_switches;
  };
  try {
    fly();
    into();
    const ConvergenceCriteria& c = campaign.criteria;
    r.outcome = r.final_error_deg <= c.final_error_deg && r.final_rate <= c.final_rate_error ? RunOutcome::converged
                                                                                            : RunOutcome::not_converged;
  } catch (const std::exception& e) {
    into();
    r.outcome = RunOutcome::failed;
    r.message = e.what();
  }
  return r;
}

// A baseline's run: fly_baseline at the campaign's rate (continuous or sampled, the same gyro and
// attitude-sensor streams as the paper's laws), against its small-angle prediction.
RunResult fly_baseline_run(const Campaign& campaign, const RunCase& run, const RunDraw& draw, RunResult& r) {
  const BaselineSpec& spec = *run.baseline;
  const SmallAnglePrediction lin =
      SmallAnglePrediction::of_baseline(spec, run.setup.inertia, run.environment.program->at(0.0), run.initial);
  RunFigures figures(*run.environment.program, [&lin](double t) { return lin.phi_deg(t); }, campaign.criteria.settle_deg);
  return flown(campaign, figures, r, [&] {
    const double dt = campaign.rate_hz > 0 ? 1 / campaign.rate_hz : 0;
    fly_baseline_intervals(BaselineSetup{spec, run.setup.inertia, run.setup.plant}, *run.environment.program,
                           run.environment.torque, run.initial, campaign.duration, dt,
                           campaign.rate_hz > 0 ? campaign_gyro(campaign, draw) : RateSensor(),
                           campaign_attitude(campaign, draw), std::ref(figures), campaign.tolerances);
  });
}

}  // namespace

RunResult fly_run(const Campaign& campaign, std::size_t law, const RunDraw& draw) {
  RunResult r;
  r.run = draw.run;
  std::optional<RunCase> run;
  std::optional<LawTransient> exact;
  try {
    run.emplace(build_run(campaign, law, draw));
    const ProgramSample p0 = run->environment.program->at(0.0);
    r.phi0_deg = error_angle(run->initial.lambda, p0.lambda) * kDeg;
    const Eigen::Quaterniond nu = p0.lambda.conjugate() * run->initial.lambda;
    r.rate0 = (run->initial.omega_x - rotate_by_conjugate(nu, p0.omega_z)).norm();
    const Law& l = run->setup.law;
    if (!run->baseline)  // the start the law must accept (a singular law refuses one within its margin of 180°)
      exact.emplace(l, run->setup.gains,
                    transient_start(l, run->setup.gains, run->initial.lambda, run->initial.omega_x, p0,
                                    l.initial_states()));
    // The sampled controller's step bound at this run's start (onboard_controller.hpp): a start
    // it would refuse at its first update is refused here, not flown. A baseline is held to the same
    // bound: its setup carries (5.7)-(5.12) with its own linear specification (campaign.hpp).
    if (campaign.rate_hz > 0) {
      const OnboardController probe(l, run->setup.gains, run->setup.inertia, run->initial.lambda);
      const double dt = 1 / campaign.rate_hz, bound = probe.dt_bound(run->initial.omega_x, p0.omega_z);
      if (!(dt <= bound))
        throw std::invalid_argument("dt = " + format_number(dt) + " s exceeds the onboard step bound " + format_number(bound) +
                                    " s at this run's start (|omega_x(0)| = " + format_number(run->initial.omega_x.norm()) +
                                    " rad/s): the controller needs at least " + format_number(std::ceil(1 / bound)) + " Hz");
    }
  } catch (const std::exception& e) {
    r.outcome = RunOutcome::refused;
    r.message = e.what();
    return r;
  }
  if (run->baseline) return fly_baseline_run(campaign, *run, draw, r);
  RunFigures figures(*run->environment.program, *exact, run->setup.law.error_variable(), campaign.criteria.settle_deg);
  return flown(campaign, figures, r, [&] {
    const IntervalObserver observe = std::ref(figures);
    if (campaign.rate_hz > 0) {
      AttitudeFixes fixes;
      if (campaign.fix_every > 0)
        fixes = AttitudeFixes{campaign.fix_every, campaign_attitude(campaign, draw), campaign.fix_gain, campaign.fix_bias_gain};
      fly_onboard_intervals(run->setup, *run->environment.program, run->environment.torque, run->initial,
                            campaign.duration, 1 / campaign.rate_hz, campaign_gyro(campaign, draw), observe,
                            campaign.tolerances, fixes);
    } else {
      fly_closed_loop_intervals(run->setup, *run->environment.program, run->environment.torque, run->initial,
                                campaign.duration, observe, campaign.tolerances);
    }
  });
}

}  // namespace etalon
