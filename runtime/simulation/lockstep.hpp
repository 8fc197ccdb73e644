#pragma once
// The loops of several runs stepped in lockstep: the batch lanes of a campaign. Each run keeps its
// own integration (its step sizes, switches, controller, sensors, figures and errors); only the
// arithmetic of the steps its integrator tries is shared: the continuous loop's error-controlled
// Runge–Kutta–Fehlberg 7(8) steps (closed_loop.cpp), the sampled loop's Dormand–Prince 5(4) plant
// steps over its control intervals (plant_step.cpp). A group of runs, each at its own (x, t, dt),
// takes one step of every run at once: the stages of all of them together, the loop's right-hand
// side (and the continuous loop's law kernel, kernel_lanes.hpp) over SIMD lanes (loop_lanes.hpp),
// so a run's step is the same to the bit as the one its own stepper takes (the same operations on
// the same numbers, in the same order), and a run's figures do not depend on which runs it shares
// a group with.
//
// A step a group cannot take to the bit (a stage at which a check of the loop or the law would not
// surely pass: a state leaving the finite numbers, a law refusing its inputs, a non-finite output)
// is left to its run, which takes it alone and meets the error itself.
#include <cstddef>

namespace etalon {

// One run's step, waiting for its group (lockstep_step.hpp: the continuous loop's try_step or the
// sampled plant's step over a control interval).
struct LockstepStep;

// A run's seat in a group: the loop hands each step it tries to await(), which returns once the
// group has taken it or left it to the run. Flown without a seat, a run takes its own steps.
class StepSeat {
 public:
  virtual ~StepSeat() = default;
  virtual void await(LockstepStep& step) = 0;
};

// Whether the group took the step (after await() returns): false when it was left to the run.
bool taken_by_group(const LockstepStep& step) noexcept;

// Takes the n pending steps of a group at once (n ≥ 0; any order): each is taken exactly as its
// run's own stepper takes it, or left to the run.
void take_lockstep_steps(LockstepStep* const* steps, std::size_t n);

}  // namespace etalon
