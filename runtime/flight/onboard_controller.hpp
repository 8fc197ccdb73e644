#pragma once
// The onboard algorithm of sec. 5 as it runs on the flight computer at its own rate dt: at each
// step it forms the torque from its own λ, s, ω0 and the measured rate (5.2)-(5.6) / (5.8)-(5.12),
// then advances λ by (5.1)/(5.7) and s, ω0 by (5.3)/(5.9) to the next step.
#include "runtime/flight/algorithm.hpp"
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/program_motion.hpp"
#include "runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class OnboardController {
 public:
  // λ(0) = lambda0 (unit, else std::invalid_argument), s(0) = 1, ω0(0) = 0 (sec. 5).
  OnboardController(Algorithm algorithm, const ScalarGains& gains, const InertiaTensor& inertia,
                    const Eigen::Quaterniond& lambda0);

  // One step from t to t + dt. Returns U_X to apply over [t, t + dt), formed at t from the state and
  // omega_measured (ω_X(t)), program_t (λ°, ω_Z°, ε_Z° at t) and M (M_X at t). Then advances:
  // λ ← λ∘exp(ω_X dt/2), exact for the measured rate held over the step; (s, ω0) by one RK4 step
  // of (5.3)/(5.9) along that λ with ω_X held and the program interpolated between program_t and
  // program_t_plus_dt (slerp for λ°, linear for ω_Z°, ε_Z°). The held rate makes the controller
  // first-order accurate in dt against the continuous law.
  // Throws std::invalid_argument for dt ≤ 0 or non-finite, any input the law rejects, or program
  // samples in opposite hemispheres (λ°(t)·λ°(t + dt) ≤ 0: a sign flip, not a motion).
  // A rejected step leaves the state unchanged.
  Eigen::Vector3d update(double dt, const Eigen::Vector3d& omega_measured,
                         const ProgramSample& program_t, const ProgramSample& program_t_plus_dt,
                         const Eigen::Vector3d& M);

  Algorithm algorithm() const noexcept { return algorithm_; }
  const ScalarGains& gains() const noexcept { return gains_; }
  const InertiaTensor& inertia() const noexcept { return inertia_; }
  const Eigen::Quaterniond& lambda() const noexcept { return lambda_; }
  double s() const noexcept { return s_; }
  double omega0() const noexcept { return omega0_; }

 private:
  Algorithm algorithm_;
  ScalarGains gains_;
  InertiaTensor inertia_;
  Eigen::Quaterniond lambda_;
  double s_ = 1.0;
  double omega0_ = 0.0;
};

}  // namespace etalon
