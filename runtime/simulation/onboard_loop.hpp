#pragma once
// Sampled closed loop: an OnboardController at step dt measuring ω_X(t_k) (exactly, or through a
// gyro model) and holding its torque over [t_k, t_k + dt), the body integrated between steps by
// propagate_plant (plant_step.hpp: one embedded 5(4) step per interval when it meets the tolerances).
// Compared with simulate_closed_loop it isolates the cost of running the law at a finite rate.
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/lockstep.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <vector>

namespace etalon {

// One sample per control step t_k = k·dt, k = 0 … ⌊t_end/dt⌋ (relative 1e-9 slack): the controller
// is updated with ω_X(t_k), λ°(t_k) and M_X(t_k) and its torque held over [t_k, t_k + dt). λ, ω_X are
// the body's (λ given on the controller's hemisphere, the same attitude), s, ω0 the controller's at
// t_k after the update (with setup.torque_form = mid_interval the controller also gets λ°, ω_Z°, ε_Z°
// at t_k + dt/2 and returns the held-interval torque, onboard_controller.hpp), torque the one held from t_k, μ the law's error variable (Law::error) at the
// body's λ and the controller's states. The controller starts with the body's true λ(0) and chooses
// the hemisphere of λ°(0) (onboard_controller.hpp).
// Throws std::invalid_argument for a non-unit λ(0), non-finite ω_X(0), non-positive t_end, dt or
// tolerances, and whatever OnboardController::update throws (dt above its bound: invalid_argument;
// ControllerDivergence). A body state or sample that leaves the finite numbers, or a body rate
// beyond OnboardController::max_rate, throws LoopDivergence (loop_divergence.hpp).
std::vector<LoopSample> simulate_onboard(const LoopSetup& setup, const ProgramMotion& program,
                                         const ExternalTorque& disturbance,
                                         const BodyState& initial, double t_end, double dt,
                                         const IntegrationTolerances& tolerances = {});

// The sampled loop, each control step's LoopSample handed to `observe` (nothing stored), the
// controller given gyro(t_k, ω_X(t_k)) instead of the true rate (pass an empty RateSensor for the
// exact rate). The samples, checks and errors are simulate_onboard's, whose samples are these with
// the exact rate; the sample's omega_x stays the body's true rate. A non-finite gyro output is
// std::invalid_argument naming "gyro rate" and t (the caller's model); one beyond max_rate is the
// controller's refusal of omega_x. What `observe` throws ends the run and propagates.
// `fixes` (optional): attitude measurements folded into the controller (simulation.hpp); a
// measurement it refuses (an outlier) is the caller's model's fault, std::invalid_argument.
void fly_onboard(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                 const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                 const SampleObserver& observe, const IntegrationTolerances& tolerances = {},
                 const AttitudeFixes& fixes = {});

// The same run handed as its control intervals (loop_interval.hpp): [t_k, t_k+1] under the torque
// and controller states held from the update at t_k, with the body's continuous extension under
// that torque, so a caller takes figures from the body's solution between the control steps.
// `samples` (optional) is handed fly_onboard's samples as well, each before its interval. With a
// seat (lockstep.hpp) the plant's steps over the control intervals are taken by the run's group,
// to the same bits.
void fly_onboard_intervals(const LoopSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                           const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                           const IntervalObserver& observe, const IntegrationTolerances& tolerances = {},
                           const AttitudeFixes& fixes = {}, const SampleObserver& samples = {},
                           StepSeat* seat = nullptr);

}  // namespace etalon
