#include "etalon/runtime/flight/euler_rotation_program.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>

namespace etalon {

namespace {

// cos(φ/2) + e sin(φ/2) with e = ω/|ω|, φ = |ω| τ: rotation_increment(ω, τ), exact also at ω = 0.
Eigen::Quaterniond turn(const Eigen::Vector3d& omega, double tau) {
  return rotation_increment(omega, tau);
}

}  // namespace

EulerRotationProgram::EulerRotationProgram(const Eigen::Quaterniond& final_attitude,
                                           const Eigen::Vector3d& final_rate, RateAxes axes,
                                           double duration, double t0)
    : final_(require_unit(final_attitude, "Euler rotation final attitude").normalized()),
      rate_(require_finite(final_rate, "Euler rotation final rate")),
      axes_(axes),
      duration_(require_positive(duration, "Euler rotation duration T")),
      t0_(require_finite(t0, "Euler rotation t0")) {
  if (axes_ == RateAxes::program_z) {
    lambda0_ = final_ * turn(rate_, -duration_);  // (4.3), e_Z form
    omega_z_ = rate_;
  } else {
    lambda0_ = turn(rate_, -duration_) * final_;  // (4.3), e_ξ form
    omega_z_ = rotate_by_conjugate(final_, rate_);  // ω*_Z° = λ̄*°∘ω*_ξ°∘λ*°
  }
}

ProgramSample EulerRotationProgram::at(double t) const {
  require_finite(t, "t");
  const double tau = t - t0_;
  const Eigen::Quaterniond lambda = axes_ == RateAxes::program_z
                                        ? lambda0_ * turn(rate_, tau)    // (4.2), e_Z form
                                        : turn(rate_, tau) * lambda0_;   // (4.2), e_ξ form
  return {lambda, omega_z_, Eigen::Vector3d::Zero()};
}

}  // namespace etalon
