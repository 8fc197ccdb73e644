#pragma once
// Peak rate error, angular acceleration and torque along the exact transient of the scalar-gain
// algorithms, without simulating. The closed loop makes μ(t) the exact solution (3.1)-(3.7); every
// other quantity follows from μ, μ̇ and the program at t:
//   N = 1 + μ, s = 1/|N|, ν = s N (unit), Ṅ = μ̇;
//   δ (5.1)-(5.6):  λ = ν∘λ°,  δΩ_ξ = 2 Ṅ∘N⁻¹ = ω0 + δω_ξ,  δω_X = λ̄∘δω_ξ∘λ,  ω_X = δω_X + ω_Z°;
//   Δ (5.7)-(5.12): λ = λ°∘ν*, ΔΩ_X = 2 N*⁻¹∘Ṅ* = ω0 + Δω_X,  ω_X = Δω_X + ν̄*∘ω_Z°∘ν*;
// and ε_X, U_X are the generated law (Law::evaluate) at that state — the law's math is not retyped.
//
// Sampling and refinement (transient_peaks): the horizon is T_h = decay_exponent / σ, σ the slowest
// decay rate of the transient (ζω_n if ζ < 1, ω_n if ζ = 1, ω_n(ζ − √(ζ²−1)) if ζ > 1), after which
// the transient has decayed by e^{-24} ≈ 4e-11 (times the polynomial factor 1 + σt ≈ 25 for ζ = 1);
// what the peaks see beyond T_h is the program's own tracking, which is not searched further. The
// grid step is h = 1 / (points_per_radian · max(ω_fast, W, 1/max_step)), ω_fast the fastest rate of
// the transient (ω_n, or ω_n(ζ + √(ζ²−1)) if ζ > 1), W the largest body rate |ω_X| seen on a first
// pass (the attitude turns by at most 1/points_per_radian rad per step). Every discrete local maximum
// within candidate_fraction of the largest sample is then refined by Brent's method
// (boost::math::tools::brent_find_minima) on its two neighbouring intervals. A smooth maximum
// between samples is at most ≈ (1/points_per_radian)²/8 ≈ 5e-4 relative above its best sample, far
// inside candidate_fraction, so no maximum is dropped; the refined value is exact to rounding
// (~1e-13 relative). Features narrower than the step (not produced by these smooth laws) would be
// missed.
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <memory>

namespace etalon {

// What the peaks depend on besides the gains: algorithm, inertia, program motion, the start
// (λ(0), ω_X(0); the controller starts at s = 1, ω0 = 0) and the external torque M_X the law
// compensates (empty: none).
struct DesignScenario {
  Law law;   // a regular law (error variable N or N*) with scalar gains
  InertiaTensor inertia;
  std::shared_ptr<const ProgramMotion> program;
  BodyState initial;
  ExternalTorque disturbance;
};

// The state of body and controller on the exact transient at time t.
struct TransientState {
  double t;
  ProgramSample program;       // λ°(t), ω_Z°(t), ε_Z°(t)
  Eigen::Quaterniond lambda;   // λ, unit
  Eigen::Vector3d omega_x;     // ω_X
  Eigen::Vector3d rate_error;  // δω_X (δ) or Δω_X (Δ), body axes
  double s;                    // controller state s = 1/|N|
  double omega0;               // controller state ω0 = scalar part of 2Ṅ∘N⁻¹ (2N*⁻¹∘Ṅ*)
};

// The state from μ(t), μ̇(t) and the program sample at t (formulas above). Throws
// std::invalid_argument for non-finite input or a non-unit λ°, std::runtime_error if |N| vanishes.
// std::invalid_argument for a law whose error variable is not N or N*.
TransientState reconstruct_state(const Law& law, double t, const ProgramSample& program,
                                 const Eigen::Vector4d& mu, const Eigen::Vector4d& mu_dot);

// Reconstructs the exact transient of given gains from the scenario's start (constants (3.7) by
// transient_start). Throws std::invalid_argument for a scenario without program, a non-unit λ(0)
// or non-finite ω_X(0).
class ExactTrajectory {
 public:
  ExactTrajectory(const ScalarGains& gains, const DesignScenario& scenario);
  // Any gains of the regular law (scalar or quaternion): the exact transient by LawTransient.
  ExactTrajectory(const LawGains& gains, const DesignScenario& scenario);

  TransientState state(double t) const;
  struct Figures {
    double rate;       // |rate error|
    double accel;      // |ε_X|
    double torque;     // |U_X|
    double body_rate;  // |ω_X|
  };
  Figures figures(double t) const;
  const LawGains& gains() const noexcept { return gains_; }

 private:
  LawGains gains_;
  DesignScenario scenario_;
  LawTransient transient_;
};

struct PeakOptions {
  double decay_exponent = 24;   // horizon T_h = decay_exponent / σ
  double min_horizon = 0;       // search at least [0, min_horizon] (e.g. a program's period)
  double points_per_radian = 16;
  double max_step = std::numeric_limits<double>::infinity();  // the program's time scale
  double candidate_fraction = 0.05;
  std::size_t max_samples = 2000000;  // beyond: std::runtime_error (an absurd gain/program mix)
};

struct Peak {
  double value = 0;
  double t = 0;  // where it is reached
};

struct TransientPeaks {
  Peak rate;       // max |δω_X| or |Δω_X|, rad/s
  Peak accel;      // max |ε_X|, rad/s²
  Peak torque;     // max |U_X|, N·m
  Peak body_rate;  // max |ω_X|, rad/s
  double horizon = 0;
  double step = 0;
  std::size_t samples = 0;
};

TransientPeaks transient_peaks(const ScalarGains& gains, const DesignScenario& scenario,
                               const PeakOptions& options = {});
// The same for any gains of the regular law (quaternion gains of (2.17), (2.22)+(2.23) too): the
// horizon from the slowest decay rate of the reference form's eigenvalues (reference_form.hpp),
// the grid from the largest |eigenvalue|.
TransientPeaks transient_peaks(const LawGains& gains, const DesignScenario& scenario,
                               const PeakOptions& options = {});

}  // namespace etalon
