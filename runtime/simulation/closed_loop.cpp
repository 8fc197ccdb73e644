#include "etalon/runtime/simulation/closed_loop.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/hybrid_integration.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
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
// drift is rounding-level (reported per sample as norm_drift), not a physical state. The actuators
// deliver the law's torque on one branch of their limits at a time (actuator.hpp): the right-hand
// side is smooth on a branch, and the loop changes branch only at a located switch.
struct ClosedLoop {
  const LoopSetup& setup;
  const ProgramMotion& program;
  const ExternalTorque& disturbance;
  ActuatorBranch branch{};

  struct Evaluation {
    Eigen::Quaterniond lambda;
    ProgramSample program;
    Eigen::Vector3d M;         // told to the law
    LawOutput law;
    Eigen::Vector3d delivered;  // the actuators' share of law.torque on the branch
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
                   Eigen::Vector3d::Zero(), branch.saturated(), M};
      e.delivered = setup.plant.actuator.on_branch(e.law.torque, branch);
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

  LoopSample sample(const State& x, double t) const;
};

using Fehlberg78 = odeint::runge_kutta_fehlberg78<State>;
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

// The checks of every entry point: the run's arguments, no rate limit, stable gains.
void require_valid_continuous_run(const LoopSetup& setup, const BodyState& initial, double t_end, double step,
                                  const char* step_name, const IntegrationTolerances& tolerances) {
  require_valid_run(initial, t_end, step, step_name, tolerances, setup.plant);
  require_continuous_actuator(setup.plant.actuator);
  require_stable_gains(setup.law, setup.gains);
}

LoopSample ClosedLoop::sample(const State& s, double t) const {
  const ClosedLoop::Evaluation e = evaluate(s, t);
  const LoopSample sample{t, e.lambda, rate(s), s[7], s[8], e.delivered,
                          setup.law.error(e.lambda, rate(s), e.program, LawStates(s[7], s[8]), setup.gains).x,
                          std::abs(raw_attitude(s).norm() - 1.0), e.saturated};
  require_finite_sample(sample);
  return sample;
}

// The loop's actuator branch as a hybrid system (hybrid_integration.hpp): surface j's margin is its
// switching function |U_j| − U_max (|U| − U_max) signed to be ≥ 0 while the branch holds.
struct HybridLoop {
  ClosedLoop& loop;
  bool crossed = false;
  void operator()(const State& x, State& dxdt, double t) const { loop(x, dxdt, t); }
  int surfaces() const { return loop.setup.plant.actuator.surfaces(); }
  double margin(const State& x, double t, int j) const {
    return loop.setup.plant.actuator.margin(loop.evaluate(x, t).law.torque, loop.branch, j);
  }
  void cross(const State& x, double t, int j) {
    loop.setup.plant.actuator.cross(loop.branch, loop.evaluate(x, t).law.torque, j);
    crossed = true;
  }
};

// The loop on its branch as hybrid_integration.hpp integrates it, and the run's start sample; every
// piece goes to `on_interval`, the first sample to `on_start`.
template <class OnStart, class OnInterval>
void fly_hybrid(ClosedLoop& loop, const State& x_start, double t_end, const IntegrationTolerances& tolerances,
                OnStart&& on_start, OnInterval&& on_interval) {
  const ActuatorLimits& actuator = loop.setup.plant.actuator;
  if (actuator.surfaces() > 0) loop.branch = actuator.branch_of(loop.evaluate(x_start, 0.0).law.torque);
  LoopSample start = loop.sample(x_start, 0.0);
  on_start(start);
  HybridLoop hybrid{loop};
  integrate_hybrid(hybrid, x_start, t_end, tolerances, [&](const State& x0, double t0, const State& x1, double t1) {
    if (hybrid.crossed) start = loop.sample(x0, t0), hybrid.crossed = false;  // on the new branch
    const HybridInterval<State, ClosedLoop> piece(loop, x0, t0, start, x1, t1);
    on_interval(piece);
    start = piece.end();
  });
}

}  // namespace

std::vector<LoopSample> simulate_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                                             const ExternalTorque& disturbance,
                                             const BodyState& initial, double t_end,
                                             double output_interval,
                                             const IntegrationTolerances& tolerances) {
  require_valid_continuous_run(setup, initial, t_end, output_interval, "output_interval", tolerances);

  OutputGrid grid(output_interval, t_end);
  std::vector<LoopSample> samples;
  samples.reserve(grid.rows());
  // The output times lie on the run's own solution: evaluated on the extension of the piece that
  // holds them, so the solution does not depend on output_interval.
  fly_closed_loop_intervals(setup, program, disturbance, initial, t_end,
                            [&](const LoopInterval& piece) {
                              grid(piece, [&samples](const LoopSample& row) { samples.push_back(row); });
                            },
                            tolerances);
  return samples;
}

void fly_closed_loop_intervals(const LoopSetup& setup, const ProgramMotion& program,
                               const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                               const IntervalObserver& observe, const IntegrationTolerances& tolerances) {
  require_valid_continuous_run(setup, initial, t_end, t_end, "t_end", tolerances);
  ClosedLoop loop{setup, program, disturbance};
  fly_hybrid(loop, start_state(setup, program, initial), t_end, tolerances, [](const LoopSample&) {}, observe);
}

void fly_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                     const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                     const SampleObserver& observe, const IntegrationTolerances& tolerances) {
  require_valid_continuous_run(setup, initial, t_end, t_end, "t_end", tolerances);
  ClosedLoop loop{setup, program, disturbance};
  fly_hybrid(loop, start_state(setup, program, initial), t_end, tolerances, observe,
             [&](const LoopInterval& piece) { observe(piece.end()); });
}

}  // namespace etalon
