#pragma once
// The onboard algorithm of sec. 5 as it runs on the flight computer at its own rate: at each gyro
// sample it advances its own λ by (5.1) and the controller states (s, ω0 by (5.3)/(5.9) for the
// regular laws; none otherwise) over the interval since the previous sample, from both samples,
// then forms the torque from them and the measured rate (the law's generated kernel, e.g.
// (5.2)-(5.6) / (5.8)-(5.12)).
//
// Order. λ over [t − dt, t] by coning_increment (rate linear between the two gyro samples, Bortz
// rotation vector to third order); s, ω0 by one RK4 step along that λ, rate and the program
// interpolated the same way (slerp for λ°, linear for ω_Z°, ε_Z°). Both are second order in dt
// (the linear rate interpolation is the limiting term): at rest after a tumble the attitude
// offset the controller leaves drops 4× when dt halves (README, tests/test_runtime_onboard_flight.cpp).
//
// Sign of the error quaternion. λ and −λ are the same attitude but the regular laws drive
// N = ν/s (N* = ν*/s) to +1: from ν0 < 0 they would turn the long way round, and from λ = −λ° at
// rest N would have to pass through 0 (s → ∞, the unwinding trap). So at the first update after
// construction or reset the controller takes λ in the hemisphere of λ°: ν0 = λ°·λ ≥ 0, φ ≤ 180°,
// and keeps that sign afterwards (its λ is continuous; it never flips mid-run, which would make the
// torque jump). Consequence: the body turns the short way (by φ ≤ 180°, about the error axis
// direction of ν_v) from any start; a start at exactly 180° has both ways equally short and takes
// the sign of λ given. The continuous loop (closed_loop.hpp), the Simbody loop and the exact
// transient (transient_start) make the same choice at t = 0.
//
// Bounds. dt must satisfy dt (ρ + |ω_X| + |ω_Z°|) ≤ max_step_phase, ρ the largest |eigenvalue| of
// the law's reference form for its gains (1/ρ its fastest time constant; ρ = 0.5 for p0 = 1,
// q0 = 0.25): the step then turns the body and the program by at most 0.5 rad and advances the
// reference transient by at most 0.5 of its fastest time constant, where RK4 (stable to 2.78) and
// the coning series are accurate; it is refused above that (std::invalid_argument). The states
// must stay in their own range: s ≤ max_s (|N| ≥ 1e-8) and dt (ρ √s + |ω0|) ≤ max_state_phase
// (ρ √s bounds the rate of the (s, ω0) pair at large s, |ω0| its own damping; ω0 approaches the rate
// error, which the dt bound already limits, so the factor 2 leaves room for it);
// a step whose result leaves it is a ControllerDivergence.
//
// Errors. A caller's mistake is std::invalid_argument naming the caller's value: dt, a non-finite
// or out-of-range rate (|ω| ≤ max_rate), M, a program sample, a non-unit quaternion beyond
// unit_quaternion_tolerance (within it the quaternion is normalized), a singular law's refusal
// near φ = 180° (as Law::evaluate), inputs at which the law cannot form a finite torque even from
// the start states. Internal divergence is ControllerDivergence (controller_divergence.hpp),
// naming s, omega0 or the states. Either way the step is rejected as a whole: λ, the states and the
// previous sample stay as they were, and reset(attitude, rate) restarts the controller.
#include "runtime/flight/controller_divergence.hpp"
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/law.hpp"
#include "runtime/flight/law_gains.hpp"
#include "runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class OnboardController {
 public:
  static constexpr double max_step_phase = 0.5;
  static constexpr double max_state_phase = 1.0;  // 2 max_step_phase: states that follow the rates pass
  static constexpr double max_s = 1e8;
  static constexpr double max_rate = 1e50;  // rad/s: |ω_X|, |ω_Z°| beyond it are no body's

  // λ = lambda0 (unit within unit_quaternion_tolerance, then normalized; else
  // std::invalid_argument), states law.initial_states() (sec. 5: s(0) = 1, ω0(0) = 0); the first
  // update is the run's first sample and takes λ as the attitude at its own time. The gains must
  // be of the law's structure and make its reference form asymptotically stable
  // (require_stable_gains: matrix and quaternion gains); std::invalid_argument.
  OnboardController(const Law& law, const LawGains& gains, const InertiaTensor& inertia,
                    const Eigen::Quaterniond& lambda0);

  // One sample at time t, dt after the previous one. Advances λ and the states from t − dt to t
  // (from the previous gyro sample and omega_measured = ω_X(t); nothing to advance at the first
  // update after construction), chooses the hemisphere at the first update after construction or
  // reset, and returns U_X to apply over [t, t + dt), formed from λ(t), the states at t,
  // omega_measured, program (λ°, ω_Z°, ε_Z° at t) and M (M_X at t). dt must be within dt_bound
  // also at the first update (it is the period the torque will be held). Throws as the header
  // says; a rejected update changes nothing.
  Eigen::Vector3d update(double dt, const Eigen::Vector3d& omega_measured,
                         const ProgramSample& program, const Eigen::Vector3d& M);

  // Restart after any error, or on an attitude fix: λ = attitude (checked and normalized as in the
  // constructor) and `rate` = ω_X measured at the reset instant, taken as the previous gyro
  // sample; the states return to law.initial_states(). The next update, dt later, advances λ from
  // there and chooses the hemisphere again (the program over that one interval is held at the
  // update's sample: the controller has none at the reset instant). std::invalid_argument for a
  // non-unit attitude or a non-finite or out-of-range rate; then nothing changes.
  void reset(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& rate);

  // The largest accepted dt for these rates: max_step_phase / (ρ + |ω_X| + |ω_Z°|). update applies
  // it with the larger of the two samples' |ω_X| (and |ω_Z°|) that bound the interval.
  double dt_bound(const Eigen::Vector3d& omega_x, const Eigen::Vector3d& omega_z) const;
  // ρ: the largest |eigenvalue| of the law's reference form x' = A x for its gains.
  double reference_rate() const noexcept { return rho_; }

  const Law& law() const noexcept { return law_; }
  const LawGains& gains() const noexcept { return gains_; }
  const InertiaTensor& inertia() const noexcept { return inertia_; }
  const Eigen::Quaterniond& lambda() const noexcept { return lambda_; }
  const LawStates& states() const noexcept { return states_; }
  // The regular laws' states s and ω0 (states()[0], states()[1]).
  double s() const noexcept { return states_[0]; }
  double omega0() const noexcept { return states_[1]; }
  // The gyro sample the next update interpolates from (zero before the first sample).
  const Eigen::Vector3d& previous_rate() const noexcept { return previous_.omega; }
  // True until the first update after construction or reset has chosen the hemisphere.
  bool hemisphere_pending() const noexcept { return hemisphere_pending_; }

 private:
  struct Sample {
    bool has_rate = false;     // false only before the first sample after construction
    bool has_program = false;  // false before the first sample after construction or reset
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    // (ṡ, ω̇0) the law gave at this sample: the next step's first RK4 stage is the same evaluation
    // (the same λ, rate, program and states; M enters only the torque), so it is not repeated.
    bool has_state_rate = false;
    LawStates state_rate = LawStates::Zero();
    ProgramSample program{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                          Eigen::Vector3d::Zero()};
  };
  LawOutput evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega,
                     const ProgramSample& program, const LawStates& states,
                     const Eigen::Vector3d& M, const char* where) const;
  void require_states_in_range(const LawStates& y, double dt, const char* where) const;

  Law law_;
  LawGains gains_;
  InertiaTensor inertia_;
  double rho_;
  Eigen::Quaterniond lambda_;
  LawStates states_;
  Sample previous_;
  bool hemisphere_pending_ = true;
};

}  // namespace etalon
