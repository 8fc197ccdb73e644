#pragma once
// Extrema and crossings of a figure f(t) of a run (|Δω_X|, |U_X|, |μ − μ_exact|, φ, …) on the
// continuous extension of a loop's interval (loop_interval.hpp), not on its samples.
//
// f and its rate at the interval's ends (FigureEnds) decide where the interval is refined: an
// interior maximum exists where the rate changes sign from + to −; it is located by Brent's method
// on f along the extension (LoopInterval::at) when the cubic Hermite interpolant of the ends could
// come within a margin of the record so far. Below `resolution` (a figure at the integrator's
// noise, e.g. |μ − μ_exact| of an ideal run) the ends are the figure. Assumes at most one interior
// extremum per interval: the integrator's accepted steps are short against the motion's time
// constants (an 8th-order step at 1e-12 tolerance spans a small fraction of ω_n⁻¹).
#include "etalon/runtime/simulation/loop_interval.hpp"

#include <functional>

namespace etalon {

// A figure of a sample.
using SampleFigure = std::function<double(const LoopSample&)>;

struct FigureEnds {
  double f0, rate0;  // f and df/dt at the start
  double f1, rate1;  // and at the end
};

// f and its rate at both ends of `interval`: the ends' samples, and the rate by one-sided
// difference quotients along the solution (LoopInterval::along, into the interval).
FigureEnds figure_ends(const LoopInterval& interval, const SampleFigure& f);
FigureEnds figure_ends(const LoopInterval& interval, const SampleFigure& f, const LoopSample& start_probe,
                       const LoopSample& end_probe, double probe_h);

// The step of the difference quotient for an interval of length h.
double probe_step(double h) noexcept;

// The largest value of f on the closed interval, `record` being the largest so far (compared, not
// returned); `at_time` (optional) receives where it is.
double interval_maximum(const LoopInterval& interval, const SampleFigure& f, const FigureEnds& ends,
                        double record, double resolution, double* at_time = nullptr);

// The t at which f crosses `level` on the interval, f(start) > level >= f(end) (TOMS 748 on the
// extension, to the time's last bits).
double interval_crossing(const LoopInterval& interval, const SampleFigure& f, double level);
// The same between two times inside the interval, f(lo) > level >= f(hi).
double interval_crossing(const LoopInterval& interval, const SampleFigure& f, double level, double lo, double hi);

}  // namespace etalon
