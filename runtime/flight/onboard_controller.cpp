#include "runtime/flight/onboard_controller.hpp"

#include "runtime/flight/law_kernel.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"

#include <stdexcept>

namespace etalon {

namespace {

// The program at fraction f ∈ [0, 1] of the step.
ProgramSample interpolate(const ProgramSample& a, const ProgramSample& b, double f) {
  return {a.lambda.slerp(f, b.lambda), (1 - f) * a.omega_z + f * b.omega_z,
          (1 - f) * a.eps_z + f * b.eps_z};
}

}  // namespace

OnboardController::OnboardController(Algorithm algorithm, const ScalarGains& gains,
                                     const InertiaTensor& inertia,
                                     const Eigen::Quaterniond& lambda0)
    : algorithm_(algorithm),
      gains_(gains),
      inertia_(inertia),
      lambda_(require_unit(lambda0, "lambda0")) {}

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

  // The torque at t; its (ṡ, ω̇0) is also the first RK4 stage.
  const LawOutput now = evaluate_law(algorithm_, lambda_, omega_measured, program_t, s_, omega0_,
                                     gains_, inertia_, M);

  // (ṡ, ω̇0) at fraction f of the step for the RK4 stage state (s, ω0).
  auto aux_rate = [&](double f, double s, double omega0) -> Eigen::Vector2d {
    const Eigen::Quaterniond lambda_f = lambda_ * rotation_increment(omega_measured, f * dt);
    const LawOutput out = evaluate_law(algorithm_, lambda_f, omega_measured,
                                       interpolate(program_t, program_t_plus_dt, f), s, omega0,
                                       gains_, inertia_, M);
    return {out.s_dot, out.omega0_dot};
  };
  const Eigen::Vector2d y(s_, omega0_);
  const Eigen::Vector2d k1(now.s_dot, now.omega0_dot);
  const Eigen::Vector2d k2 = aux_rate(0.5, y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]);
  const Eigen::Vector2d k3 = aux_rate(0.5, y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]);
  const Eigen::Vector2d k4 = aux_rate(1.0, y[0] + dt * k3[0], y[1] + dt * k3[1]);
  const Eigen::Vector2d y_next = y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  // Checked before any state changes, so a rejected step leaves the controller as it was.
  require_positive(y_next[0], "s after the step");
  require_finite(y_next[1], "omega0 after the step");
  // A product of unit quaternions is unit up to rounding; renormalizing keeps that rounding from
  // accumulating over millions of steps.
  lambda_ = (lambda_ * rotation_increment(omega_measured, dt)).normalized();
  s_ = y_next[0];
  omega0_ = y_next[1];
  return now.torque;
}

}  // namespace etalon
