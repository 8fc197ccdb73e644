#include "etalon/runtime/scenario/fly.hpp"

#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/small_angle_prediction.hpp"
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/run_figures.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/loop_divergence.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

namespace etalon {

double error_deg(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& program) {
  return error_angle(lambda, program) * 180 / 3.14159265358979323846;
}

namespace {

constexpr double kDeg = 180 / 3.14159265358979323846;  // φ0 rounded once, as the campaigns always have

RateSensor spec_gyro(const RunSpec& s) {
  return s.gyro.any() ? read_by(std::make_shared<GyroSensor>(s.gyro, s.gyro_seed)) : RateSensor();
}

AttitudeMeasurement spec_attitude(const RunSpec& s) {
  return s.fix_every > 0 ? measured_by(std::make_shared<AttitudeSensor>(s.fix_noise_rad, s.fix_seed)) : AttitudeMeasurement();
}

// The imperfections of the run that can drive a loop out of its envelope, largest first as they
// come: what a divergence names as its likely cause ("" for an ideal run: the law's own loop).
std::string imperfections(const RunSpec& s) {
  std::string out;
  auto add = [&out](const std::string& what) { out += (out.empty() ? "" : ", ") + what; };
  if (s.rate_hz > 0) {
    if (s.gyro.noise_rad_s > 0) add("gyro noise " + format_number(s.gyro.noise_rad_s) + " rad/s per sample (gyro.noise_rad_s)");
    if (!s.gyro.bias.isZero(0)) add("gyro bias " + format_number(s.gyro.bias.norm()) + " rad/s (gyro.bias_rad_s)");
    if (s.gyro.bias_walk > 0) add("gyro bias walk " + format_number(s.gyro.bias_walk) + " rad/s/sqrt(s) (gyro.bias_walk_rad_s_per_sqrt_s)");
    if (!s.gyro.scale_factor.isZero(0))
      add("gyro scale-factor error " + format_number(s.gyro.scale_factor.cwiseAbs().maxCoeff()) + " (gyro.scale_factor)");
    if (s.fix_every > 0 && s.fix_noise_rad > 0)
      add("attitude-sensor noise " + format_number(s.fix_noise_rad) + " rad (attitude_sensor.noise_rad)");
  }
  if (s.setup.plant.unmodelled) {
    const Eigen::Vector3d M0 = s.setup.plant.unmodelled(0, s.initial.lambda, s.initial.omega_x);
    add("unmodelled torque " + format_number(M0.norm()) + " N m (model.unmodelled_disturbance)");
  }
  if (s.setup.plant.inertia) {
    const double d = (s.setup.plant.inertia->matrix() - s.setup.inertia.matrix()).norm() / s.setup.inertia.matrix().norm();
    add("model inertia off the plant's by " + format_number(d) + " relative (model.inertia)");
  }
  if (s.setup.plant.actuator.limits_torque())
    add("actuator torque limit " + format_number(s.setup.plant.actuator.max_torque) + " N m (actuator.max_torque)");
  if (s.setup.plant.actuator.limits_rate())
    add("actuator rate limit " + format_number(s.setup.plant.actuator.max_rate) + " N m/s (actuator.max_rate)");
  return out;
}

// A continuous loop's observer: every interval to the figures, and the rows on the interval's
// extension (OutputGrid) only when they are kept (a figures-only run evaluates none).
template <class Row>
IntervalObserver observe_intervals(RunFigures& figures, OutputGrid& grid, Row& row, bool keep_rows) {
  if (!keep_rows) return std::ref(figures);
  return [&figures, &grid, &row](const LoopInterval& piece) {
    figures(piece);
    grid(piece, row);
  };
}

// The reduction both kinds of run share: the figures of RunFigures into the FlownRun.
void take_figures(const RunFigures& f, FlownRun& r) {
  r.max_mu_error = f.max_mu_error, r.max_mu_error_time = f.max_mu_error_time;
  r.max_torque = f.peak_torque;
  r.peak_rate = f.peak_rate;
  r.saturated_time = f.saturated_time;
  r.final_error_deg = f.final_phi_deg;
  r.final_rate = f.final_rate;
  r.end_time = f.end_time;
  r.settling_time = f.settling_time();
  r.predicted_settling_time = f.predicted_settling_time();
  r.max_phi_deviation_deg = f.max_phi_deviation_deg;
  r.sign_switches = static_cast<int>(f.sign_switches);
}

// Flies `run` (which hands every interval to `figures`), turning whatever it meets after the start
// into FlownRun::diverged with the figures so far.
template <class Run>
void flown(const RunSpec& spec, const RunFigures& figures, FlownRun& r, Run&& run) {
  RunDivergence d;
  try {
    run();
    take_figures(figures, r);
    const std::pair<const char*, double> finite[] = {{"final_error_deg", r.final_error_deg},
                                                      {"max_torque", r.max_torque},
                                                      {"max_mu_error", r.max_mu_error},
                                                      {"peak_rate", r.peak_rate}};
    for (const auto& [name, x] : finite)
      if (!std::isfinite(x)) {
        r.diverged = RunDivergence{name, x, r.end_time, std::string("the run's ") + name + " is not finite", ""};
        break;
      }
    if (!r.diverged) return;
    d = *r.diverged;
  } catch (const LoopDivergence& e) {
    d = RunDivergence{e.state(), e.value(), e.time(), e.what(), ""};
  } catch (const ControllerDivergence& e) {
    d = RunDivergence{e.state(), e.value(), figures.end_time, e.what(), ""};
  } catch (const std::exception& e) {  // a law's or controller's refusal of a state the run reached
    const std::string what = e.what();
    // The state the refusal is about: the body's rate beyond the onboard step bound, the error
    // quaternion's scalar part within a singular law's margin of 180°, else the law's inputs.
    const std::string state = what.find("step bound") != std::string::npos ? "omega_x"
                              : what.find("singular") != std::string::npos  ? "nu0"
                                                                             : "law";
    d = RunDivergence{state, std::nullopt, figures.end_time, what, ""};
  }
  take_figures(figures, r);
  if (d.value && !std::isfinite(*d.value)) d.value.reset();
  d.likely_cause = imperfections(spec);
  r.diverged = d;
}

// require_flyable's checks, giving the start constants of the law's exact transient they computed
// (empty for a baseline), so that fly() derives them once.
std::optional<TransientStart> checked_start(const RunSpec& s) {
  if (!s.program) throw std::invalid_argument("a run needs a program motion, got none");
  if (!(std::isfinite(s.duration) && s.duration > 0))
    throw std::invalid_argument("run duration must be finite and > 0, got " + format_number(s.duration));
  if (!(std::isfinite(s.output_interval) && s.output_interval > 0 && s.output_interval <= s.duration))
    throw std::invalid_argument("output_interval must be in (0, duration = " + format_number(s.duration) + "] s, got " +
                                format_number(s.output_interval));
  if (!(std::isfinite(s.rate_hz) && s.rate_hz >= 0))
    throw std::invalid_argument("controller rate_hz must be finite and >= 0, got " + format_number(s.rate_hz));
  require_positive(s.settle_deg, "settle_deg");
  require_positive(s.tolerances.abs_tol, "abs_tol");
  require_positive(s.tolerances.rel_tol, "rel_tol");
  require_unit(s.initial.lambda, "initial lambda");
  require_finite(s.initial.omega_x, "initial omega_x");
  require_valid(s.gyro);
  require_valid(s.setup.plant.actuator);
  if (s.rate_hz == 0 && (s.gyro.any() || s.fix_every > 0))
    throw std::invalid_argument("a gyro or attitude sensor needs the sampled controller (rate_hz > 0); the continuous law "
                                "measures the exact state");
  if (s.rate_hz == 0 && s.setup.plant.actuator.limits_rate())
    throw std::invalid_argument("actuator max_rate acts between control steps: it needs the sampled controller");
  const ProgramSample p0 = s.program->at(0.0);
  std::optional<TransientStart> start;
  if (s.baseline) {
    BaselineLaw(*s.baseline, s.setup.inertia);  // its checks of ζ, ω_n, δ
  } else {
    require_stable_gains(s.setup.law, s.setup.gains);
    // The start the law must accept (a singular law refuses one within its margin of 180°).
    start = transient_start(s.setup.law, s.setup.gains, s.initial.lambda, s.initial.omega_x, p0, s.setup.law.initial_states());
  }
  // The sampled controller's step bound at the start (onboard_controller.hpp); a baseline is held
  // to the same bound through its linear specification in setup.
  if (s.rate_hz > 0) {
    const OnboardController probe(s.setup.law, s.setup.gains, s.setup.inertia, s.initial.lambda);
    const double dt = 1 / s.rate_hz, bound = probe.dt_bound(s.initial.omega_x, p0.omega_z);
    if (!(dt <= bound))
      throw std::invalid_argument("dt = " + format_number(dt) + " s exceeds the onboard step bound " + format_number(bound) +
                                  " s at this run's start (|omega_x(0)| = " + format_number(s.initial.omega_x.norm()) +
                                  " rad/s): the controller needs at least " + format_number(std::ceil(1 / bound)) + " Hz");
  }
  return start;
}

}  // namespace

void require_flyable(const RunSpec& s) { checked_start(s); }

FlownRun fly(const RunSpec& s, const FlyOptions& o) {
  const std::optional<TransientStart> start = checked_start(s);
  FlownRun r;
  r.baseline = s.baseline.has_value();
  const ProgramSample p0 = s.program->at(0.0);
  r.phi0_deg = error_angle(s.initial.lambda, p0.lambda) * kDeg;
  const Eigen::Quaterniond nu = p0.lambda.conjugate() * s.initial.lambda;
  r.rate0 = (s.initial.omega_x - rotate_by_conjugate(nu, p0.omega_z)).norm();
  const double dt = s.rate_hz > 0 ? 1 / s.rate_hz : 0;
  const RateSensor gyro = dt > 0 ? (o.gyro ? o.gyro : spec_gyro(s)) : RateSensor();
  const AttitudeMeasurement attitude = o.attitude ? o.attitude : spec_attitude(s);
  // The sampled loops keep every stride-th control step; the continuous ones evaluate the rows on
  // the extension of the step that holds them (OutputGrid): the solution does not depend on them.
  const auto stride = dt > 0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(s.output_interval / dt))) : 1;
  std::uint64_t steps = 0;

  if (s.baseline) {
    const BaselineSpec& spec = *s.baseline;
    const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec, s.setup.inertia, p0, s.initial);
    RunFigures figures(*s.program, [&lin](double t) { return lin.phi_deg(t); }, s.settle_deg);
    auto row = [&](const LoopSample& x) {
      if (!o.keep_rows) return;
      r.samples.push_back(x), r.phi_deg.push_back(figures.phi_deg(x)), r.predicted_phi_deg.push_back(lin.phi_deg(x.t));
    };
    const BaselineSetup setup{spec, s.setup.inertia, s.setup.plant};
    flown(s, figures, r, [&] {
      if (dt > 0) {
        fly_baseline_intervals(setup, *s.program, s.torque, s.initial, s.duration, dt, gyro, attitude, std::ref(figures),
                               s.tolerances, o.keep_rows ? SampleObserver([&](const LoopSample& x) {
                                 if (steps++ % stride == 0) row(x);
                               }) : SampleObserver());
      } else {
        OutputGrid grid(s.output_interval, s.duration);
        fly_baseline_intervals(setup, *s.program, s.torque, s.initial, s.duration, 0, gyro, attitude,
                               observe_intervals(figures, grid, row, o.keep_rows), s.tolerances);
      }
    });
    r.run_samples = figures.intervals() + (figures.empty() ? 0 : 1);
    return r;
  }

  const Law& law = s.setup.law;
  const LawTransient exact(law, s.setup.gains, *start);
  RunFigures figures(*s.program, exact, law.error_variable(), s.settle_deg);
  auto row = [&](const LoopSample& x) {
    if (o.keep_rows) r.samples.push_back(x), r.exact_mu.push_back(exact.mu(x.t));
  };
  flown(s, figures, r, [&] {
    if (dt > 0) {
      AttitudeFixes fixes;
      if (s.fix_every > 0) fixes = AttitudeFixes{s.fix_every, attitude, s.fix_gain, s.fix_bias_gain};
      fly_onboard_intervals(s.setup, *s.program, s.torque, s.initial, s.duration, dt, gyro, std::ref(figures),
                            s.tolerances, fixes, o.keep_rows ? SampleObserver([&](const LoopSample& x) {
                              if (steps++ % stride == 0) row(x);
                            }) : SampleObserver(), o.seat);
    } else {
      OutputGrid grid(s.output_interval, s.duration);
      fly_closed_loop_intervals(s.setup, *s.program, s.torque, s.initial, s.duration,
                                observe_intervals(figures, grid, row, o.keep_rows), s.tolerances, o.seat);
    }
  });
  r.run_samples = figures.intervals() + (figures.empty() ? 0 : 1);
  return r;
}

}  // namespace etalon
