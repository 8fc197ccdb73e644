#include "etalon/runtime/design/small_angle_prediction.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {

SmallAnglePrediction::SmallAnglePrediction(double zeta, double omega_n, const Eigen::Vector3d& theta0,
                                           const Eigen::Vector3d& theta_dot0)
    : SmallAnglePrediction(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(zeta),
                           Eigen::Vector3d::Constant(omega_n), theta0, theta_dot0) {}

SmallAnglePrediction::SmallAnglePrediction(const Eigen::Matrix3d& axes, const Eigen::Vector3d& zeta,
                                           const Eigen::Vector3d& omega_n, const Eigen::Vector3d& theta0,
                                           const Eigen::Vector3d& theta_dot0)
    : axes_(axes), zeta_(zeta), omega_n_(omega_n) {
  for (int i = 0; i < 3; ++i) {
    require_positive(zeta[i], "zeta");
    require_positive(omega_n[i], "omega_n");
  }
  require_finite(theta0, "theta(0)");
  require_finite(theta_dot0, "theta_dot(0)");
  if (!(axes.allFinite() && (axes.transpose() * axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12))
    throw std::invalid_argument("small-angle prediction: the axes must be orthonormal");
  theta0_ = axes.transpose() * theta0;
  theta_dot0_ = axes.transpose() * theta_dot0;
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

SmallAnglePrediction SmallAnglePrediction::of_baseline(const BaselineSpec& spec, const InertiaTensor& inertia,
                                                      const ProgramSample& p0, const BodyState& initial) {
  const SmallAnglePrediction common = of_baseline(spec, p0, initial);
  const std::optional<SmallAngleAxes> axes = spec.baseline().linearization(spec.zeta, spec.omega_n, inertia);
  if (!axes) return common;
  return SmallAnglePrediction(axes->axes, axes->zeta, axes->omega_n, common.theta(0), common.axes_ * common.theta_dot0_);
}

double SmallAnglePrediction::decay_rate() const noexcept {
  double slowest = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const double z = zeta_[i], w = omega_n_[i];
    slowest = std::min(slowest, z < 1 ? z * w : z == 1 ? w : w * (z - std::sqrt(z * z - 1)));
  }
  return slowest;
}

void SmallAnglePrediction::fundamental(double z, double w, double t, double& a, double& b) {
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
  Eigen::Vector3d on_axes;
  for (int i = 0; i < 3; ++i) {
    double a = 0, b = 0;
    fundamental(zeta_[i], omega_n_[i], t, a, b);
    on_axes[i] = a * theta0_[i] + b * theta_dot0_[i];
  }
  return axes_ * on_axes;
}

double SmallAnglePrediction::phi_deg(double t) const { return theta(t).norm() * 180 / 3.14159265358979323846; }

}  // namespace etalon
