#pragma once
// What a classical baseline (runtime/flight/baseline_law.hpp) predicts of its own transient: the
// small-angle linearization θ̈ + 2ζω_n θ̇ + ω_n² θ = 0 of its closed loop (q_v ≈ θ/2, σ ≈ θ/4,
// Δω_X ≈ θ̇), θ the rotation vector of the error. Each component of θ follows the same scalar
// equation, so θ(t) = a(t) θ(0) + b(t) θ̇(0) with the fundamental solutions a, b (a(0) = 1, ȧ(0) = 0;
// b(0) = 0, ḃ(0) = 1). It is exact only in the limit of small angles: at large angles the position
// feedback is sin(φ/2) (tan(φ/4)) instead of φ/2 (φ/4), so the body turns more slowly than
// predicted. The paper's laws need no such prediction: their reference form is their exact
// transient (exact_transient.hpp).
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class SmallAnglePrediction {
 public:
  // ζ, ω_n finite and > 0; θ(0), θ̇(0) finite (rad, rad/s); std::invalid_argument naming the value.
  SmallAnglePrediction(double zeta, double omega_n, const Eigen::Vector3d& theta0, const Eigen::Vector3d& theta_dot0);
  // The start of a baseline at the body-frame error quaternion ν* = λ̄°∘λ and rate error Δω_X, on
  // the branch the law turns along: θ(0) = φ e for s ν* = cos(φ/2) + e sin(φ/2), φ ∈ [0, 2π), s = ±1
  // the sign the law takes at the start (BaselineLaw::last_sign after its first torque).
  static SmallAnglePrediction at_start(double zeta, double omega_n, const Eigen::Quaterniond& nu, int sign,
                                       const Eigen::Vector3d& rate_error);
  // The prediction of baseline `spec` flown from `initial` on the program whose sample at t = 0 is
  // `p0`: ν*, Δω_X of the start and the sign the law itself takes there (BaselineLaw::commit).
  static SmallAnglePrediction of_baseline(const BaselineSpec& spec, const ProgramSample& p0, const BodyState& initial);

  Eigen::Vector3d theta(double t) const;
  // |θ(t)|, degrees: the predicted error angle (above 180° on a branch the long way round).
  double phi_deg(double t) const;
  // The slowest decay rate of the linearization (ζω_n, ω_n, or ω_n(ζ − √(ζ² − 1))), 1/s.
  double decay_rate() const noexcept;

 private:
  void fundamental(double t, double& a, double& b) const;
  double zeta_, omega_n_;
  Eigen::Vector3d theta0_, theta_dot0_;
};

}  // namespace etalon
