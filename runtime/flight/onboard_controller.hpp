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
//
// Attitude measurements (optional; unused, update() is exactly the gyro-only propagation above).
// The controller knows λ by integrating the gyro, so a constant gyro bias b walks the body off the
// program at about |b| (tests/test_runtime_onboard_plant.cpp). Three additions fold measurements in
// without restarting s, ω0 (reset() does restart them):
//  - apply_attitude_fix: a measured attitude at the current sample, λ ← λ∘exp(k δθ/2);
//  - update(..., attitude_estimate): the caller's own estimator gives λ at each sample;
//  - enable_bias_estimate: a gyro-bias estimate b̂ from the fixes, subtracted from every measured
//    rate before it is used (propagation, states and torque), the integral term of the explicit
//    complementary filter of Mahony, Hamel & Pflimlin (IEEE TAC 53(5), 2008), sampled at the fixes.
// Effect on N = ν/s (N* = ν*/s): λ changes and s, ω0 do not, so ν (ν*) and with it N jump at the
// fix by the correction, |Δν| ≤ |k δθ|/2 (|Δμ| ≤ |k δθ|/(2s), μ = N − 1). That is acceptable and
// bounded: the reference form (μ'' + p0 μ' + q0 μ = 0 or its matrix/quaternion form) is linear and
// time-invariant, so after the fix it restarts its transient from the new ν with the old s, ω0 (μ,
// μ' formed from them) as from any initial condition, within the same stable envelope; and it stays
// in the law's domain since s > 0 is untouched (ṡ = −ω0 s/2 keeps it positive, N stays finite;
// the sign of λ is kept, see below). The jump is the attitude error the fix reveals, which the law
// then removes; with fixes at 1 Hz and a bias estimated it is a few arcseconds. Each of the three leaves the hemisphere of λ unchanged: a measured or
// estimated attitude is taken as q or −q, whichever is in the hemisphere of the controller's λ, so
// the sign of ν never flips mid-run.
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class OnboardController {
 public:
  static constexpr double max_step_phase = 0.5;
  static constexpr double max_state_phase = 1.0;  // 2 max_step_phase: states that follow the rates pass
  static constexpr double max_s = 1e8;
  static constexpr double max_rate = 1e50;  // rad/s: |ω_X|, |ω_Z°| beyond it are no body's
  static constexpr double default_bias_limit = 0.1;  // rad/s: |b̂| beyond it is no gyro's bias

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
  // The bias estimate (if enabled) is kept: it is the gyro's, not the controller's; `rate` is
  // corrected by it like every measured rate, and the fix-to-fix clock of the bias estimate stops
  // (the next fix corrects λ only and starts it again).
  void reset(const Eigen::Quaterniond& attitude, const Eigen::Vector3d& rate);

  // An attitude measurement at the current sample (after the update at t, before the next one),
  // folded into λ without restarting s, ω0: with δ = λ̄∘q (q the measurement, normalized as in the
  // constructor, taken in λ's hemisphere so δ0 ≥ 0) and δθ = 2 atan2(|δ_v|, δ0) δ_v/|δ_v| the
  // rotation vector from λ to q in body axes (λ∘exp(δθ/2) = q),
  //   λ ← λ∘exp(k δθ/2),   k = gain ∈ (0, 1]   (k = 1: λ = q exactly, the measurement taken).
  // With the bias estimate enabled and a previous fix Δt_fix > 0 ago (the sum of the dt of the
  // updates since; no previous fix since enable/reset, or Δt_fix = 0: no bias step)
  //   b̂ ← b̂ − k_b δθ/Δt_fix
  // (δθ the innovation before the gain is applied), and the previous gyro sample is re-corrected
  // with the new b̂. The states s, ω0 are kept (N jumps with ν, see above); the law's first RK4
  // stage cached from the last update is dropped (it was at the old λ). Reported like update's
  // errors, std::invalid_argument naming the value, and then nothing changes: a non-unit or
  // non-finite measurement ("attitude fix"), a gain outside (0, 1] ("attitude fix gain"), a fix
  // whose bias step would leave b̂ non-finite or beyond the limit given to enable_bias_estimate
  // ("bias estimate": an outlier, or a Δt_fix too short for its δθ).
  void apply_attitude_fix(const Eigen::Quaterniond& measured_attitude, double gain);

  // External-estimate mode, one sample: as update(dt, omega_measured, program, M), but λ(t) is the
  // caller's estimate (normalized as in the constructor; taken in the hemisphere of the λ the
  // controller propagated to t, or at the run's first sample in that of λ°, so the sign never
  // flips) instead of the gyro propagation. s, ω0 are kept and advanced as in update, by RK4 along
  // the gyro-propagated path from λ(t − dt) (the previous estimate) over the interval; the torque
  // and the next step's first stage are formed from the estimate. A caller calling this at every
  // sample gets the torque of its estimator's attitude; calls of both forms may be mixed.
  // std::invalid_argument ("attitude estimate") for a non-unit or non-finite estimate, and what
  // update throws; a rejected update changes nothing.
  Eigen::Vector3d update(double dt, const Eigen::Vector3d& omega_measured,
                         const ProgramSample& program, const Eigen::Vector3d& M,
                         const Eigen::Quaterniond& attitude_estimate);

  // Held-interval torque (opt-in; update above is unchanged): as update(dt, omega_measured,
  // program, M) — the same checks, propagation of λ, s, ω0 and errors — but the torque returned is
  // formed at the predicted middle of the interval [t, t + dt) it is held over, from
  // program_mid = (λ°, ω_Z°, ε_Z°) at t + dt/2 (the program is known ahead):
  //   λ_mid = λ(t)∘rotation_increment(ω_X, dt/2),   ω_mid = ω_X + (dt/2) ε_X,
  //   (s, ω0)_mid = (s, ω0)(t) + (dt/2)(ṡ, ω̇0),     U_X = law(λ_mid, ω_mid, program_mid, (s, ω0)_mid, M),
  // ε_X, ṡ, ω̇0 the law's own at t ((2.9): J ω̇ + ω × Jω = U + M gives ω̇ = ε_X under its torque).
  // Why. A torque held over the interval from the sample t (update) differs from the continuous
  // law's U(τ) by (τ − t) U̇ + O(dt²), whose mean over the interval, (dt/2) U̇, is a first-order
  // offset wherever U̇ ≠ 0 in the steady state (a moving program: coning); the predicted mid-interval
  // state is the continuous one's to O(dt²), so the held torque is the interval's mean of U(τ) to
  // O(dt²) (midpoint rule) and the offset is second order (examples/coning-sampled.json,
  // tests/coning_order_check.sh). M is the one at t (a disturbance that varies over the interval
  // keeps its own first-order term). The controller's own λ, s, ω0 and the next step's first RK4
  // stage are update's: only the returned torque differs. std::invalid_argument naming
  // "program_mid" for a non-unit or non-finite program_mid, or one not in the hemisphere of the
  // program at t (dot product ≤ 0); ControllerDivergence if the predicted states leave their range.
  // A rejected update changes nothing.
  Eigen::Vector3d update(double dt, const Eigen::Vector3d& omega_measured,
                         const ProgramSample& program, const ProgramSample& program_mid,
                         const Eigen::Vector3d& M);

  // The gyro-bias estimate b̂ (rad/s, body axes; zero until enabled and then until the second fix):
  // from the next update on every measured rate is used as ω_X = ω_measured − b̂. The filter is the
  // bias (integral) term ḃ = −k_I ω_mes of Mahony, Hamel & Pflimlin's explicit complementary filter
  // with ω_mes ≈ δθ (vex(P_a(R̂ᵀR)) = sin|δθ| δθ/|δθ|, δθ for a small error) sampled once per fix:
  // b̂ ← b̂ − k_b δθ/Δt_fix, k_b = gain dimensionless (Mahony's k_I = k_b/Δt_fix², its k_P ≈ k/Δt_fix
  // being the fix gain's jump). With a constant bias and fixes every T, the error e = δθ before a fix
  // and u = (b − b̂)T obey e' = (1 − k)e − u, u' = u + k_b e: poles z² − (2 − k)z + 1 − k + k_b = 0,
  // stable for 0 < k_b < k ≤ 1; k = 1, k_b = 0.25 gives the double pole 1/2 (the error halves per
  // fix), the choice of tests/test_runtime_onboard_fixes.cpp. The estimate is independent of the
  // torque (the controller's error follows b − b̂ alone). |b̂| ≤ limit always (a fix that would pass
  // it is refused, see apply_attitude_fix). gain ∈ (0, 1], limit ∈ (0, max_rate] finite, and
  // limit ≥ |b̂| (the estimate so far is kept across calls; it starts from zero), else
  // std::invalid_argument and nothing changes.
  void enable_bias_estimate(double gain, double limit = default_bias_limit);
  bool bias_estimate_enabled() const noexcept { return bias_enabled_; }
  const Eigen::Vector3d& bias() const noexcept { return bias_; }
  double bias_gain() const noexcept { return bias_gain_; }
  double bias_limit() const noexcept { return bias_limit_; }
  // Δt_fix so far: the sum of the dt of the updates since the last fix (0 before any).
  double time_since_fix() const noexcept { return since_fix_; }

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
  // The gyro sample the next update interpolates from (zero before the first sample), corrected
  // by the bias estimate when it is enabled.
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
  Eigen::Vector3d step(double dt, const Eigen::Vector3d& omega_measured,
                       const ProgramSample& program, const Eigen::Vector3d& M,
                       const Eigen::Quaterniond* estimate, const ProgramSample* program_mid = nullptr);

  Law law_;
  LawGains gains_;
  InertiaTensor inertia_;
  double rho_;
  Eigen::Quaterniond lambda_;
  LawStates states_;
  Sample previous_;
  bool hemisphere_pending_ = true;
  // Bias estimate and the fix-to-fix clock.
  bool bias_enabled_ = false;
  double bias_gain_ = 0;
  double bias_limit_ = 0;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  bool fix_clock_running_ = false;
  double since_fix_ = 0;
};

}  // namespace etalon
