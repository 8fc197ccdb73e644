#include "runtime/simulation/onboard_loop.hpp"

#include "runtime/flight/onboard_controller.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"
#include "runtime/simulation/odeint.hpp"
#include "runtime/simulation/rigid_body.hpp"

#include <array>
#include <cmath>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 7>;  // λ0..λ3, ω_X

Eigen::Quaterniond raw_attitude(const State& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector3d rate(const State& x) { return {x[4], x[5], x[6]}; }

// The body under a held control torque and the true M_X(t, λ, ω_X).
struct Body {
  const InertiaTensor& inertia;
  const ExternalTorque& disturbance;
  Eigen::Vector3d torque;

  void operator()(const State& x, State& dxdt, double t) const {
    require_finite_state(x, t);  // LoopDivergence (loop_divergence.hpp)
    const Eigen::Quaterniond lambda = raw_attitude(x);
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d M =
        require_finite(disturbance(t, lambda.normalized(), omega), "external torque M");
    const Eigen::Vector4d lambda_dot = attitude_rate(lambda, omega);
    const Eigen::Vector3d omega_dot = angular_acceleration(inertia, omega, torque, M);
    for (int i = 0; i < 4; ++i) dxdt[i] = lambda_dot[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = omega_dot[i];
  }
};

}  // namespace

std::vector<LoopSample> simulate_onboard(const LoopSetup& setup, const ProgramMotion& program,
                                         const ExternalTorque& disturbance,
                                         const BodyState& initial, double t_end, double dt,
                                         const IntegrationTolerances& tolerances) {
  require_valid_run(initial, t_end, dt, "dt", tolerances);

  const auto count = static_cast<std::size_t>(std::floor(t_end / dt * (1 + 1e-9)));
  OnboardController controller(setup.law, setup.gains, setup.inertia, initial.lambda);
  const Eigen::Vector4d l0 = to_vector4(initial.lambda);
  State x{l0[0], l0[1], l0[2], l0[3], initial.omega_x[0], initial.omega_x[1], initial.omega_x[2]};
  odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>> stepper{
      odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
          tolerances.abs_tol, tolerances.rel_tol)};
  std::vector<LoopSample> samples;
  samples.reserve(count + 1);
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double t_next = static_cast<double>(k + 1) * dt;
    require_finite_state(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    // A body spun beyond what any controller measures is the loop's divergence, not a caller's rate
    // (at k = 0 it is the caller's: the controller refuses it).
    if (k > 0 && !(omega.norm() <= OnboardController::max_rate))
      throw LoopDivergence("omega_x", omega.norm(), t,
                           "= " + format_vector(omega) + ": |omega_x| exceeds the controller's " +
                               format_number(OnboardController::max_rate) + " rad/s");
    const ProgramSample program_now = program.at(t);
    // The measured rate is the body's; M is known exactly, as in the continuous loop.
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    const Eigen::Vector3d torque = controller.update(dt, omega, program_now, M);
    const LawStates states = controller.states();
    // The body's λ on the controller's hemisphere (the same attitude), so μ is the law's variable.
    const Eigen::Quaterniond body = in_hemisphere_of(lambda, controller.lambda());
    const LoopSample sample{t, body, omega, states[0], states[1], torque,
                            setup.law.error(body, omega, program_now, states, setup.gains).x,
                            std::abs(raw_attitude(x).norm() - 1.0)};
    require_finite_sample(sample);
    samples.push_back(sample);
    if (k == count) break;
    odeint::integrate_adaptive(stepper, Body{setup.inertia, disturbance, torque}, x, t, t_next, dt);
  }
  return samples;
}

}  // namespace etalon
