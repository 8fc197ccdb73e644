#pragma once
// The onboard algorithm of sec. 5 as it runs on the flight computer at its own rate dt: at each
// step it forms the torque from its own λ, controller states and the measured rate (the law's
// generated kernel, e.g. (5.2)-(5.6) / (5.8)-(5.12)), then advances λ by (5.1) and the states
// (s, ω0 by (5.3)/(5.9) for the regular laws; none otherwise) to the next step.
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/law.hpp"
#include "runtime/flight/law_gains.hpp"
#include "runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class OnboardController {
 public:
  // λ(0) = lambda0 (unit, else std::invalid_argument), states law.initial_states() (sec. 5:
  // s(0) = 1, ω0(0) = 0). The gains must be of the law's structure and, matrix gains, make its
  // reference form asymptotically stable (require_stable_matrix_gains); std::invalid_argument.
  OnboardController(const Law& law, const LawGains& gains, const InertiaTensor& inertia,
                    const Eigen::Quaterniond& lambda0);

  // One step from t to t + dt. Returns U_X to apply over [t, t + dt), formed at t from the state and
  // omega_measured (ω_X(t)), program_t (λ°, ω_Z°, ε_Z° at t) and M (M_X at t). Then advances:
  // λ ← λ∘exp(ω_X dt/2), exact for the measured rate held over the step; the states by one RK4 step
  // along that λ with ω_X held and the program interpolated between program_t and
  // program_t_plus_dt (slerp for λ°, linear for ω_Z°, ε_Z°). The held rate makes the controller
  // first-order accurate in dt against the continuous law.
  // Throws std::invalid_argument for dt ≤ 0 or non-finite, any input the law rejects, or program
  // samples in opposite hemispheres (λ°(t)·λ°(t + dt) ≤ 0: a sign flip, not a motion); throws
  // std::runtime_error naming the state when the step would leave s ≤ 0 or a non-finite state.
  // Either way the step is rejected as a whole: λ and the states stay as they were.
  Eigen::Vector3d update(double dt, const Eigen::Vector3d& omega_measured,
                         const ProgramSample& program_t, const ProgramSample& program_t_plus_dt,
                         const Eigen::Vector3d& M);

  const Law& law() const noexcept { return law_; }
  const LawGains& gains() const noexcept { return gains_; }
  const InertiaTensor& inertia() const noexcept { return inertia_; }
  const Eigen::Quaterniond& lambda() const noexcept { return lambda_; }
  const LawStates& states() const noexcept { return states_; }
  // The regular laws' states s and ω0 (states()[0], states()[1]).
  double s() const noexcept { return states_[0]; }
  double omega0() const noexcept { return states_[1]; }

 private:
  Law law_;
  LawGains gains_;
  InertiaTensor inertia_;
  Eigen::Quaterniond lambda_;
  LawStates states_;
};

}  // namespace etalon
