#pragma once
// The controller rate a sampled law needs: the lowest rate (whole Hz) at which the OnboardController
// loop of a run keeps max |μ − μ_exact| under a tolerance, measured by simulation (the run flown by
// fly() at each rate, its gyro and plant, max |μ − μ_exact| of the dense solution as `simulate`
// reports it), by bisection on the rate. The deviation falls with the rate (second order in dt at rest); the
// bisection assumes it falls monotonically between the bounds, and the result is checked at the
// rate found and one below it.
#include "etalon/runtime/scenario/run_spec.hpp"

namespace etalon {

struct RateSearch {
  double tolerance = 1e-3;  // on max |μ − μ_exact| over the run
  double min_hz = 1;
  double max_hz = 1e4;
};

struct RateFound {
  double rate_hz = 0;           // the lowest whole rate within the tolerance
  double deviation = 0;         // max |μ − μ_exact| there
  double deviation_below = 0;   // at rate_hz − 1 (INFINITY: refused or diverged there, or none)
  int runs = 0;                 // simulations flown
};

// std::invalid_argument naming the value for a non-positive tolerance or bounds out of order, and
// when even max_hz does not meet the tolerance (its deviation named). A rate at which the
// controller refuses the start (its dt bound) or the loop diverges counts as not meeting it.
// `run` is flown at each rate tried in place of its own (its rate_hz and output_interval unused).
RateFound required_controller_rate(const RunSpec& run, const RateSearch& search);

}  // namespace etalon
