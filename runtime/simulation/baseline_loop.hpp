#pragma once
// The classical baselines (runtime/flight/baseline_law.hpp) flown on the plant the paper's laws fly
// on, so the two are compared on the same body, start, program and torque M_X:
//   continuous (dt = 0): λ, ω_X integrated as a hybrid system by the same Runge–Kutta–Fehlberg 7(8)
//     as closed_loop.hpp (hybrid_integration.hpp): the torque on the law's sign branch
//     (BaselineLaw::torque_on_branch), each switch of the sign — ν0 = 0 for quaternion_pd and the
//     MRP laws' shadow set, h ν0 = −δ for the hysteretic law (BaselineLaw::sign_margin) — and of an
//     actuator limit located as an event and the integration restarted on the new branch;
//   sampled (dt > 0): the law at t_k = k dt from the measured rate (a RateSensor) and the measured
//     attitude (truth, or an attitude sensor's measurement every step), the torque held over the
//     interval through the actuators, the plant advanced by plant_step.hpp.
// Unlike the paper's laws (simulate_closed_loop, which puts λ(0) on λ°(0)'s hemisphere), λ(0) keeps
// the caller's sign: the hysteretic law's h starts at +1 against it, which is what makes it unwind
// from ν0 ∈ [−δ, 0). LoopSample::mu is the error quaternion ν* = λ̄°∘λ (scalar first) on the body's
// integrated sign, LoopSample::sign the sign the law used, s = ω0 = 0.
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <functional>

namespace etalon {

struct BaselineSetup {
  BaselineSpec spec;
  InertiaTensor inertia;  // the law's J (and the plant's unless plant.inertia is set)
  PlantTruth plant{};
  const InertiaTensor& plant_inertia() const noexcept { return plant.inertia ? *plant.inertia : inertia; }
};

// The attitude a sampled baseline is given at t for the body's true λ (truth when empty).
using AttitudeMeasurement = std::function<Eigen::Quaterniond(double t, const Eigen::Quaterniond& truth)>;

// Flies the baseline over [0, t_end]: `observe` gets the sample at t = 0 and every accepted step
// (continuous) or every control step (sampled). The checks and errors of the loops
// (simulation.hpp: require_valid_run; LoopDivergence for a run that leaves the finite numbers;
// a rate limit needs dt > 0), std::invalid_argument for a refused spec (BaselineLaw) or a
// non-finite measured rate.
void fly_baseline(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                  const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                  const AttitudeMeasurement& attitude, const SampleObserver& observe,
                  const IntegrationTolerances& tolerances = {});

// The same run handed as its intervals (loop_interval.hpp) with their continuous extension: each
// accepted step cut at every located switch (continuous), each control interval under the held
// torque (sampled); `samples` (optional) gets fly_baseline's samples as well.
void fly_baseline_intervals(const BaselineSetup& setup, const ProgramMotion& program, const ExternalTorque& disturbance,
                            const BodyState& initial, double t_end, double dt, const RateSensor& gyro,
                            const AttitudeMeasurement& attitude, const IntervalObserver& observe,
                            const IntegrationTolerances& tolerances = {}, const SampleObserver& samples = {});

}  // namespace etalon
