#include "runtime/flight/onboard_controller.hpp"

#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/reference_form.hpp"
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

// A state the step produced, at an RK4 stage or as its result: s ≤ 0 or a non-finite state means
// the step diverged (too long for the dynamics it met), not that an argument was bad, so it is a
// std::runtime_error naming the state, never the law's std::invalid_argument for its inputs.
void require_step_state(const Law& law, const LawStates& y, const LawStates& from, double dt,
                        const char* where) {
  const std::string step = " (from s = " + format_number(from[0]) + ", omega0 = " +
                           format_number(from[1]) + ", dt = " + format_number(dt) + ")";
  if (law.state_count() == 2 && !(y[0] > 0 && std::isfinite(y[0])))
    throw std::runtime_error(std::string("onboard step diverged: s ") + where + " would be " +
                             format_number(y[0]) + step);
  if (law.state_count() == 2 && !std::isfinite(y[1]))
    throw std::runtime_error(std::string("onboard step diverged: omega0 ") + where + " would be " +
                             format_number(y[1]) + step);
  if (!y.allFinite())
    throw std::runtime_error(std::string("onboard step diverged: states ") + where + " would be " +
                             format_vector(y) + step);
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
  require_stable_matrix_gains(law, gains);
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
      require_step_state(law_, y, states_, dt, "at an RK4 stage of the step");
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
  require_step_state(law_, next, states_, dt, "after the step");
  lambda_ = lambda_next;
  states_ = next;
  return now.torque;
}

}  // namespace etalon
