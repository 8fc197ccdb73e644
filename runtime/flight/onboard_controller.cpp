#include "etalon/runtime/flight/onboard_controller.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

// The program at fraction f ∈ [0, 1] of the step.
ProgramSample interpolate(const ProgramSample& a, const ProgramSample& b, double f) {
  return {a.lambda.slerp(f, b.lambda), (1 - f) * a.omega_z + f * b.omega_z,
          (1 - f) * a.eps_z + f * b.eps_z};
}

double spectral_radius(const Law& law, const LawGains& gains) {
  const Eigen::MatrixXd A = reference_form_system(law, gains);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

const Eigen::Vector3d& require_rate(const Eigen::Vector3d& omega, const char* name) {
  require_finite(omega, name);
  if (!(omega.norm() <= OnboardController::max_rate))
    throw std::invalid_argument(std::string(name) + " must have |" + name + "| <= " +
                                format_number(OnboardController::max_rate) + " rad/s, got " +
                                format_vector(omega));
  return omega;
}

ProgramSample checked_program(const ProgramSample& p) {
  return {normalized_unit(p.lambda, "program lambda"), require_rate(p.omega_z, "program omega_z"),
          require_finite(p.eps_z, "program eps_z")};
}

ProgramSample checked_program_mid(const ProgramSample& p) {
  return {normalized_unit(p.lambda, "program_mid lambda"), require_rate(p.omega_z, "program_mid omega_z"),
          require_finite(p.eps_z, "program_mid eps_z")};
}

}  // namespace

OnboardController::OnboardController(const Law& law, const LawGains& gains,
                                     const InertiaTensor& inertia,
                                     const Eigen::Quaterniond& lambda0)
    : law_(law),
      gains_(gains),
      inertia_(inertia),
      rho_(0.0),
      lambda_(normalized_unit(lambda0, "lambda0")),
      states_(law.initial_states()) {
  if (gains.structure() != law.gain_structure())
    throw std::invalid_argument(std::string("law ") + law.id() + " takes " +
                                to_string(law.gain_structure()) + " gains, got " + gains.describe());
  require_stable_gains(law, gains);
  rho_ = spectral_radius(law, gains);
}

double OnboardController::dt_bound(const Eigen::Vector3d& omega_x,
                                   const Eigen::Vector3d& omega_z) const {
  return max_step_phase / (rho_ + omega_x.norm() + omega_z.norm());
}

void OnboardController::reset(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& rate) {
  const Eigen::Quaterniond lambda = normalized_unit(attitude, "reset attitude");
  require_rate(rate, "reset rate");
  lambda_ = lambda;
  states_ = law_.initial_states();
  previous_.has_rate = true;
  previous_.has_program = false;
  previous_.omega = bias_enabled_ ? Eigen::Vector3d(rate - bias_) : rate;
  fix_clock_running_ = false;
  since_fix_ = 0;
  previous_.has_state_rate = false;
  hemisphere_pending_ = true;
}

// The law at one instant of the step. A non-finite output (the front end's std::runtime_error) is
// blamed on whoever caused it: if the law's start states give a finite output at the same inputs,
// the controller's states did (ControllerDivergence); otherwise the inputs are beyond the range the
// law can form a torque in (std::invalid_argument naming them).
LawOutput OnboardController::evaluate(const Eigen::Quaterniond& lambda,
                                      const Eigen::Vector3d& omega, const ProgramSample& program,
                                      const LawStates& states, const Eigen::Vector3d& M,
                                      const char* where) const {
  try {
    return law_.evaluate(lambda, omega, program, states, gains_, inertia_, M);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::runtime_error& e) {
    bool inputs_fine = true;
    try {
      (void)law_.evaluate(lambda, omega, program, law_.initial_states(), gains_, inertia_, M);
    } catch (const std::runtime_error&) {
      inputs_fine = false;
    }
    if (inputs_fine)
      throw ControllerDivergence("states", states[0],
                                 "(s, omega0) = " + format_vector(states) + " " + where +
                                 " make the law's output non-finite (" + e.what() + ")");
    throw std::invalid_argument(std::string("the law cannot form a finite torque at omega_x = ") +
                                format_vector(omega) + ", M = " + format_vector(M) +
                                ", program omega_z = " + format_vector(program.omega_z) +
                                ", eps_z = " + format_vector(program.eps_z) + " (" + e.what() +
                                ")");
  }
}

