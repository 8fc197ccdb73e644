#pragma once
// Two engines' runs of one case set side by side (crosscheck.hpp): the trajectories themselves, not
// only each one's distance from the exact transient, so that a convention one engine gets wrong
// and the exact transient happens to forgive would still show.
#include "verify/crosscheck.hpp"

#include <cstddef>
#include <string>

namespace etalon {

// The agreement asked of two engines on μ, λ and ω_X (rad/s) at the rows, whatever looser tolerance
// a scenario states for its sampled controller: the built-in cases' exactness tolerance. Measured
// (docs/crosscheck.md): at most 1.1e-8 on the built-in cases and 3.3e-8 on the examples.
inline constexpr double kEngineAgreementTolerance = 1e-7;

struct EngineAgreement {
  std::string first, second;  // the engines, e.g. "simbody", "mujoco"
  // At the output rows, which both engines step to (neither interpolates):
  std::size_t rows = 0;
  double max_mu_difference = 0, max_mu_difference_time = 0;  // max |μ_first − μ_second|
  double max_lambda_difference = 0;  // max |λ_first − λ_second| (quaternions, sign continuous from one start)
  double max_rate_difference = 0;    // max |ω_X,first − ω_X,second|, rad/s
  // Over every step of both runs: |μ_first − μ_second| ≤ max_mu_error_first + max_mu_error_second
  // at any time (both are distances from the one exact transient), a bound between the rows.
  double mu_difference_bound = 0;
  double tolerance = 0;  // min(the scenario's mu_tolerance, kEngineAgreementTolerance)
  bool passed() const {
    return max_mu_difference <= tolerance && max_lambda_difference <= tolerance && max_rate_difference <= tolerance;
  }
};

// std::invalid_argument when the two are not runs of one case (law, regime, tolerance) or their rows
// are not at the same times.
EngineAgreement compare_engines(const CrosscheckResult& first, const CrosscheckResult& second);

}  // namespace etalon
