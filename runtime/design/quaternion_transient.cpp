#include "etalon/runtime/design/quaternion_transient.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

// Repeated roots. (3.8) needs two roots with z2 − z1 invertible; when they merge, e^{zt}∘c spans only
// four of the eight solutions. Derivation of the one-root form: if z² + p∘z + q = 0 then
//   d²/dt² + p∘d/dt + q = (d/dt + p + z)(d/dt − z)
// (left products commute with d/dt, and −p∘z − z² = q). So ν = μ̇ − z∘μ obeys ν̇ = w∘ν with
// w = −(p + z), ν = e^{wt}∘ν(0), and
//   μ(t) = e^{zt}∘μ(0) + I(t)∘ν(0),   I(t) = ∫0^t e^{z(t−s)}∘e^{ws} ds,   μ̇ = z∘μ + e^{wt}∘ν(0).
// This holds for any one root. At the repeated root w is similar to z (equal scalar parts and |z_v|:
// e.g. z = −p0/2 − (a/2) i1 + (b/a) i3, w = −p0/2 − (a/2) i1 − (b/a) i3 in the canonical axes), and I
// contains t cos(βt), t sin(βt): the t·e^{zt} form. With z = α1 + β1 n1, w = α2 + β2 n2 (|n| = 1):
//   e^{z(t−s)}∘e^{ws} = e^{α1 t} e^{γ s} [C1 C2 + n1 S1 C2 + n2 C1 S2 + n1∘n2 S1 S2],
//   γ = α2 − α1, C1 = cos β1(t − s), S1 = sin β1(t − s), C2 = cos β2 s, S2 = sin β2 s,
// and the products of sines and cosines integrate through J(ω) = ∫0^t e^{(γ − iω)s} ds, ω = β1 ± β2.
// The result is exact whether or not z and w are similar, so it also serves nearly merged roots.

