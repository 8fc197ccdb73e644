#pragma once
// A simulated closed loop (simulate_closed_loop, simulate_onboard) that left the finite numbers:
// the loop's own failure, distinct from a caller's mistake (std::invalid_argument naming the
// caller's value) and the controller's (ControllerDivergence, which the sampled loop passes
// through). Raised, instead of returning a sample that is not finite, when
//  - the integrated state (λ, ω_X, s, ω0) or an output sample (λ, ω_X, s, ω0, U_X, μ) has a part
//    whose sum of squares is not a finite double: a NaN or ±∞ entry, or one beyond ~1.3e154 (the
//    cheap test, once per right-hand-side evaluation and per sample);
//  - the law cannot form a finite output at the loop's own state (Law::evaluate's runtime_error);
//  - in the sampled loop, the body's rate exceeds what the controller accepts
//    (OnboardController::max_rate).
// The message names the state, its value and the time; state(), value() and time() carry them
// (e.g. for a command-line status "diverged"). Nothing of the run is returned.
#include "etalon/runtime/flight/require.hpp"

#include <stdexcept>
#include <string>

namespace etalon {

class LoopDivergence : public std::runtime_error {
 public:
  LoopDivergence(std::string state, double value, double time, const std::string& detail)
      : std::runtime_error("closed loop diverged at t = " + format_number(time) + " s: " + state + " " +
                           detail),
        state_(std::move(state)),
        value_(value),
        time_(time) {}

  // "lambda", "omega_x", "s", "omega0", "torque", "mu": the part that left the finite numbers, the
  // value of its offending entry (NaN, ±∞ or the huge finite one) and the time, s.
  const std::string& state() const noexcept { return state_; }
  double value() const noexcept { return value_; }
  double time() const noexcept { return time_; }

 private:
  std::string state_;
  double value_;
  double time_;
};

}  // namespace etalon
