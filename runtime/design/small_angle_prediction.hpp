#pragma once
// What a classical baseline (runtime/flight/baseline.hpp) predicts of its own transient: the
// small-angle linearization θ̈_i + 2ζ_i ω_n,i θ̇_i + ω_n,i² θ_i = 0 of its closed loop (q_v ≈ θ/2,
// σ ≈ θ/4, Δω_X ≈ θ̇), θ the rotation vector of the error and θ_i its components on three orthonormal
// axes, as the baseline's linearization() gives them. The J-scaled laws (quaternion_pd,
// hysteretic_quaternion_pd, mrp_pd_j_scaled) have one ζ, ω_n on every axis, on any program.
// basilisk_mrp_pd (scalar K, P) has J θ̈ + P θ̇ + (K/4) θ = 0 at rest: on J's principal axes,
// ω_n,i² = K/(4 I_i), 2ζ_i ω_n,i = P/I_i; on a moving program its closed loop adds the gyroscopic
// coupling θ̇ × J ω_Z°, which this prediction leaves out. Per axis
// θ_i(t) = a_i(t) θ_i(0) + b_i(t) θ̇_i(0) with the fundamental solutions a, b (a(0) = 1, ȧ(0) = 0;
// b(0) = 0, ḃ(0) = 1). It is exact only in the limit of small angles: at large angles the position
// feedback is sin(φ/2) (tan(φ/4)) instead of φ/2 (φ/4), so the body turns more slowly (quickly)
// than predicted. The paper's laws need no such prediction: their reference form is their exact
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
  // Per axis: ζ_i, ω_n,i on the columns of `axes` (orthonormal, body axes); the checks above.
  SmallAnglePrediction(const Eigen::Matrix3d& axes, const Eigen::Vector3d& zeta, const Eigen::Vector3d& omega_n,
                       const Eigen::Vector3d& theta0, const Eigen::Vector3d& theta_dot0);
  // The start of a baseline at the body-frame error quaternion ν* = λ̄°∘λ and rate error Δω_X, on
  // the branch the law turns along: θ(0) = φ e for s ν* = cos(φ/2) + e sin(φ/2), φ ∈ [0, 2π), s = ±1
  // the sign the law takes at the start (BaselineLaw::last_sign after its first torque).
  static SmallAnglePrediction at_start(double zeta, double omega_n, const Eigen::Quaterniond& nu, int sign,
                                       const Eigen::Vector3d& rate_error);
  // The prediction of baseline `spec` flown from `initial` on the program whose sample at t = 0 is
  // `p0`: ν*, Δω_X of the start and the sign the law itself takes there (BaselineLaw::commit), with
  // the law's J (Baseline::linearization: basilisk_mrp_pd on J's principal axes; the J-scaled laws
  // do not depend on J).
  static SmallAnglePrediction of_baseline(const BaselineSpec& spec, const InertiaTensor& inertia, const ProgramSample& p0,
                                          const BodyState& initial);
  // The same without J: the specification ζ, ω_n on every axis, which is basilisk_mrp_pd's
  // linearization only for J = I3 E (the axis of the largest moment; the others are faster).
  static SmallAnglePrediction of_baseline(const BaselineSpec& spec, const ProgramSample& p0, const BodyState& initial);

  Eigen::Vector3d theta(double t) const;
  // |θ(t)|, degrees: the predicted error angle (above 180° on a branch the long way round).
  double phi_deg(double t) const;
  // The slowest decay rate of the linearization over its axes (ζω_n, ω_n, or ω_n(ζ − √(ζ² − 1))), 1/s.
  double decay_rate() const noexcept;

 private:
  static void fundamental(double zeta, double omega_n, double t, double& a, double& b);
  Eigen::Matrix3d axes_;
  Eigen::Vector3d zeta_, omega_n_;
  Eigen::Vector3d theta0_, theta_dot0_;  // on axes_
};

}  // namespace etalon