namespace etalon {

namespace {

// (e^x − 1)/x with Re(e^x − 1) = expm1(Re x) cos(Im x) − 2 sin²(Im x / 2): no cancellation for small x.
std::complex<double> phi1(std::complex<double> x) {
  if (x == 0.0) return 1.0;
  const double h = std::sin(0.5 * x.imag());
  const std::complex<double> em1(std::expm1(x.real()) * std::cos(x.imag()) - 2.0 * h * h,
                                 std::exp(x.real()) * std::sin(x.imag()));
  return em1 / x;
}

// Unit axis of z's vector part, or 0 when z is real (its terms then carry sin(0) = 0).
Eigen::Vector3d axis(const Eigen::Vector4d& z, double beta) {
  return beta > 0.0 ? Eigen::Vector3d(z.tail<3>() / beta) : Eigen::Vector3d::Zero();
}

// I(t) = ∫0^t e^{z(t−s)}∘e^{ws} ds (see the derivation above).
Eigen::Vector4d convolution(const Eigen::Vector4d& z, const Eigen::Vector4d& w, double t) {
  const double b1 = z.tail<3>().norm(), b2 = w.tail<3>().norm();
  const Eigen::Vector3d n1 = axis(z, b1), n2 = axis(w, b2);
  const double gamma = w[0] - z[0];
  const auto J = [&](double omega) { return t * phi1(std::complex<double>(gamma, -omega) * t); };
  const std::complex<double> rot = std::polar(1.0, b1 * t);
  const std::complex<double> kp = rot * J(b1 + b2), km = rot * J(b1 - b2);
  // ∫ e^{γs} cos(β1 t − ωs) ds = Re(e^{iβ1 t} J(ω)), ∫ e^{γs} sin(β1 t − ωs) ds = Im(...).
  const double cc = 0.5 * (kp.real() + km.real());  // ∫ C1 C2
  const double sc = 0.5 * (km.imag() + kp.imag());  // ∫ S1 C2
  const double cs = 0.5 * (km.imag() - kp.imag());  // ∫ C1 S2
  const double ss = 0.5 * (kp.real() - km.real());  // ∫ S1 S2
  Eigen::Vector4d out;
  out[0] = cc - ss * n1.dot(n2);  // n1∘n2 = −n1·n2 + n1 × n2
  out.tail<3>() = sc * n1 + cs * n2 + ss * n1.cross(n2);
  return std::exp(z[0] * t) * out;
}

}  // namespace

Eigen::Vector4d quaternion_exp(const Eigen::Vector4d& z, double t) {
  const double beta = z.tail<3>().norm();
  const double sin_over_beta = beta > 0.0 ? std::sin(beta * t) / beta : t;
  Eigen::Vector4d e;
  e[0] = std::cos(beta * t);
  e.tail<3>() = sin_over_beta * z.tail<3>();
  return std::exp(z[0] * t) * e;
}

QuaternionTransient::QuaternionTransient(const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                         const Eigen::Vector4d& mu0, const Eigen::Vector4d& mu_dot0)
    : p_(require_finite(p, "p")),
      q_(require_finite(q, "q")),
      mu0_(require_finite(mu0, "mu0")),
      mu_dot0_(require_finite(mu_dot0, "mu_dot0")),
      roots_(quaternion_roots(p, q)) {
  const Eigen::Vector4d& z1 = roots_.z1;
  const Eigen::Vector4d& z2 = roots_.z2;
  const double gap = (z2 - z1).norm();
  two_root_ = roots_.structure != RootStructure::repeated &&
              gap > merge_tolerance * std::max(z1.norm(), z2.norm());
  if (two_root_) {
    // (3.8): μ(0) = c1 + c2, μ̇(0) = z1∘c1 + z2∘c2.
    const Eigen::Vector4d inv = quaternion_inverse(z2 - z1);
    c1_ = quaternion_product(inv, quaternion_product(z2, mu0_) - mu_dot0_);
    c2_ = -quaternion_product(inv, quaternion_product(z1, mu0_) - mu_dot0_);
  }
}

Eigen::Vector4d QuaternionTransient::mu(double t) const {
  require_finite(t, "t");
  const Eigen::Vector4d& z = roots_.z1;
  if (two_root_) return quaternion_product(quaternion_exp(z, t), c1_) + quaternion_product(quaternion_exp(roots_.z2, t), c2_);
  const Eigen::Vector4d nu0 = mu_dot0_ - quaternion_product(z, mu0_);
  return quaternion_product(quaternion_exp(z, t), mu0_) + quaternion_product(convolution(z, -(p_ + z), t), nu0);
}

Eigen::Vector4d QuaternionTransient::mu_dot(double t) const {
  Eigen::Vector4d m, m_dot;
  mu_and_rate(t, m, m_dot);
  return m_dot;
}

void QuaternionTransient::mu_and_rate(double t, Eigen::Vector4d& mu_out, Eigen::Vector4d& mu_dot_out) const {
  require_finite(t, "t");
  const Eigen::Vector4d& z1 = roots_.z1;
  if (two_root_) {
    const Eigen::Vector4d a = quaternion_product(quaternion_exp(z1, t), c1_);
    const Eigen::Vector4d b = quaternion_product(quaternion_exp(roots_.z2, t), c2_);
    mu_out = a + b;
    mu_dot_out = quaternion_product(z1, a) + quaternion_product(roots_.z2, b);
    return;
  }
  const Eigen::Vector4d nu0 = mu_dot0_ - quaternion_product(z1, mu0_);
  mu_out = mu(t);
  mu_dot_out = quaternion_product(z1, mu_out) + quaternion_product(quaternion_exp(-(p_ + z1), t), nu0);
}

Eigen::Vector4d QuaternionTransient::mu_ddot(double t) const {
  Eigen::Vector4d m, m_dot;
  mu_and_rate(t, m, m_dot);
  return -quaternion_product(p_, m_dot) - quaternion_product(q_, m);
}

}  // namespace etalon
