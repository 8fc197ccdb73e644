#include "etalon/runtime/simulation/onboard_loop.hpp"

#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"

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

}  // namespace

void fly_onboard(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                 const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                 const SampleObserver& observe, const IntegrationTolerances& tolerances,
                 const AttitudeFixes& fixes) {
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
    observe(sample);
    if (fixes.every > 0 && k % fixes.every == 0 && k > 0)  // after the update at t_k: the next step starts from it
      controller.apply_attitude_fix(fixes.measure(t, lambda), fixes.fix_gain);
    if (k == count) break;
    propagate_plant(setup.plant_inertia(), plant_torque, torque, x, t, static_cast<double>(k + 1) * dt, tolerances,
                    &carried);
  }
}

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
