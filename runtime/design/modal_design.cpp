#include "etalon/runtime/design/modal_design.hpp"

#include "etalon/runtime/design/quaternion_roots.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

// Equalities a design needs (similar roots, conjugate pairs, the trace of the skew design) are
// tested to this relative tolerance: specifications typed as decimals are rarely exact.
constexpr double kTolerance = 1e-12;

std::string format_complex(std::complex<double> z) {
  return format_number(z.real()) + (z.imag() < 0 ? " - " : " + ") + format_number(std::abs(z.imag())) + "i";
}

std::string format_pair(const EigenvaluePair& e) {
  return "(" + format_complex(e.first) + ", " + format_complex(e.second) + ")";
}

// Sum and product of the pair, real when the pair is real or conjugate; throws otherwise.
struct PairPolynomial {
  double sum, product;  // λ² − sum λ + product = (λ − first)(λ − second)
};
PairPolynomial pair_polynomial(const EigenvaluePair& e, const std::string& name) {
  const std::complex<double> a = e.first, b = e.second;
  if (!std::isfinite(a.real()) || !std::isfinite(a.imag()) || !std::isfinite(b.real()) ||
      !std::isfinite(b.imag()))
    throw std::invalid_argument(name + " must be finite, got " + format_pair(e));
  const double scale = std::abs(a) + std::abs(b);
  const bool conjugate = std::abs(a.imag() + b.imag()) <= kTolerance * scale &&
                         (a.imag() == 0.0 || std::abs(a.real() - b.real()) <= kTolerance * scale);
  if (!conjugate)
    throw std::invalid_argument(name + " " + format_pair(e) +
                                " is neither real nor a conjugate pair: real gains cannot place it");
  return {(a + b).real(), (a * b).real()};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return k;
}

}  // namespace

QuaternionGainPair gains_from_roots(const Eigen::Vector4d& z1, const Eigen::Vector4d& z2) {
  require_finite(z1, "z1");
  require_finite(z2, "z2");
  const double scale = z1.norm() + z2.norm();
  const bool similar = std::abs(z1[0] - z2[0]) <= kTolerance * scale &&
                       std::abs(z1.tail<3>().norm() - z2.tail<3>().norm()) <= kTolerance * scale;
  if (similar)
    throw std::invalid_argument(
        "z1 = " + format_vector(z1) + " and z2 = " + format_vector(z2) +
        " are similar (equal scalar parts and |z_v|): every quadratic with both as roots has real "
        "p, q and the whole sphere of such roots; choose roots differing in z0 or |z_v|");
  const Eigen::Vector4d d = z1 - z2;
  const Eigen::Vector4d d_inv = Eigen::Vector4d(d[0], -d[1], -d[2], -d[3]) / d.squaredNorm();
  QuaternionGainPair g;
  g.p = quaternion_product(quaternion_product(z2, z2) - quaternion_product(z1, z1), d_inv);
  g.q = -quaternion_product(z1, z1) - quaternion_product(g.p, z1);
  return g;
}

Eigen::Matrix<double, 6, 6> first_order_matrix(const MatrixGains& g, MatrixForm form) {
  require_finite(g.P0, "P0");
  require_finite(g.Q0, "Q0");
  require_finite(g.p_v, "p_v");
  require_finite(g.q_v, "q_v");
  const double s = form == MatrixForm::form_1_1 ? 1.0 : -1.0;  // (1.2) carries −K
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.topRightCorner<3, 3>().setIdentity();
  A.bottomLeftCorner<3, 3>() = -(Eigen::Matrix3d(g.Q0.asDiagonal()) + s * skew(g.q_v));
  A.bottomRightCorner<3, 3>() = -(Eigen::Matrix3d(g.P0.asDiagonal()) + s * skew(g.p_v));
  return A;
}

MatrixGains diagonal_gains(const std::array<EigenvaluePair, 3>& axes) {
  MatrixGains g;
  for (int k = 0; k < 3; ++k) {
    const PairPolynomial e = pair_polynomial(axes[k], "axis " + std::to_string(k + 1) + " eigenvalues");
    g.P0[k] = -e.sum;
    g.Q0[k] = e.product;
  }
  return g;
}

