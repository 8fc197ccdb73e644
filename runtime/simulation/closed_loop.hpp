#pragma once
// Continuous closed loop for tests and examples: λ, ω_X of the body (rigid_body.hpp) and the
// controller states s, ω0 integrated together with Boost.Odeint, the torque from Law::evaluate at
// every right-hand-side evaluation. With exact compensation of M_X the simulated μ must follow the
// exact transient (exact_transient.hpp) up to the integration error.
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/lockstep.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <vector>

namespace etalon {

// Samples at t = k·output_interval for k = 0 … ⌊t_end/output_interval⌋ (a relative 1e-9 slack lets
// 10/0.1 give 101 samples). states law.initial_states() (s(0) = 1, ω0(0) = 0). Controlled runge_kutta_fehlberg78.
// λ(0) is taken in λ°(0)'s hemisphere (ν0(0) ≥ 0, the same attitude; in_hemisphere_of), the sign
// choice of the onboard controller, so the samples' λ carry that sign and the body turns the short way.
// Throws std::invalid_argument for a non-unit λ(0), non-finite ω_X(0), non-positive t_end,
// output_interval or tolerances, and gains that leave the law's reference form unstable
// (require_stable_gains); Law::evaluate's std::invalid_argument (a singular law near φ = 180°)
// passes through. A run that leaves the finite numbers (state, sample, or a law output it cannot
// form) throws LoopDivergence (loop_divergence.hpp) naming the state and the time.
std::vector<LoopSample> simulate_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                                             const ExternalTorque& disturbance,
                                             const BodyState& initial, double t_end,
                                             double output_interval,
                                             const IntegrationTolerances& tolerances = {});

// Samples at t = k·output_interval on the run's own solution: the integrator's steps do not depend on
// output_interval, and each output time is evaluated on the continuous extension of the step that
// holds it (loop_interval.hpp), so two output intervals give the same trajectory at common times.
// A norm or box torque limit (PlantTruth::actuator) makes the loop a hybrid system: each switch of
// the limit, on and off, is located as an event of the integration (a root of its switching
// function on the step's extension) and the integration restarted on the new branch, so the
// trajectory is the true solution to the tolerance, not one smoothed across the switches.
//
// The same loop over [0, t_end] with no output stops: `observe` is handed the sample at t = 0 and at
// every step the error-controlled integrator accepts (the last one at t_end), so a caller reduces a
// run to its figures (peaks, settling, |μ − μ_exact| at each step) for the cost of the integration
// alone. The same checks and errors as simulate_closed_loop.
void fly_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                     const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                     const SampleObserver& observe, const IntegrationTolerances& tolerances = {});

// The same run handed as its intervals (loop_interval.hpp): each accepted step, cut at every switch
// of an actuator limit, with its continuous extension, so a caller takes a figure (a peak, a
// crossing, the saturated time) from the solution itself (dense_figure.hpp).
// With a seat (lockstep.hpp) the run's steps are taken by its group, to the same bits.
void fly_closed_loop_intervals(const LoopSetup& setup, const ProgramMotion& program,
                               const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                               const IntervalObserver& observe, const IntegrationTolerances& tolerances = {},
                               StepSeat* seat = nullptr);

}  // namespace etalon
