#include "etalon/runtime/campaign/run_outcome.hpp"

#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/campaign/run_figures.hpp"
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

// The figures along a baseline's run, from its samples in time order (a paper law's: RunFigures).
class FigureObserver {
 public:
  // A baseline against its small-angle linearization.
  FigureObserver(const RunCase& run, const SmallAnglePrediction& lin, const ConvergenceCriteria& criteria)
      : run_(run), settle_(criteria.settle_deg), predicted_([&lin](double t) { return lin.phi_deg(t); }) {}

  void operator()(const LoopSample& s) {
    const ProgramSample p = run_.environment.program->at(s.t);
    const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;  // ν* = λ̄°∘λ
    const Eigen::Vector3d delta = s.omega_x - rotate_by_conjugate(nu, p.omega_z);  // Δω_X
    const double v = nu.vec().norm();
    const double phi = 2 * std::atan2(v, std::abs(nu.w())) * kDeg;  // error_angle(λ, λ°) from ν*
    // φ̇ from 2 ν̇* = ν*∘Δω_X: with cos(φ/2) = |ν0|, φ̇ = sign(ν0) e·Δω_X, e = ν_v/|ν_v|.
    const double phi_dot = v > 0 ? (nu.w() < 0 ? -1 : 1) * nu.vec().dot(delta) / v * kDeg : 0;
    const double rate = delta.norm();
    if (phi > settle_) {
      settled_ = false;
    } else if (!settled_) {
      settled_ = true;
      settling_time_ = count_ == 0 || !(last_phi_ > settle_) ? s.t : crossing(s.t, phi, phi_dot);
    }
    // Saturated time: each interval between two samples counts by the mean of their flags.
    if (count_ > 0) saturated_time_ += 0.5 * (s.t - last_t_) * ((last_saturated_ ? 1 : 0) + (s.saturated ? 1 : 0));
    last_saturated_ = s.saturated;
    peak_rate_ = std::max(peak_rate_, rate);
    peak_torque_ = std::max(peak_torque_, s.torque.norm());
    const double predicted = predicted_(s.t);
    const double deviation = std::abs(phi - predicted);
    max_phi_deviation_ = std::isnan(deviation) ? INFINITY : std::max(max_phi_deviation_, deviation);
    // The predicted settling: the last downward crossing of the predicted φ, refined on the
    // prediction itself by bisection (a crossing and return within one step is not seen).
    if (predicted > settle_) {
      predicted_settled_ = false;
    } else if (!predicted_settled_) {
      predicted_settled_ = true;
      predicted_settling_ = count_ == 0 || !(last_predicted_ > settle_) ? s.t : predicted_crossing(last_t_, s.t);
    }
    if (count_ > 0 && s.sign != last_sign_) ++sign_switches_;
    last_sign_ = s.sign, last_predicted_ = predicted;
    last_t_ = s.t, last_phi_ = phi, last_phi_dot_ = phi_dot, last_rate_ = rate;
    ++count_;
  }

  void into(RunResult& r) const {
    r.settling_time = settled_ ? settling_time_ : INFINITY;
    r.peak_rate = peak_rate_;
    r.peak_torque = peak_torque_;
    r.max_mu_error = 0;  // a baseline has no exact transient
    r.final_error_deg = last_phi_;
    r.final_rate = last_rate_;
    r.end_time = last_t_;
    r.samples = count_;
    r.saturated_time = saturated_time_;
    r.predicted_settling_time = predicted_settled_ ? predicted_settling_ : INFINITY;
    r.max_phi_deviation_deg = max_phi_deviation_;
    r.sign_switches = sign_switches_;
  }

 private:
  // φ crossed settle_ downwards between the previous sample and this one (t, φ, φ̇): the crossing
  // of the cubic Hermite interpolant of φ through both samples' values and rates (fourth order in
  // the step, where a straight line through the values is second), by bisection.
  double crossing(double t, double phi, double phi_dot) const {
    const double t0 = last_t_, h = t - t0;
    auto H = [&](double u) {  // u in [0, 1]
      const double u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * last_phi_ + (u3 - 2 * u2 + u) * h * last_phi_dot_ +
             (-2 * u3 + 3 * u2) * phi + (u3 - u2) * h * phi_dot;
    };
    double lo = 0, hi = 1;  // H(lo) > settle_ >= H(hi)
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (H(mid) > settle_ ? lo : hi) = mid;
    }
    return t0 + hi * h;
  }

  double predicted_crossing(double lo, double hi) const {  // predicted_(lo) > settle_ >= predicted_(hi)
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (predicted_(mid) > settle_ ? lo : hi) = mid;
    }
    return hi;
  }

  const RunCase& run_;
  double settle_;
  std::function<double(double)> predicted_;  // φ_predicted(t), degrees (the crossing's bisection)
  bool predicted_settled_ = false;
  double predicted_settling_ = INFINITY, last_predicted_ = 0, max_phi_deviation_ = 0;
  int last_sign_ = 0;
  std::uint64_t sign_switches_ = 0;
  bool settled_ = false;
  double settling_time_ = INFINITY;
  double peak_rate_ = 0, peak_torque_ = 0;
  double last_t_ = 0, last_phi_ = 0, last_phi_dot_ = 0, last_rate_ = 0, saturated_time_ = 0;
  bool last_saturated_ = false;
  std::uint64_t count_ = 0;
};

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

// Flies the run (`fly` hands `figures` every sample), reduces it into `r` and judges it by the
// criteria; an exception during the run makes it failed, with its message and the figures so far.
template <class Fly>
RunResult flown(const Campaign& campaign, const FigureObserver& figures, RunResult& r, Fly&& fly) {
  try {
    fly();
    figures.into(r);
    const ConvergenceCriteria& c = campaign.criteria;
    r.outcome = r.final_error_deg <= c.final_error_deg && r.final_rate <= c.final_rate_error
                    ? RunOutcome::converged
                    : RunOutcome::not_converged;
  } catch (const std::exception& e) {
    figures.into(r);
    r.outcome = RunOutcome::failed;
    r.message = e.what();
  }
  return r;
}

// A baseline's run: fly_baseline at the campaign's rate (continuous or sampled, the same gyro and
// attitude-sensor streams as the paper's laws), against its small-angle prediction.
RunResult fly_baseline_run(const Campaign& campaign, const RunCase& run, const RunDraw& draw, RunResult& r) {
  const BaselineSpec& spec = *run.baseline;
  const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, run.setup.inertia, run.environment.program->at(0.0), run.initial);
  FigureObserver figures(run, lin, campaign.criteria);
  return flown(campaign, figures, r, [&] {
    const double dt = campaign.rate_hz > 0 ? 1 / campaign.rate_hz : 0;
    fly_baseline(BaselineSetup{spec, run.setup.inertia, run.setup.plant}, *run.environment.program,
                 run.environment.torque, run.initial, campaign.duration, dt,
                 campaign.rate_hz > 0 ? campaign_gyro(campaign, draw) : RateSensor(), campaign_attitude(campaign, draw),
                 std::ref(figures), campaign.tolerances);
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
  };
  try {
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

}  // namespace etalon
