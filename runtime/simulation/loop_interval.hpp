#pragma once
// One piece of a loop's solution on which it is smooth, between two samples the loop forms: an
// accepted step of the continuous loop (cut at every switch of an actuator limit, which is located
// as an event), or one control interval of the sampled loop (the torque held). It carries the
// solution's continuous extension, so that a figure of the run (a peak, a crossing) is a property
// of the solution, not of where the samples or the output rows happen to fall (dense_figure.hpp).
#include "etalon/runtime/simulation/simulation.hpp"

#include <functional>

namespace etalon {

class LoopInterval {
 public:
  virtual ~LoopInterval() = default;
  // The samples at the interval's ends, on its branch: end().saturated is the branch's, also when
  // the interval ends at a switch. In the sampled loop end() is the body at t_{k+1} under the torque
  // held from t_k, before the update at t_{k+1}.
  virtual const LoopSample& start() const = 0;
  virtual const LoopSample& end() const = 0;
  // The solution at t ∈ [start().t, end().t], to the loop's tolerance: one step of the loop's own
  // integrator from start() on the interval's branch (a shorter step than the accepted one).
  virtual LoopSample at(double t) const = 0;
  // The sample at x(t_e) + h·ẋ(t_e), time t_e + h, t_e the start (from_end false) or the end: a
  // first-order step along the solution, for a figure's rate by a difference quotient.
  virtual LoopSample along(bool from_end, double h) const = 0;
  // Whether the actuators deliver less than commanded on the open interval (its branch).
  virtual bool saturated() const = 0;
};

// What a loop hands its caller for each interval, in time order (fly_closed_loop_intervals,
// fly_onboard_intervals).
using IntervalObserver = std::function<void(const LoopInterval&)>;

}  // namespace etalon
