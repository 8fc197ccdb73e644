#include "etalon/runtime/design/small_angle_prediction.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>

namespace etalon {

SmallAnglePrediction::SmallAnglePrediction(double zeta, double omega_n, const Eigen::Vector3d& theta0,
                                           const Eigen::Vector3d& theta_dot0)
    : zeta_(zeta), omega_n_(omega_n), theta0_(theta0), theta_dot0_(theta_dot0) {
  require_positive(zeta, "zeta");
  require_positive(omega_n, "omega_n");
  require_finite(theta0, "theta(0)");
  require_finite(theta_dot0, "theta_dot(0)");
}

SmallAnglePrediction SmallAnglePrediction::at_start(double zeta, double omega_n, const Eigen::Quaterniond& nu,
                                                    int sign, const Eigen::Vector3d& rate_error) {
  const double s = sign < 0 ? -1.0 : 1.0;
  const double v = nu.vec().norm();
  const Eigen::Vector3d theta = v > 0 ? (2 * std::atan2(v, s * nu.w()) / v * s * nu.vec()).eval()
                                      : Eigen::Vector3d::Zero().eval();
  return SmallAnglePrediction(zeta, omega_n, theta, rate_error);
}

SmallAnglePrediction SmallAnglePrediction::of_baseline(const BaselineSpec& spec, const ProgramSample& p0,
                                                      const BodyState& initial) {
  const Eigen::Quaterniond nu = p0.lambda.conjugate() * initial.lambda;  // ν* = λ̄°∘λ
  // The sign does not depend on J: any tensor serves the probe.
  BaselineLaw probe(spec, InertiaTensor(Eigen::Matrix3d::Identity()));
  probe.commit(initial.lambda, p0);
  return at_start(spec.zeta, spec.omega_n, nu, probe.last_sign(),
                  initial.omega_x - rotate_by_conjugate(nu, p0.omega_z));  // Δω_X
}

double SmallAnglePrediction::decay_rate() const noexcept {
  if (zeta_ < 1) return zeta_ * omega_n_;
  if (zeta_ == 1) return omega_n_;
  return omega_n_ * (zeta_ - std::sqrt(zeta_ * zeta_ - 1));
}

void SmallAnglePrediction::fundamental(double t, double& a, double& b) const {
  const double w = omega_n_, z = zeta_;
  const double e = std::exp(-z * w * t);
  if (z < 1) {  // x = e^{−ζωt}(A cos ω_d t + B sin ω_d t)
    const double wd = w * std::sqrt(1 - z * z);
    const double c = std::cos(wd * t), sn = std::sin(wd * t);
    a = e * (c + z * w / wd * sn);
    b = e * sn / wd;
  } else if (z == 1) {  // x = e^{−ωt}(A + B t)
    a = e * (1 + w * t);
    b = e * t;
  } else {  // x = e^{−ζωt}(A cosh ω_d t + B sinh ω_d t)
    const double wd = w * std::sqrt(z * z - 1);
    const double c = std::cosh(wd * t), sn = std::sinh(wd * t);
    a = e * (c + z * w / wd * sn);
    b = e * sn / wd;
  }
}

Eigen::Vector3d SmallAnglePrediction::theta(double t) const {
  double a = 0, b = 0;
  fundamental(t, a, b);
  return a * theta0_ + b * theta_dot0_;
}

double SmallAnglePrediction::phi_deg(double t) const { return theta(t).norm() * 180 / 3.14159265358979323846; }

}  // namespace etalon
