#include "etalon/runtime/simulation/onboard_loop.hpp"

#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

Eigen::Quaterniond raw_attitude(const PlantState& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector3d rate(const PlantState& x) { return {x[4], x[5], x[6]}; }

std::size_t last_step(double t_end, double dt) {
  return static_cast<std::size_t>(std::floor(t_end / dt * (1 + 1e-9)));
}

// What the sampled loop holds over a control interval [t_k, t_k+1]: the torque, the controller's
// states and attitude sign after the update at t_k.
struct Held {
  Eigen::Vector3d torque;
  LawStates states;
  Eigen::Quaterniond controller_lambda;
  bool saturated;
};

struct OnboardPlant {
  const LoopSetup& setup;
  const ProgramMotion& program;
  const ExternalTorque& on_body;  // M plus the torque the law is not told of
  const IntegrationTolerances& tolerances;

  // The sample of the body state x at t under what is held: μ the law's variable at the body's λ
  // (on the controller's hemisphere) and the held states.
  LoopSample sample(const PlantState& x, double t, const Held& held) const {
    const Eigen::Quaterniond raw = raw_attitude(x);
    const double raw_norm = raw.norm();
    const Eigen::Quaterniond body = in_hemisphere_of(Eigen::Quaterniond(raw.coeffs() / raw_norm), held.controller_lambda);
    const Eigen::Vector3d omega = rate(x);
    const LoopSample s{t, body, omega, held.states[0], held.states[1], held.torque,
                       setup.law.error(body, omega, program.at(t), held.states, setup.gains).x,
                       std::abs(raw_norm - 1.0), held.saturated};
    require_finite_sample(s);
    return s;
  }
};

// One control interval; the extension is propagate_plant from t_k under the held torque.
class OnboardInterval final : public LoopInterval {
 public:
  OnboardInterval(const OnboardPlant& plant, const Held& held, const PlantState& x0, double t0,
                  const LoopSample& start, const PlantState& x1, double t1)
      : plant_(plant), held_(held), x0_(x0), x1_(x1), t0_(t0), t1_(t1), start_(start),
        end_(plant.sample(x1, t1, held)) {}
  const LoopSample& start() const override { return start_; }
  const LoopSample& end() const override { return end_; }
  bool saturated() const override { return held_.saturated; }
  LoopSample at(double t) const override {
    if (t <= t0_) return start_;
    if (t >= t1_) return end_;
    PlantState x = x0_;
    propagate_plant(plant_.setup.plant_inertia(), plant_.on_body, held_.torque, x, t0_, t, plant_.tolerances);
    return plant_.sample(x, t, held_);
  }
  LoopSample along(bool from_end, double h) const override {
    const PlantState& x = from_end ? x1_ : x0_;
    const double t = from_end ? t1_ : t0_;
    const Eigen::Quaterniond raw = raw_attitude(x);
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector4d ld = attitude_rate(raw, omega);
    const Eigen::Vector3d wd = angular_acceleration(
        plant_.setup.plant_inertia(), omega, held_.torque,
        require_finite(plant_.on_body(t, raw.normalized(), omega), "external torque M"));
    PlantState probe = x;
    for (int i = 0; i < 4; ++i) probe[static_cast<std::size_t>(i)] += h * ld[i];
    for (int i = 0; i < 3; ++i) probe[static_cast<std::size_t>(4 + i)] += h * wd[i];
    return plant_.sample(probe, t + h, held_);
  }

 private:
  const OnboardPlant& plant_;
  Held held_;
  PlantState x0_, x1_;
  double t0_, t1_;
  LoopSample start_, end_;
};

void fly_sampled(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                 const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                 const SampleObserver* observe, const IntervalObserver* intervals,
                 const IntegrationTolerances& tolerances, const AttitudeFixes& fixes, StepSeat* seat = nullptr);

}  // namespace

void fly_onboard(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                 const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                 const SampleObserver& observe, const IntegrationTolerances& tolerances,
                 const AttitudeFixes& fixes) {
  fly_sampled(setup, program, disturbance, initial, t_end, dt, gyro, &observe, nullptr, tolerances, fixes);
}

void fly_onboard_intervals(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                           const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                           const IntervalObserver& observe, const IntegrationTolerances& tolerances,
                           const AttitudeFixes& fixes, const SampleObserver& samples, StepSeat* seat) {
  fly_sampled(setup, program, disturbance, initial, t_end, dt, gyro, samples ? &samples : nullptr, &observe,
              tolerances, fixes, seat);
}