void OnboardController::require_states_in_range(const LawStates& y, double dt,
                                                const char* where) const {
  if (law_.state_count() != 2) return;
  const double phase = dt * (rho_ * std::sqrt(y[0]) + std::abs(y[1]));
  // The usual call passes every test below (phase is NaN unless y[0] > 0 and y[1] are finite);
  // the message is formed only for a step that fails, not at each of the five calls per update.
  if (y[0] > 0 && y[0] <= max_s && phase <= max_state_phase) return;
  const std::string from = " " + std::string(where) + " (from s = " + format_number(states_[0]) +
                           ", omega0 = " + format_number(states_[1]) +
                           ", dt = " + format_number(dt) + ")";
  if (!(y[0] > 0 && std::isfinite(y[0])))
    throw ControllerDivergence("s", y[0], "= " + format_number(y[0]) + " (must be > 0)" + from);
  if (!std::isfinite(y[1]))
    throw ControllerDivergence("omega0", y[1], "= " + format_number(y[1]) + from);
  if (!(y[0] <= max_s))
    throw ControllerDivergence("s", y[0],
                               "= " + format_number(y[0]) + " exceeds " + format_number(max_s) +
                                   " (N = nu/s passed near 0)" + from);
  if (!(phase <= max_state_phase))
    throw ControllerDivergence(
        std::abs(y[1]) >= rho_ * std::sqrt(y[0]) ? "omega0" : "s",
        std::abs(y[1]) >= rho_ * std::sqrt(y[0]) ? y[1] : y[0],
        "too fast for the step: dt (rho sqrt(s) + |omega0|) = " + format_number(phase) + " > " +
            format_number(max_state_phase) + " with s = " + format_number(y[0]) +
            ", omega0 = " + format_number(y[1]) + from);
}

Eigen::Vector3d OnboardController::update(double dt, const Eigen::Vector3d& omega_measured,
                                          const ProgramSample& program, const Eigen::Vector3d& M) {
  return step(dt, omega_measured, program, M, nullptr);
}

Eigen::Vector3d OnboardController::update(double dt, const Eigen::Vector3d& omega_measured,
                                          const ProgramSample& program, const Eigen::Vector3d& M,
                                          const Eigen::Quaterniond& attitude_estimate) {
  return step(dt, omega_measured, program, M, &attitude_estimate);
}

Eigen::Vector3d OnboardController::update(double dt, const Eigen::Vector3d& omega_measured,
                                          const ProgramSample& program, const ProgramSample& program_mid,
                                          const Eigen::Vector3d& M) {
  return step(dt, omega_measured, program, M, nullptr, &program_mid);
}

