#include "runtime/flight/onboard_controller.hpp"

#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

// The program at fraction f ∈ [0, 1] of the step.
ProgramSample interpolate(const ProgramSample& a, const ProgramSample& b, double f) {
  return {a.lambda.slerp(f, b.lambda), (1 - f) * a.omega_z + f * b.omega_z,
          (1 - f) * a.eps_z + f * b.eps_z};
}

}  // namespace

OnboardController::OnboardController(const Law& law, const LawGains& gains,
                                     const InertiaTensor& inertia,
                                     const Eigen::Quaterniond& lambda0)
    : law_(law),
      gains_(gains),
      inertia_(inertia),
      lambda_(require_unit(lambda0, "lambda0")),
      states_(law.initial_states()) {
  if (gains.structure() != law.gain_structure())
    throw std::invalid_argument(std::string("law ") + law.id() + " takes " +
                                to_string(law.gain_structure()) + " gains, got " + gains.describe());
}

Eigen::Vector3d OnboardController::update(double dt, const Eigen::Vector3d& omega_measured,
                                          const ProgramSample& program_t,
                                          const ProgramSample& program_t_plus_dt,
                                          const Eigen::Vector3d& M) {
  require_positive(dt, "dt");
  require_unit(program_t_plus_dt.lambda, "program lambda at t + dt");
  const double hemisphere = program_t.lambda.dot(program_t_plus_dt.lambda);
  if (!(hemisphere > 0))
    throw std::invalid_argument(
        "program lambda at t and at t + dt must be continuous, got dot product " +
        format_number(hemisphere));

  // The torque at t; its state rates are also the first RK4 stage.
  const LawOutput now = law_.evaluate(lambda_, omega_measured, program_t, states_, gains_,
                                      inertia_, M);
  const Eigen::Quaterniond lambda_next = (lambda_ * rotation_increment(omega_measured, dt)).normalized();
  LawStates next = states_;
  if (law_.state_count() > 0) {
    // State rates at fraction f of the step for the RK4 stage state y.
    auto rate = [&](double f, const LawStates& y) -> LawStates {
      const Eigen::Quaterniond lambda_f = lambda_ * rotation_increment(omega_measured, f * dt);
      return law_.evaluate(lambda_f, omega_measured, interpolate(program_t, program_t_plus_dt, f),
                           y, gains_, inertia_, M)
          .state_rate;
    };
    const LawStates k1 = now.state_rate;
    const LawStates k2 = rate(0.5, states_ + 0.5 * dt * k1);
    const LawStates k3 = rate(0.5, states_ + 0.5 * dt * k2);
    const LawStates k4 = rate(1.0, states_ + dt * k3);
    next = states_ + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  // Checked before any state changes, so a rejected step leaves the controller as it was.
  if (!lambda_next.coeffs().allFinite())
    throw std::runtime_error("onboard step diverged: attitude after the step is " +
                             format_vector(to_vector4(lambda_next)));
  if (law_.state_count() == 2 && !(next[0] > 0 && std::isfinite(next[0])))
    throw std::runtime_error("onboard step diverged: s after the step would be " +
                             format_number(next[0]) + " (from s = " + format_number(states_[0]) +
                             ", dt = " + format_number(dt) + ")");
  if (!next.allFinite())
    throw std::runtime_error("onboard step diverged: states after the step would be " +
                             format_vector(next));
  lambda_ = lambda_next;
  states_ = next;
  return now.torque;
}

}  // namespace etalon
