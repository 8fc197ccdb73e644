#include "etalon/runtime/campaign/run_outcome.hpp"

#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

namespace etalon {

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
  GyroErrors e = campaign.laws.at(0).gyro;
  e.bias += draw.gyro_bias;
  auto stream = std::make_shared<RandomStream>(campaign.seed, "gyro.noise", draw.run);
  return read_by(std::make_shared<GyroSensor>(e, [stream] { return stream->normal(); }));
}

std::function<Eigen::Quaterniond(double, const Eigen::Quaterniond&)> campaign_attitude(const Campaign& campaign,
                                                                                      const RunDraw& draw) {
  const RunSpec& spec = campaign.laws.at(0);
  if (spec.fix_every == 0) return {};
  auto stream = std::make_shared<RandomStream>(campaign.seed, "attitude_sensor.noise", draw.run);
  return measured_by(std::make_shared<AttitudeSensor>(spec.fix_noise_rad, [stream] { return stream->normal(); }));
}

// The run built from its draws (build_run) and flown by fly() as any scenario's run, with the run's
// own gyro and attitude-sensor streams; figures only.
RunResult fly_run(const Campaign& campaign, std::size_t law, const RunDraw& draw, FlownRun* rows, StepSeat* seat) {
  RunResult r;
  r.run = draw.run;
  FlownRun flown;
  try {
    const RunSpec spec = build_run(campaign, law, draw);
    FlyOptions options;
    options.keep_rows = rows != nullptr;
    options.seat = seat;
    if (spec.rate_hz > 0) options.gyro = campaign_gyro(campaign, draw);
    options.attitude = campaign_attitude(campaign, draw);
    flown = fly(spec, options);
  } catch (const std::exception& e) {  // refused before the run (fly flies on through anything after)
    r.outcome = RunOutcome::refused;
    r.message = e.what();
    return r;
  }
  r.phi0_deg = flown.phi0_deg;
  r.rate0 = flown.rate0;
  r.settling_time = flown.settling_time;
  r.peak_rate = flown.peak_rate;
  r.peak_torque = flown.max_torque;
  r.max_mu_error = flown.max_mu_error;
  r.final_error_deg = flown.final_error_deg;
  r.final_rate = flown.final_rate;
  r.end_time = flown.end_time;
  r.samples = flown.run_samples;
  r.saturated_time = flown.saturated_time;
  r.predicted_settling_time = flown.predicted_settling_time;
  r.max_phi_deviation_deg = flown.max_phi_deviation_deg;
  r.sign_switches = static_cast<std::uint64_t>(flown.sign_switches);
  if (flown.diverged) {
    r.outcome = RunOutcome::failed;
    r.message = flown.diverged->message;
  }
  if (rows) *rows = std::move(flown);
  if (r.outcome == RunOutcome::failed) return r;
  const ConvergenceCriteria& c = campaign.criteria;
  r.outcome = r.final_error_deg <= c.final_error_deg && r.final_rate <= c.final_rate_error ? RunOutcome::converged
                                                                                          : RunOutcome::not_converged;
  return r;
}

}  // namespace etalon