Eigen::Vector3d OnboardController::step(double dt, const Eigen::Vector3d& omega_caller,
                                        const ProgramSample& program_in, const Eigen::Vector3d& M,
                                        const Eigen::Quaterniond* estimate_in,
                                        const ProgramSample* program_mid_in) {
  require_positive(dt, "dt");
  require_rate(omega_caller, "omega_x");
  require_finite(M, "M");
  const ProgramSample program = checked_program(program_in);
  const ProgramSample program_mid = program_mid_in ? checked_program_mid(*program_mid_in) : program;
  if (program_mid_in && !(program.lambda.dot(program_mid.lambda) > 0))
    throw std::invalid_argument(
        "program_mid lambda at t + dt/2 must be continuous with the program at t, got dot product " +
        format_number(program.lambda.dot(program_mid.lambda)));
  const Eigen::Quaterniond estimate =
      estimate_in ? normalized_unit(*estimate_in, "attitude estimate") : Eigen::Quaterniond::Identity();
  // The rate the step uses: the gyro's, less the bias estimate when it is enabled (without it the
  // caller's value itself, so the default numerics are those of the gyro-only controller).
  const Eigen::Vector3d omega_measured =
      bias_enabled_ ? Eigen::Vector3d(omega_caller - bias_) : omega_caller;
  // The interval turns at the larger of the two samples' rates.
  Eigen::Vector3d omega_x = omega_measured, omega_z = program.omega_z;
  if (previous_.has_rate && previous_.omega.norm() > omega_x.norm()) omega_x = previous_.omega;
  if (previous_.has_program && previous_.program.omega_z.norm() > omega_z.norm())
    omega_z = previous_.program.omega_z;
  const double bound = dt_bound(omega_x, omega_z);
  if (!(dt <= bound))
    throw std::invalid_argument(
        "dt = " + format_number(dt) + " s exceeds the onboard step bound " +
        format_number(max_step_phase) + " / (rho + |omega_x| + |omega_z|) = " +
        format_number(bound) + " s (rho = " + format_number(rho_) +
        " of the reference form for " + gains_.describe() +
        ", |omega_x| = " + format_number(omega_x.norm()) +
        ", |omega_z| = " + format_number(omega_z.norm()) +
        "): above it the discrete integration of lambda, s and omega0 is not stable");
  if (previous_.has_program) {
    const double hemisphere = previous_.program.lambda.dot(program.lambda);
    if (!(hemisphere > 0))
      throw std::invalid_argument(
          "program lambda at t - dt and at t must be continuous, got dot product " +
          format_number(hemisphere));
  }

  // The hemisphere of λ° at the run's first sample (see the header), chosen before the states
  // are integrated (their rates depend on the sign of ν0); the sign never changes later.
  Eigen::Quaterniond lambda_start = lambda_;
  Eigen::Quaterniond lambda_next = lambda_;
  LawStates next = states_;
  const bool advances = previous_.has_rate;
  if (!previous_.has_rate) {
    lambda_next = in_hemisphere_of(estimate_in ? estimate : lambda_, program.lambda);
  } else {
    const Eigen::Vector3d& omega_a = previous_.omega;
    const ProgramSample& program_a = previous_.has_program ? previous_.program : program;
    const Eigen::Quaterniond increment = coning_increment(omega_a, omega_measured, dt, dt);
    if (hemisphere_pending_ && (lambda_start * increment).dot(program.lambda) < 0)
      lambda_start.coeffs() = -lambda_start.coeffs();  // −λ: the same attitude
    lambda_next = (lambda_start * increment).normalized();
    if (law_.state_count() > 0) {
      // λ, rate and program at fraction f of the interval; the two midpoint stages share one.
      struct Along {
        Eigen::Quaterniond lambda;
        Eigen::Vector3d omega;
        ProgramSample program;
      };
      auto along = [&](double f, const Eigen::Quaterniond& lambda_f) -> Along {
        return {lambda_f, (1 - f) * omega_a + f * omega_measured, interpolate(program_a, program, f)};
      };
      const Along start = along(0.0, lambda_start);
      const Along mid = along(0.5, lambda_start * coning_increment(omega_a, omega_measured, dt, 0.5 * dt));
      const Along end = along(1.0, lambda_start * increment);
      // State rates along the interval for the RK4 stage state y.
      auto rate = [&](const Along& a, const LawStates& y) -> LawStates {
        require_states_in_range(y, dt, "at an RK4 stage of the step");
        return evaluate(a.lambda, a.omega, a.program, y, Eigen::Vector3d::Zero(),
                        "at an RK4 stage of the step")
            .state_rate;
      };
      const bool first_stage_known = previous_.has_state_rate && previous_.has_program && !hemisphere_pending_;
      if (first_stage_known) require_states_in_range(states_, dt, "at an RK4 stage of the step");
      const LawStates k1 = first_stage_known ? previous_.state_rate : rate(start, states_);
      const LawStates k2 = rate(mid, states_ + 0.5 * dt * k1);
      const LawStates k3 = rate(mid, states_ + 0.5 * dt * k2);
      const LawStates k4 = rate(end, states_ + dt * k3);
      next = states_ + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    if (!lambda_next.coeffs().allFinite())
      throw ControllerDivergence("lambda", lambda_next.w(),
                                 "after the step would be " +
                                     format_vector(to_vector4(lambda_next)));
    // External estimate: λ(t) is the caller's, on the propagated λ's hemisphere.
    if (estimate_in) lambda_next = in_hemisphere_of(estimate, lambda_next);
  }
  // Checked before any state changes, so a rejected step leaves the controller as it was.
  require_states_in_range(next, dt, "after the step");
  const LawOutput now = evaluate(lambda_next, omega_measured, program, next, M, "at the sample");
  Eigen::Vector3d torque = now.torque;
  if (program_mid_in) {  // the held-interval torque at the predicted t + dt/2 (see the header)
    const double h = 0.5 * dt;
    const LawStates states_mid = next + h * now.state_rate;
    require_states_in_range(states_mid, dt, "at the mid-interval prediction");
    torque = evaluate((lambda_next * rotation_increment(omega_measured, h)).normalized(),
                      omega_measured + h * now.eps_x, program_mid, states_mid, M,
                      "at the mid-interval prediction")
                 .torque;
  }
  lambda_ = lambda_next;
  states_ = next;
  previous_.has_rate = true;
  previous_.has_program = true;
  previous_.omega = omega_measured;
  previous_.program = program;
  previous_.has_state_rate = true;
  previous_.state_rate = now.state_rate;
  hemisphere_pending_ = false;
  if (advances) since_fix_ += dt;
  return torque;
}

namespace {

// The rotation vector δθ of a unit quaternion δ with δ0 ≥ 0: δ = exp(δθ/2), |δθ| ≤ π.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& delta) {
  const double n = delta.vec().norm();
  if (n == 0) return Eigen::Vector3d::Zero();
  return (2 * std::atan2(n, delta.w()) / n) * delta.vec();
}

}  // namespace

