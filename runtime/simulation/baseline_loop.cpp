#include "etalon/runtime/simulation/baseline_loop.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/hybrid_integration.hpp"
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

LoopSample make_sample(double t, const Eigen::Quaterniond& raw, const Eigen::Vector3d& omega, const ProgramSample& p,
                  const Eigen::Vector3d& torque, bool saturated, int sign) {
  const Eigen::Quaterniond lambda(raw.coeffs() / raw.norm());
  const Eigen::Quaterniond nu = p.lambda.conjugate() * lambda;  // ν* = λ̄°∘λ
  LoopSample s{t, lambda, omega, 0, 0, torque, to_vector4(nu), std::abs(raw.norm() - 1.0), saturated, sign};
  require_finite_sample(s);
  return s;
}

// The continuous loop on its branch: the law's sign (BaselineLaw::torque_on_branch) and the
// actuators' (actuator.hpp); both switch at located events (hybrid_integration.hpp), surface 0 the
// sign, surfaces 1… the actuator limit's.
struct ContinuousLoop {
  const BaselineSetup& setup;
  const BaselineLaw& law;
  const ProgramMotion& program;
  const ExternalTorque& disturbance;
  const ExternalTorque& on_body;
  int sign = 1;
  ActuatorBranch branch{};

  Eigen::Vector3d command(const State& x, double t) const {
    require_finite_state(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    try {
      return law.torque_on_branch(lambda, omega, program.at(t), M, sign);
    } catch (const std::invalid_argument& e) {
      throw LoopDivergence("torque", std::nan(""), t, std::string("cannot be formed at omega_x = ") +
                                                          format_vector(omega) + " (" + e.what() + ")");
    }
  }
  Eigen::Vector3d delivered(const State& x, double t) const {
    return setup.plant.actuator.on_branch(command(x, t), branch);
  }

  void operator()(const State& x, State& dxdt, double t) const {
    const Eigen::Vector3d U = delivered(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d M = require_finite(on_body(t, lambda, omega), "external torque M");
    const Eigen::Vector4d ld = attitude_rate(raw_attitude(x), omega);
    const Eigen::Vector3d wd = angular_acceleration(setup.plant_inertia(), omega, U, M);
    for (int i = 0; i < 4; ++i) dxdt[i] = ld[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = wd[i];
  }

  int surfaces() const { return 1 + setup.plant.actuator.surfaces(); }
  double margin(const State& x, double t, int j) const {
    if (j == 0) return law.sign_margin(raw_attitude(x).normalized(), program.at(t), sign);
    return setup.plant.actuator.margin(command(x, t), branch, j - 1);
  }
  void cross(const State& x, double t, int j) {
    if (j == 0) {
      sign = -sign;
      return;
    }
    setup.plant.actuator.cross(branch, command(x, t), j - 1);
  }

  LoopSample sample(const State& x, double t) const {
    return make_sample(t, raw_attitude(x), rate(x), program.at(t), delivered(x, t), branch.saturated(), sign);
  }
};

// One control interval of the sampled loop under the held torque; the extension is propagate_plant.
class SampledInterval final : public LoopInterval {
 public:
  SampledInterval(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& on_body,
                  const IntegrationTolerances& tolerances, const LoopSample& start, const State& x0, double t0,
                  const State& x1, double t1)
      : setup_(setup), program_(program), on_body_(on_body), tolerances_(tolerances), x0_(x0), x1_(x1), t0_(t0),
        t1_(t1), start_(start), end_(of(x1, t1)) {}
  const LoopSample& start() const override { return start_; }
  const LoopSample& end() const override { return end_; }
  bool saturated() const override { return start_.saturated; }
  LoopSample at(double t) const override {
    if (t <= t0_) return start_;
    if (t >= t1_) return end_;
    State x = x0_;
    propagate_plant(setup_.plant_inertia(), on_body_, start_.torque, x, t0_, t, tolerances_);
    return of(x, t);
  }
  LoopSample along(bool from_end, double h) const override {
    const State& x = from_end ? x1_ : x0_;
    const double t = from_end ? t1_ : t0_;
    const Eigen::Quaterniond raw = raw_attitude(x);
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector4d ld = attitude_rate(raw, omega);
    const Eigen::Vector3d wd = angular_acceleration(setup_.plant_inertia(), omega, start_.torque,
                                                    require_finite(on_body_(t, raw.normalized(), omega), "external torque M"));
    State probe = x;
    for (int i = 0; i < 4; ++i) probe[static_cast<std::size_t>(i)] += h * ld[i];
    for (int i = 0; i < 3; ++i) probe[static_cast<std::size_t>(4 + i)] += h * wd[i];
    return of(probe, t + h);
  }

 private:
  LoopSample of(const State& x, double t) const {
    return make_sample(t, raw_attitude(x), rate(x), program_.at(t), start_.torque, start_.saturated, start_.sign);
  }
  const BaselineSetup& setup_;
  const ProgramMotion& program_;
  const ExternalTorque& on_body_;
  const IntegrationTolerances& tolerances_;
  State x0_, x1_;
  double t0_, t1_;
  LoopSample start_, end_;
};

void fly(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
         const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
         const AttitudeMeasurement& attitude, const SampleObserver* observe, const IntervalObserver* intervals,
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
    ContinuousLoop loop{setup, law, program, disturbance, on_body};
    law.commit(raw_attitude(x).normalized(), program.at(0.0));  // the sign the law takes at the start
    loop.sign = law.last_sign();
    if (setup.plant.actuator.surfaces() > 0) loop.branch = setup.plant.actuator.branch_of(loop.command(x, 0.0));
    LoopSample start = loop.sample(x, 0.0);
    if (observe) (*observe)(start);
    int sign = loop.sign;
    ActuatorBranch branch = loop.branch;
    integrate_hybrid(loop, x, t_end, tolerances, [&](const State& x0, double t0, const State& x1, double t1) {
      if (loop.sign != sign || loop.branch != branch) start = loop.sample(x0, t0);  // crossed: the new branch
      sign = loop.sign, branch = loop.branch;
      const HybridInterval<State, ContinuousLoop> piece(loop, x0, t0, start, x1, t1);
      if (observe) (*observe)(piece.end());
      if (intervals) (*intervals)(piece);
      start = piece.end();
    });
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
    const LoopSample now = make_sample(t, raw, omega, p, torque, saturated, law.last_sign());
    if (observe) (*observe)(now);
    if (k == count) break;
    const State x0 = x;
    const double t1 = static_cast<double>(k + 1) * dt;
    propagate_plant(setup.plant_inertia(), on_body, torque, x, t, t1, tolerances, &carried);
    if (intervals) {
      require_finite_state(x, t1);
      (*intervals)(SampledInterval(setup, program, on_body, tolerances, now, x0, t, x, t1));
    }
  }
}

}  // namespace

void fly_baseline(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                  const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                  const AttitudeMeasurement& attitude, const SampleObserver& observe,
                  const IntegrationTolerances& tolerances) {
  fly(setup, program, disturbance, initial, t_end, dt, gyro, attitude, &observe, nullptr, tolerances);
}

void fly_baseline_intervals(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                            const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                            const AttitudeMeasurement& attitude, const IntervalObserver& observe,
                            const IntegrationTolerances& tolerances, const SampleObserver& samples) {
  fly(setup, program, disturbance, initial, t_end, dt, gyro, attitude, samples ? &samples : nullptr, &observe,
      tolerances);
}

}  // namespace etalon
