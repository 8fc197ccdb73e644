#pragma once
// One piece of a loop's solution on which it is smooth, between two samples the loop forms: an
// accepted step of the continuous loop (cut at every switch of an actuator limit, which is located
// as an event), or one control interval of the sampled loop (the torque held). It carries the
// solution's continuous extension, so that a figure of the run (a peak, a crossing) is a property
// of the solution, not of where the samples or the output rows happen to fall (dense_figure.hpp).
#include "etalon/runtime/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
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

// The rows at t = k·step, k = 0 … ⌊t_end/step⌋ (a relative 1e-9 slack lets 10/0.1 give 101), each
// on the extension of the interval that holds it: rows on the run's own solution, which does not
// depend on them. Feed it the run's intervals in order; `emit` gets each row (its t the grid's).
class OutputGrid {
 public:
  OutputGrid(double step, double t_end)
      : step_(step), t_end_(t_end), count_(static_cast<std::size_t>(std::floor(t_end / step * (1 + 1e-9)))) {}
  std::size_t rows() const noexcept { return count_ + 1; }
  template <class Emit>
  void operator()(const LoopInterval& piece, Emit&& emit) {
    if (next_ == 0) emit(piece.start()), next_ = 1;
    for (; next_ <= count_; ++next_) {
      const double t = std::min(static_cast<double>(next_) * step_, t_end_);
      if (t > piece.end().t) break;
      LoopSample row = t == piece.end().t ? piece.end() : piece.at(t);
      row.t = static_cast<double>(next_) * step_;
      emit(row);
    }
  }

 private:
  double step_, t_end_;
  std::size_t count_, next_ = 0;
};

// What a loop hands its caller for each interval, in time order (fly_closed_loop_intervals,
// fly_onboard_intervals).
using IntervalObserver = std::function<void(const LoopInterval&)>;

}  // namespace etalon