void OnboardController::apply_attitude_fix(const Eigen::Quaterniond& measured_attitude,
                                           double gain) {
  const Eigen::Quaterniond measured = normalized_unit(measured_attitude, "attitude fix");
  if (!(gain > 0 && gain <= 1))
    throw std::invalid_argument("attitude fix gain must be in (0, 1], got " + format_number(gain));
  const Eigen::Quaterniond target = in_hemisphere_of(measured, lambda_);
  const Eigen::Vector3d dtheta = rotation_vector(lambda_.conjugate() * target);
  Eigen::Vector3d bias = bias_;
  if (bias_enabled_ && fix_clock_running_ && since_fix_ > 0) {
    bias = bias_ - (bias_gain_ / since_fix_) * dtheta;
    if (!(bias.allFinite() && bias.norm() <= bias_limit_))
      throw std::invalid_argument(
          "attitude fix " + format_vector(to_vector4(measured)) + " would make the bias estimate " +
          format_vector(bias) + " rad/s (|b| <= " + format_number(bias_limit_) +
          "): innovation " + format_vector(dtheta) + " rad over " + format_number(since_fix_) +
          " s since the last fix");
  }
  // Checked above, committed below: a refused fix changes nothing.
  lambda_ = gain == 1 ? target : Eigen::Quaterniond((lambda_ * rotation_increment(gain * dtheta, 1.0)).normalized());
  if (bias_enabled_) {
    if (previous_.has_rate) previous_.omega += bias_ - bias;  // the previous sample, re-corrected
    bias_ = bias;
  }
  previous_.has_state_rate = false;  // the cached first stage was at the old λ
  fix_clock_running_ = true;
  since_fix_ = 0;
}

void OnboardController::enable_bias_estimate(double gain, double limit) {
  if (!(gain > 0 && gain <= 1))
    throw std::invalid_argument("bias estimate gain must be in (0, 1], got " + format_number(gain));
  if (!(limit > 0 && limit <= max_rate && limit >= bias_.norm()))
    throw std::invalid_argument("bias estimate limit must be in (0, " + format_number(max_rate) +
                                "] rad/s and >= |bias| = " + format_number(bias_.norm()) +
                                ", got " + format_number(limit));
  bias_enabled_ = true;
  bias_gain_ = gain;
  bias_limit_ = limit;
}

}  // namespace etalon
