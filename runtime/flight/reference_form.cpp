#include "etalon/runtime/flight/reference_form.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include <stdexcept>
#include <string>

namespace etalon {

namespace {

Eigen::Matrix3d skew(const double* v) {
  Eigen::Matrix3d k;
  k << 0, -v[2], v[1],
       v[2], 0, -v[0],
       -v[1], v[0], 0;
  return k;
}

// m(x) y = x∘y and n(x) y = y∘x (1.13), scalar first.
Eigen::Matrix4d left_product(const double* x) {
  Eigen::Matrix4d m;
  m << x[0], -x[1], -x[2], -x[3],
       x[1], x[0], -x[3], x[2],
       x[2], x[3], x[0], -x[1],
       x[3], -x[2], x[1], x[0];
  return m;
}
Eigen::Matrix4d right_product(const double* x) {
  Eigen::Matrix4d n;
  n << x[0], -x[1], -x[2], -x[3],
       x[1], x[0], x[3], -x[2],
       x[2], -x[3], x[0], x[1],
       x[3], x[2], -x[1], x[0];
  return n;
}

}  // namespace

Eigen::MatrixXd reference_form_system(const Law& law, const LawGains& gains) {
  if (gains.structure() != law.gain_structure())
    throw std::invalid_argument(std::string("law ") + law.id() + " takes " +
                                to_string(law.gain_structure()) + " gains, got " + gains.describe());
  const int d = law.error_dimension();
  Eigen::MatrixXd P(d, d), Q(d, d);
  switch (gains.structure()) {
    case GainStructure::scalar: {
      const ScalarGains g = gains.scalar();
      P = g.p0() * Eigen::MatrixXd::Identity(d, d);
      Q = g.q0() * Eigen::MatrixXd::Identity(d, d);
      break;
    }
    case GainStructure::matrix: {
      if (d != 3 || !law.singular_at_180())
        throw std::logic_error(std::string("law ") + law.id() + " has matrix gains but reference form " +
                               law.reference_form() + " (matrix gains belong to (1.1), (1.2))");
      const auto g = generated::MatrixGainInputs::from(gains.packed());
      // (1.1) for the inertial-axes variables ν_v, Θ_ξ; (1.2), with −K, for ν*_v, Θ_X.
      const double sign = law.inertial_error() ? 1.0 : -1.0;
      P = Eigen::Vector3d(g.p0[0], g.p0[1], g.p0[2]).asDiagonal();
      Q = Eigen::Vector3d(g.q0[0], g.q0[1], g.q0[2]).asDiagonal();
      P += sign * skew(g.p_v);
      Q += sign * skew(g.q_v);
      break;
    }
    case GainStructure::quaternion: {
      if (d != 4)
        throw std::logic_error(std::string("law ") + law.id() + " has quaternion gains but reference form " +
                               law.reference_form() + " (quaternion gains belong to (1.3), (1.4))");
      const auto g = generated::QuaternionGainInputs::from(gains.packed());
      const bool body = law.error_variable() == ErrorVariable::N_star;  // (1.4): μ̇∘p, μ∘q
      P = body ? right_product(g.p) : left_product(g.p);
      Q = body ? right_product(g.q) : left_product(g.q);
      break;
    }
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * d, 2 * d);
  A.topRightCorner(d, d).setIdentity();
  A.bottomLeftCorner(d, d) = -Q;
  A.bottomRightCorner(d, d) = -P;
  return A;
}

double reference_form_max_real_part(const Law& law, const LawGains& gains) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(reference_form_system(law, gains), false);
  if (es.info() != Eigen::Success)
    throw std::runtime_error(std::string("eigenvalues of the reference form of law ") + law.id() +
                             " did not converge for " + gains.describe());
  return es.eigenvalues().real().maxCoeff();
}

bool reference_form_stable(const Law& law, const LawGains& gains) {
  return reference_form_max_real_part(law, gains) < 0;
}

