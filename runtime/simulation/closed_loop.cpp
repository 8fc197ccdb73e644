#include "etalon/runtime/simulation/closed_loop.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 9>;  // λ0..λ3, ω_X, the law's states (s, ω0 or unused)

Eigen::Quaterniond raw_attitude(const State& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector3d rate(const State& x) { return {x[4], x[5], x[6]}; }

// The law is evaluated at the normalized attitude: the exact flow keeps |λ| = 1, the integrator's
// drift is rounding-level (reported per sample as norm_drift), not a physical state.
struct ClosedLoop {
  const LoopSetup& setup;
  const ProgramMotion& program;
  const ExternalTorque& disturbance;

  struct Evaluation {
    Eigen::Quaterniond lambda;
    ProgramSample program;
    Eigen::Vector3d M;         // told to the law
    LawOutput law;
    Eigen::Vector3d delivered;  // the actuators' share of law.torque (actuator.hpp)
    bool saturated;
    Eigen::Vector3d M_plant;    // M plus the torque the law is not told of
  };

  // LoopDivergence for a state that left the finite numbers, or at which the law cannot form a
  // finite output (loop_divergence.hpp).
  Evaluation evaluate(const State& x, double t) const {
    require_finite_state(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const ProgramSample p = program.at(t);
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    try {
      Evaluation e{lambda, p, M,
                   setup.law.evaluate(lambda, omega, p, LawStates(x[7], x[8]), setup.gains, setup.inertia, M),
                   Eigen::Vector3d::Zero(), false, M};
      e.delivered = setup.plant.actuator.limit(e.law.torque, e.saturated);
      if (setup.plant.unmodelled)
        e.M_plant += require_finite(setup.plant.unmodelled(t, lambda, omega), "unmodelled torque");
      return e;
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw LoopDivergence("torque", std::numeric_limits<double>::quiet_NaN(), t,
                           std::string("cannot be formed at omega_x = ") + format_vector(omega) +
                               ", s = " + format_number(x[7]) + ", omega0 = " + format_number(x[8]) +
                               " (" + e.what() + ")");
    }
  }

  void operator()(const State& x, State& dxdt, double t) const {
    const Evaluation e = evaluate(x, t);
    const Eigen::Vector4d lambda_dot = attitude_rate(raw_attitude(x), rate(x));
    const Eigen::Vector3d omega_dot =
        angular_acceleration(setup.plant_inertia(), rate(x), e.delivered, e.M_plant);
    for (int i = 0; i < 4; ++i) dxdt[i] = lambda_dot[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = omega_dot[i];
    dxdt[7] = e.law.state_rate[0];   // zero for a law without states
    dxdt[8] = e.law.state_rate[1];
  }
};

}  // namespace

namespace {

using Stepper = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;

Stepper make_stepper(const IntegrationTolerances& tolerances) {
  return Stepper{odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
      tolerances.abs_tol, tolerances.rel_tol)};
}

// The start both entry points take: λ(0) on λ°(0)'s hemisphere, as the onboard controller does
// (onboard_controller.hpp), and the law's start states.
State start_state(const LoopSetup& setup, const ProgramMotion& program, const BodyState& initial) {
  const Eigen::Vector4d l0 =
      to_vector4(in_hemisphere_of(initial.lambda.normalized(), program.at(0.0).lambda));
  const LawStates z0 = setup.law.initial_states();
  return {l0[0], l0[1], l0[2], l0[3], initial.omega_x[0], initial.omega_x[1], initial.omega_x[2],
          z0[0], z0[1]};
}

// A rate-of-change limit acts between control steps: the continuous law has none.
void require_continuous_actuator(const ActuatorLimits& a) {
  if (a.limits_rate())
    throw std::invalid_argument("actuator max_rate (" + format_number(a.max_rate) +
                                " N m/s) acts between control steps: it needs the sampled controller");
}

LoopSample sample_at(const ClosedLoop& loop, const State& s, double t) {
  const ClosedLoop::Evaluation e = loop.evaluate(s, t);
  const LoopSample sample{t, e.lambda, rate(s), s[7], s[8], e.delivered,
                          loop.setup.law.error(e.lambda, rate(s), e.program, LawStates(s[7], s[8]),
                                               loop.setup.gains).x,
                          std::abs(raw_attitude(s).norm() - 1.0), e.saturated};
  require_finite_sample(sample);
  return sample;
}

}  // namespace

std::vector<LoopSample> simulate_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                                             const ExternalTorque& disturbance,
                                             const BodyState& initial, double t_end,
                                             double output_interval,
                                             const IntegrationTolerances& tolerances) {
  require_valid_run(initial, t_end, output_interval, "output_interval", tolerances, setup.plant);
  require_continuous_actuator(setup.plant.actuator);
  require_stable_gains(setup.law, setup.gains);

  const auto count = static_cast<std::size_t>(std::floor(t_end / output_interval * (1 + 1e-9)));
  std::vector<double> times(count + 1);
  for (std::size_t k = 0; k <= count; ++k) times[k] = static_cast<double>(k) * output_interval;

  State x = start_state(setup, program, initial);
  const ClosedLoop loop{setup, program, disturbance};
  std::vector<LoopSample> samples;
  samples.reserve(times.size());
  auto observe = [&](const State& s, double t) { samples.push_back(sample_at(loop, s, t)); };
  Stepper stepper = make_stepper(tolerances);
  // The default checker aborts after 500 steps between outputs; tight tolerances over a long
  // output interval legitimately need more.
  odeint::integrate_times(boost::ref(stepper), loop, x, times.begin(), times.end(),
                          std::min(output_interval, 1e-3), observe,
                          odeint::max_step_checker(1000000));
  return samples;
}

void fly_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                     const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                     const SampleObserver& observe, const IntegrationTolerances& tolerances) {
  require_valid_run(initial, t_end, t_end, "t_end", tolerances, setup.plant);
  require_continuous_actuator(setup.plant.actuator);
  require_stable_gains(setup.law, setup.gains);
  State x = start_state(setup, program, initial);
  const ClosedLoop loop{setup, program, disturbance};
  Stepper stepper = make_stepper(tolerances);
  auto each_step = [&](const State& s, double t) { observe(sample_at(loop, s, t)); };
  odeint::integrate_adaptive(boost::ref(stepper), loop, x, 0.0, t_end, std::min(t_end, 1e-3), each_step);
}

}  // namespace etalon
