#include "etalon/runtime/simulation/baseline_loop.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 7>;  // λ0..λ3 (not renormalized), ω_X

Eigen::Quaterniond raw_attitude(const State& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector3d rate(const State& x) { return {x[4], x[5], x[6]}; }

// M plus the torque the law is not told of.
ExternalTorque plant_torque(const BaselineSetup& setup, const ExternalTorque& disturbance) {
  if (!setup.plant.unmodelled) return disturbance;
  return [&setup, &disturbance](double t, const Eigen::Quaterniond& l, const Eigen::Vector3d& w) {
    return (disturbance(t, l, w) + require_finite(setup.plant.unmodelled(t, l, w), "unmodelled torque")).eval();
  };
}

LoopSample sample(double t, const Eigen::Quaterniond& raw, const Eigen::Vector3d& omega, const ProgramSample& p,
                  const Eigen::Vector3d& torque, bool saturated, int sign) {
  const Eigen::Quaterniond lambda(raw.coeffs() / raw.norm());
  const Eigen::Quaterniond nu = p.lambda.conjugate() * lambda;  // ν* = λ̄°∘λ
  LoopSample s{t, lambda, omega, 0, 0, torque, to_vector4(nu), std::abs(raw.norm() - 1.0), saturated, sign};
  require_finite_sample(s);
  return s;
}

// The continuous loop: the law's h held over each step, switched between steps.
struct ContinuousLoop {
  const BaselineSetup& setup;
  const BaselineLaw& law;
  const ProgramMotion& program;
  const ExternalTorque& disturbance;
  const ExternalTorque& on_body;

  Eigen::Vector3d torque(const State& x, double t, bool& saturated) const {
    require_finite_state(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    Eigen::Vector3d U;
    try {
      U = law.torque_held(lambda, omega, program.at(t), M);
    } catch (const std::invalid_argument& e) {
      throw LoopDivergence("torque", std::nan(""), t, std::string("cannot be formed at omega_x = ") +
                                                          format_vector(omega) + " (" + e.what() + ")");
    }
    return setup.plant.actuator.limit(U, saturated);
  }

  void operator()(const State& x, State& dxdt, double t) const {
    bool saturated = false;
    const Eigen::Vector3d U = torque(x, t, saturated);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d M = require_finite(on_body(t, lambda, omega), "external torque M");
    const Eigen::Vector4d ld = attitude_rate(raw_attitude(x), omega);
    const Eigen::Vector3d wd = angular_acceleration(setup.plant_inertia(), omega, U, M);
    for (int i = 0; i < 4; ++i) dxdt[i] = ld[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = wd[i];
  }
};

}  // namespace

void fly_baseline(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                  const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                  const AttitudeMeasurement& attitude, const SampleObserver& observe,
                  const IntegrationTolerances& tolerances) {
  if (!(std::isfinite(dt) && dt >= 0))
    throw std::invalid_argument("baseline dt must be finite and >= 0 (0: continuous), got " + format_number(dt));
  require_valid_run(initial, t_end, dt > 0 ? dt : t_end, dt > 0 ? "dt" : "t_end", tolerances, setup.plant);
  BaselineLaw law(setup.spec, setup.inertia);
  const ExternalTorque on_body = plant_torque(setup, disturbance);
  const Eigen::Vector4d l0 = to_vector4(initial.lambda.normalized());
  State x{l0[0], l0[1], l0[2], l0[3], initial.omega_x[0], initial.omega_x[1], initial.omega_x[2]};

  if (dt == 0) {
    if (setup.plant.actuator.limits_rate())
      throw std::invalid_argument("actuator max_rate (" + format_number(setup.plant.actuator.max_rate) +
                                  " N m/s) acts between control steps: it needs the sampled controller");
    if (gyro || attitude)
      throw std::invalid_argument("a gyro or attitude sensor needs the sampled controller (dt > 0)");
    const ContinuousLoop loop{setup, law, program, disturbance, on_body};
    auto emit = [&](const State& s, double t) {
      law.commit(raw_attitude(s).normalized(), program.at(t));  // the switch, between steps
      bool saturated = false;
      const Eigen::Vector3d U = loop.torque(s, t, saturated);
      observe(sample(t, raw_attitude(s), rate(s), program.at(t), U, saturated, law.last_sign()));
    };
    using Stepper = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;
    Stepper stepper{odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
        tolerances.abs_tol, tolerances.rel_tol)};
    emit(x, 0.0);
    // Pieces of baseline_piece_s, each integrated adaptively, h committed after every step.
    const double piece = baseline_piece_s(setup.spec.kind);
    const auto pieces = static_cast<std::size_t>(std::ceil(t_end / piece * (1 - 1e-12)));
    double t = 0, h = std::min(t_end, 1e-3);
    for (std::size_t k = 1; k <= pieces; ++k) {
      const double t1 = k == pieces ? t_end : static_cast<double>(k) * piece;
      odeint::integrate_adaptive(boost::ref(stepper), loop, x, t, t1, std::min(h, t1 - t),
                                 [&](const State& s, double ts) { if (ts > t) emit(s, ts); });
      t = t1;
    }
    return;
  }

  const auto count = static_cast<std::size_t>(std::floor(t_end / dt * (1 + 1e-9)));
  PlantRate carried;
  Eigen::Vector3d held = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = static_cast<double>(k) * dt;
    require_finite_state(x, t);
    const Eigen::Quaterniond raw = raw_attitude(x);
    const Eigen::Quaterniond lambda(raw.coeffs() / raw.norm());
    const Eigen::Vector3d omega = rate(x);
    const ProgramSample p = program.at(t);
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    Eigen::Vector3d measured = omega;
    if (gyro) {
      measured = gyro(t, omega);
      if (!measured.allFinite())
        throw std::invalid_argument("gyro rate " + format_vector(measured) + " at t = " + format_number(t) +
                                    " s is not finite");
    }
    // The measured attitude on the integrated λ's sign: a continuous quaternion, which is what the
    // hysteretic law's memory needs (a sensor that returns q0 ≥ 0 would defeat it).
    const Eigen::Quaterniond seen = attitude ? in_hemisphere_of(attitude(t, lambda), lambda) : lambda;
    Eigen::Vector3d command;
    try {
      command = law.torque(seen, measured, p, M);
    } catch (const std::invalid_argument& e) {
      throw LoopDivergence("torque", std::nan(""), t, std::string("cannot be formed at omega_x = ") +
                                                          format_vector(omega) + " (" + e.what() + ")");
    }
    bool saturated = false;
    const Eigen::Vector3d torque = k == 0 ? setup.plant.actuator.limit(command, saturated)
                                          : setup.plant.actuator.limit(command, held, dt, saturated);
    held = torque;
    observe(sample(t, raw, omega, p, torque, saturated, law.last_sign()));
    if (k == count) break;
    propagate_plant(setup.plant_inertia(), on_body, torque, x, t, static_cast<double>(k + 1) * dt, tolerances,
                    &carried);
  }
}

}  // namespace etalon