namespace {

void fly_sampled(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                 const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                 const SampleObserver* observe, const IntervalObserver* intervals,
                 const IntegrationTolerances& tolerances, const AttitudeFixes& fixes, StepSeat* seat) {
  require_valid_run(initial, t_end, dt, "dt", tolerances, setup.plant);
  if (fixes.every > 0 && !fixes.measure) throw std::invalid_argument("attitude fixes need a measurement model, got none");

  const std::size_t count = last_step(t_end, dt);
  OnboardController controller(setup.law, setup.gains, setup.inertia, initial.lambda);
  if (fixes.every > 0 && fixes.bias_gain > 0) controller.enable_bias_estimate(fixes.bias_gain);
  const Eigen::Vector4d l0 = to_vector4(initial.lambda);
  PlantState x{l0[0], l0[1], l0[2], l0[3], initial.omega_x[0], initial.omega_x[1], initial.omega_x[2]};
  PlantRate carried;  // ẋ at the end of one interval, the next one's first stage
  Eigen::Vector3d held = Eigen::Vector3d::Zero();  // the delivered torque of the last step
  // The torque on the body: M (told to the controller) plus what it is not told of.
  const ExternalTorque plant_torque =
      setup.plant.unmodelled
          ? ExternalTorque([&](double t, const Eigen::Quaterniond& l, const Eigen::Vector3d& w) {
              return (disturbance(t, l, w) + require_finite(setup.plant.unmodelled(t, l, w), "unmodelled torque")).eval();
            })
          : disturbance;
  const OnboardPlant plant{setup, program, plant_torque, tolerances};
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = static_cast<double>(k) * dt;
    require_finite_state(x, t);
    const Eigen::Quaterniond raw = raw_attitude(x);
    const double raw_norm = raw.norm();
    const Eigen::Quaterniond lambda(raw.coeffs() / raw_norm);
    const Eigen::Vector3d omega = rate(x);
    // A body spun beyond what any controller measures is the loop's divergence, not a caller's rate
    // (at k = 0 it is the caller's: the controller refuses it).
    if (k > 0 && !(omega.norm() <= OnboardController::max_rate))
      throw LoopDivergence("omega_x", omega.norm(), t,
                           "= " + format_vector(omega) + ": |omega_x| exceeds the controller's " +
                               format_number(OnboardController::max_rate) + " rad/s");
    const ProgramSample program_now = program.at(t);
    // M is known exactly, as in the continuous loop; the rate is the gyro's.
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    Eigen::Vector3d measured = omega;
    if (gyro) {
      measured = gyro(t, omega);
      if (!measured.allFinite())
        throw std::invalid_argument("gyro rate " + format_vector(measured) + " at t = " +
                                    format_number(t) + " s is not finite");
    }
    const Eigen::Vector3d command =
        setup.torque_form == SampledTorque::mid_interval
            ? controller.update(dt, measured, program_now, program.at(t + 0.5 * dt), M)
            : controller.update(dt, measured, program_now, M);
    bool saturated = false;
    const Eigen::Vector3d torque = k == 0 ? setup.plant.actuator.limit(command, saturated)
                                          : setup.plant.actuator.limit(command, held, dt, saturated);
    held = torque;
    const LawStates& states = controller.states();
    // The body's λ on the controller's hemisphere (the same attitude), so μ is the law's variable.
    const Eigen::Quaterniond body = in_hemisphere_of(lambda, controller.lambda());
    const LoopSample sample{t, body, omega, states[0], states[1], torque,
                            setup.law.error(body, omega, program_now, states, setup.gains).x,
                            std::abs(raw_norm - 1.0), saturated};
    require_finite_sample(sample);
    if (observe) (*observe)(sample);
    const Held now{torque, states, controller.lambda(), saturated};
    if (fixes.every > 0 && k % fixes.every == 0 && k > 0)  // after the update at t_k: the next step starts from it
      controller.apply_attitude_fix(fixes.measure(t, lambda), fixes.fix_gain);
    if (k == count) break;
    const PlantState x0 = x;
    const double t1 = static_cast<double>(k + 1) * dt;
    propagate_plant(setup.plant_inertia(), plant_torque, torque, x, t, t1, tolerances, &carried, seat);
    if (intervals) {
      require_finite_state(x, t1);
      (*intervals)(OnboardInterval(plant, now, x0, t, sample, x, t1));
    }
  }
}

}  // namespace

std::vector<LoopSample> simulate_onboard(const LoopSetup& setup, const ProgramMotion& program,
                                         const ExternalTorque& disturbance,
                                         const BodyState& initial, double t_end, double dt,
                                         const IntegrationTolerances& tolerances) {
  std::vector<LoopSample> samples;
  // Reserved up to a bound: fly_onboard refuses a bad dt or t_end, and a long run grows the vector.
  if (dt > 0 && t_end > 0) samples.reserve(static_cast<std::size_t>(std::min(t_end / dt, 1e7)) + 1);
  fly_onboard(setup, program, disturbance, initial, t_end, dt, RateSensor(),
              [&samples](const LoopSample& s) { samples.push_back(s); }, tolerances);
  return samples;
}

}  // namespace etalon
