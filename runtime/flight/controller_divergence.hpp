#pragma once
// The onboard controller's own failure, distinct from a caller's mistake (std::invalid_argument
// naming the caller's value): a state the controller integrates itself (s, ω0, its λ) left the
// range in which its discrete integration is valid. The message names the state variable, its
// value and the remedy; state() and value() carry them for flight software that reacts to it.
// The rejected step changed nothing, and OnboardController::reset(attitude, rate) starts the
// controller afresh.
#include <stdexcept>
#include <string>

namespace etalon {

class ControllerDivergence : public std::runtime_error {
 public:
  ControllerDivergence(std::string state, double value, const std::string& detail)
      : std::runtime_error("onboard controller diverged: " + state + " " + detail +
                           "; the step was rejected and changed nothing: reset(attitude, rate) "
                           "the controller from an attitude fix and the measured rate"),
        state_(std::move(state)),
        value_(value) {}

  // The state variable ("s", "omega0", "lambda") and the value it would have taken.
  const std::string& state() const noexcept { return state_; }
  double value() const noexcept { return value_; }

 private:
  std::string state_;
  double value_;
};

}  // namespace etalon