namespace {

// σ of the header: the gains' size, so that p/σ and q/σ² have entries of at most 1.
double gain_scale(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  return std::max(p.cwiseAbs().maxCoeff(), std::sqrt(q.cwiseAbs().maxCoeff()));
}

void require_quaternion_gains(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "quaternion gain p");
  require_finite(q, "quaternion gain q");
  require_positive(p[0], "quaternion gain p0");
}

std::string describe_pair(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  return "quaternion gains p = " + format_vector(p) + ", q = " + format_vector(q);
}

}  // namespace

std::complex<double> quaternion_gains_rightmost_eigenvalue(const Eigen::Vector4d& p,
                                                           const Eigen::Vector4d& q) {
  require_quaternion_gains(p, q);
  // The roots of the quartic (its companion matrix, simple roots where the 8×8 has double ones, on
  // which Eigen's QR iteration can stall), scaled back by σ.
  const double sigma = gain_scale(p, q);
  const Eigen::Vector4d ps = p / sigma, qs = q / sigma / sigma;
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  C.row(0) << -2 * ps[0], -(2 * qs[0] + ps.squaredNorm()), -2 * ps.dot(qs), -qs.squaredNorm();
  C.bottomLeftCorner<3, 3>().setIdentity();
  const Eigen::EigenSolver<Eigen::Matrix4d> es(C, false);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("roots of the characteristic quartic of (1.3) did not converge for " +
                             describe_pair(p, q));
  Eigen::Index k = 0;
  es.eigenvalues().real().maxCoeff(&k);
  return sigma * es.eigenvalues()[k];
}

bool quaternion_gains_stable(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "quaternion gain p");
  require_finite(q, "quaternion gain q");
  if (!(p[0] > 0) || q.cwiseAbs().maxCoeff() == 0) return false;
  const double sigma = gain_scale(p, q);
  const Eigen::Vector4d ps = p / sigma, qs = q / sigma / sigma;
  const double k3 = 2 * ps[0], k2 = 2 * qs[0] + ps.squaredNorm(), k1 = 2 * ps.dot(qs),
               k0 = qs.squaredNorm();
  const double d2 = k3 * k2 - k1, d2_terms = k3 * k2 + std::abs(k1);
  const double d3 = k1 * d2 - k3 * k3 * k0, d3_terms = std::abs(k1) * d2_terms + k3 * k3 * k0;
  return k0 > 0 && d2 > quaternion_gains_margin * d2_terms && d3 > quaternion_gains_margin * d3_terms;
}

void require_stable_quaternion_gains(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  if (quaternion_gains_stable(p, q)) return;
  const std::complex<double> z = quaternion_gains_rightmost_eigenvalue(p, q);
  throw std::invalid_argument(
      describe_pair(p, q) + " do not make (1.3) mu'' + p o mu' + q o mu = 0 (nor (1.4) mu'' + mu' o p + "
      "mu o q = 0, the same eigenvalues) asymptotically stable: eigenvalue " + format_number(z.real()) +
      (z.imag() < 0 ? " - " : " + ") + format_number(std::abs(z.imag())) + "i has real part " +
      format_number(z.real()) + (z.real() < 0 ? " (marginal: within rounding of the imaginary axis)" : " >= 0"));
}

void require_stable_gains(const Law& law, const LawGains& gains) {
  switch (gains.structure()) {
    case GainStructure::scalar:
      return;
    case GainStructure::quaternion: {
      const auto g = generated::QuaternionGainInputs::from(gains.packed());
      try {
        require_stable_quaternion_gains(Eigen::Vector4d(g.p[0], g.p[1], g.p[2], g.p[3]),
                                        Eigen::Vector4d(g.q[0], g.q[1], g.q[2], g.q[3]));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("law ") + law.id() + ": " + e.what());
      }
      return;
    }
    case GainStructure::matrix: {
      const double re = reference_form_max_real_part(law, gains);
      if (!(re < 0))
        throw std::invalid_argument(std::string("law ") + law.id() + ": " + gains.describe() +
                                    " do not make its reference form " + law.reference_form() +
                                    " asymptotically stable: the largest real part of its eigenvalues is " +
                                    format_number(re));
      return;
    }
  }
}

}  // namespace etalon