MatrixGains diagonal_gains_from_damping(const Eigen::Vector3d& zeta, const Eigen::Vector3d& omega_n) {
  require_finite(zeta, "zeta");
  MatrixGains g;
  for (int k = 0; k < 3; ++k) {
    const std::string name = "omega_n[" + std::to_string(k + 1) + "]";
    const double w = require_positive(omega_n[k], name.c_str());
    g.P0[k] = 2.0 * zeta[k] * w;
    g.Q0[k] = w * w;
  }
  return g;
}

MatrixGains skew_gains(const EigenvaluePair& axial, const EigenvaluePair& mode1,
                       const EigenvaluePair& mode2) {
  const PairPolynomial ax = pair_polynomial(axial, "axial pair");
  const PairPolynomial m1 = pair_polynomial(mode1, "mode1 pair");
  const PairPolynomial m2 = pair_polynomial(mode2, "mode2 pair");
  const double p0 = -ax.sum, q0 = ax.product;
  // (λ² − σ1 λ + π1)(λ² − σ2 λ + π2) = g² + k2 λ² + k1 λ + k0, g² = λ⁴ + 2p0 λ³ + (p0² + 2q0) λ² + 2p0 q0 λ + q0².
  const double trace_gap = m1.sum + m2.sum + 2.0 * p0;
  if (std::abs(trace_gap) > kTolerance * (std::abs(m1.sum) + std::abs(m2.sum) + 2.0 * std::abs(p0)))
    throw std::invalid_argument("sum(mode1) + sum(mode2) = " + format_number(m1.sum + m2.sum) +
                                " must equal 2 sum(axial) = " + format_number(-2.0 * p0) +
                                " (the trace of the 6x6 system is -3 p0)");
  const double k2 = m1.product + m2.product + m1.sum * m2.sum - p0 * p0 - 2.0 * q0;  // |p_v|²
  const double k1 = -(m1.sum * m2.product + m2.sum * m1.product) - 2.0 * p0 * q0;      // 2 p_v·q_v
  const double k0 = m1.product * m2.product - q0 * q0;                                   // |q_v|²
  const double s2 = std::abs(m1.product) + std::abs(m2.product) + std::abs(m1.sum * m2.sum) +
                    p0 * p0 + 2.0 * std::abs(q0);
  const double s0 = std::abs(m1.product * m2.product) + q0 * q0;
  const auto unrealizable = [&](const std::string& why) {
    return std::invalid_argument("modes " + format_pair(mode1) + ", " + format_pair(mode2) +
                                 " with axial pair " + format_pair(axial) + " are not realizable: " + why +
                                 " (|λ p_v + q_v|² = " + format_number(k2) + " λ² + " + format_number(k1) +
                                 " λ + " + format_number(k0) + ")");
  };
  if (k2 < -kTolerance * s2) throw unrealizable("|p_v|² would be negative");
  if (k0 < -kTolerance * s0) throw unrealizable("|q_v|² would be negative");
  const double pp = std::max(k2, 0.0), qq = std::max(k0, 0.0);
  const double excess = 0.25 * k1 * k1 - pp * qq;  // (p_v·q_v)² − |p_v|²|q_v|² ≤ 0 (Cauchy–Schwarz)
  if (excess > kTolerance * (0.25 * k1 * k1 + pp * qq))
    throw unrealizable("(p_v·q_v)² would exceed |p_v|²|q_v|²");
  MatrixGains g;
  g.P0.setConstant(p0);
  g.Q0.setConstant(q0);
  const double a = std::sqrt(pp);
  g.p_v = Eigen::Vector3d(a, 0, 0);
  if (a > 0.0) {
    const double c = 0.5 * k1 / a;
    g.q_v = Eigen::Vector3d(c, std::sqrt(std::max(qq - c * c, 0.0)), 0);
  } else {
    g.q_v = Eigen::Vector3d(std::sqrt(qq), 0, 0);
  }
  return g;
}

}  // namespace etalon
