#include "runtime/flight/reference_form.hpp"

#include "runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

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

void require_stable_matrix_gains(const Law& law, const LawGains& gains) {
  if (gains.structure() != GainStructure::matrix) return;
  const double re = reference_form_max_real_part(law, gains);
  if (!(re < 0))
    throw std::invalid_argument(std::string("law ") + law.id() + ": " + gains.describe() +
                                " do not make its reference form " + law.reference_form() +
                                " asymptotically stable: the largest real part of its eigenvalues is " +
                                format_number(re));
}

}  // namespace etalon
