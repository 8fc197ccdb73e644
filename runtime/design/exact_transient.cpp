#include "etalon/runtime/design/exact_transient.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace etalon {

namespace {

// All three solutions share one shape. With k = p/2 and d = k² − q,
//   μ(t) = e^{-kt} [μ(0) C(t) + (μ̇(0) + k μ(0)) S(t)],   C' = d S,  S' = C,  C(0) = 1,  S(0) = 0:
// (3.2) d = −l² < 0: C = cos lt,  S = sin(lt)/l      (c1 = μ(0), c2 = (μ̇(0) + kμ(0))/l);
// (3.4) d = 0:       C = 1,       S = t             (c1 = μ̇(0) + kμ(0), c2 = μ(0));
// (3.6) d = l*² > 0: C = cosh l*t, S = sinh(l*t)/l*  (the printed c1 e^{l*t} + c2 e^{−l*t}
//       regrouped: its c1, c2 both grow like 1/l* and cancel near the critical case; this does not).
// Returned already multiplied by e^{-kt}, so the overdamped exponentials never overflow.
struct Basis {
  double eC, eS;  // e^{-kt} C(t), e^{-kt} S(t)
};

Basis basis(const ScalarGains& g, double t) {
  const double k = 0.5 * g.p0();
  const double decay = std::exp(-k * t);
  switch (g.regime()) {
    case Regime::underdamped: {
      const double l = std::sqrt(g.q0() - k * k);
      return {decay * std::cos(l * t), decay * std::sin(l * t) / l};
    }
    case Regime::critical:
      return {decay, decay * t};
    case Regime::overdamped: {
      // e^{-kt} cosh(l*t) = ½ e^{(l*−k)t} (1 + e^{−2l*t}),
      // e^{-kt} sinh(l*t) = −½ e^{(l*−k)t} expm1(−2l*t).
      const double ls = std::sqrt(k * k - g.q0());
      const double slow = 0.5 * std::exp((ls - k) * t);
      return {slow * (1.0 + std::exp(-2.0 * ls * t)), -slow * std::expm1(-2.0 * ls * t) / ls};
    }
  }
  return {0.0, 0.0};
}

// k² − q, zero in the critical band so that C' = d S matches C = 1 there.
double discriminant(const ScalarGains& g) {
  if (g.regime() == Regime::critical) return 0.0;
  const double k = 0.5 * g.p0();
  return k * k - g.q0();
}

}  // namespace

ScalarTransient::ScalarTransient(const ScalarGains& gains, const Eigen::Vector4d& mu0,
                                 const Eigen::Vector4d& mu_dot0)
    : gains_(gains),
      mu0_(require_finite(mu0, "mu0")),
      mu_dot0_(require_finite(mu_dot0, "mu_dot0")) {}

Eigen::Vector4d ScalarTransient::mu(double t) const {
  require_finite(t, "t");
  const double k = 0.5 * gains_.p0();
  const Basis b = basis(gains_, t);
  return b.eC * mu0_ + b.eS * (mu_dot0_ + k * mu0_);
}

Eigen::Vector4d ScalarTransient::mu_dot(double t) const {
  Eigen::Vector4d m, m_dot;
  mu_and_rate(t, m, m_dot);
  return m_dot;
}

void ScalarTransient::mu_and_rate(double t, Eigen::Vector4d& mu_out, Eigen::Vector4d& mu_dot_out) const {
  require_finite(t, "t");
  // μ = e^{-kt}[μ0 C + c S], and d/dt of it = −k μ + e^{-kt}[μ0 d S + c C],  c = μ̇0 + k μ0.
  const double k = 0.5 * gains_.p0();
  const Basis b = basis(gains_, t);
  const Eigen::Vector4d c = mu_dot0_ + k * mu0_;
  mu_out = b.eC * mu0_ + b.eS * c;
  mu_dot_out = -k * mu_out + discriminant(gains_) * b.eS * mu0_ + b.eC * c;
}

MatrixTransient::MatrixTransient(const Eigen::Matrix<double, 6, 6>& A, const Eigen::Vector3d& y0,
                                 const Eigen::Vector3d& y_dot0)
    : A_(A) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!std::isfinite(A(i, j)))
        throw std::invalid_argument("matrix transient: system matrix entry (" + std::to_string(i) +
                                    ", " + std::to_string(j) + ") must be finite, got " +
                                    format_number(A(i, j)));
  x0_ << require_finite(y0, "y0"), require_finite(y_dot0, "y_dot0");
}

Eigen::Matrix<double, 6, 1> MatrixTransient::state(double t) const {
  require_finite(t, "t");
  const Eigen::Matrix<double, 6, 6> At = A_ * t;
  const Eigen::Matrix<double, 6, 6> E = At.exp();
  return E * x0_;
}

Eigen::Vector3d MatrixTransient::y(double t) const { return state(t).head<3>(); }
Eigen::Vector3d MatrixTransient::y_dot(double t) const { return state(t).tail<3>(); }

TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0, const LawStates& states0) {
  // The start of a run is on λ°(0)'s hemisphere (the loops' and the controller's sign choice).
  const ErrorState e = law.error(in_hemisphere_of(lambda0, program0.lambda), omega_x0, program0,
                                 states0, gains);
  return {e.x, e.x_dot};
}

TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0) {
  return transient_start(law, gains, lambda0, omega_x0, program0, law.initial_states());
}

namespace {
Eigen::Vector4d conj4(const Eigen::Vector4d& v) { return {v[0], -v[1], -v[2], -v[3]}; }
}  // namespace

LawTransient::LawTransient(const Law& law, const LawGains& gains, const TransientStart& start) {
  if (gains.structure() != law.gain_structure())
    throw std::invalid_argument(std::string("law ") + law.id() + " takes " +
                                to_string(law.gain_structure()) + " gains, got " + gains.describe());
  switch (gains.structure()) {
    case GainStructure::scalar:
      scalar_.emplace(gains.scalar(), start.mu, start.mu_dot);
      return;
    case GainStructure::quaternion: {
      const auto g = generated::QuaternionGainInputs::from(gains.packed());
      const Eigen::Vector4d p(g.p[0], g.p[1], g.p[2], g.p[3]), q(g.q[0], g.q[1], g.q[2], g.q[3]);
      conjugate_ = law.error_variable() == ErrorVariable::N_star;   // (1.4)
      if (conjugate_)
        quaternion_.emplace(conj4(p), conj4(q), conj4(start.mu), conj4(start.mu_dot));
      else
        quaternion_.emplace(p, q, start.mu, start.mu_dot);
      return;
    }
    case GainStructure::matrix: {
      // reference_form_system: (1.1) with +K for ν_v, Θ_ξ; (1.2) with −K for ν*_v, Θ_X.
      const Eigen::MatrixXd A = reference_form_system(law, gains);
      matrix_.emplace(Eigen::Matrix<double, 6, 6>(A), start.mu.head<3>(), start.mu_dot.head<3>());
      return;
    }
  }
  throw std::invalid_argument(std::string("law ") + law.id() + ": unknown gain structure " +
                              std::to_string(static_cast<int>(gains.structure())));
}

Eigen::Vector4d LawTransient::mu(double t) const {
  if (scalar_) return scalar_->mu(t);
  if (matrix_) {
    const Eigen::Vector3d y = matrix_->y(t);
    return {y[0], y[1], y[2], 0.0};
  }
  const Eigen::Vector4d m = quaternion_->mu(t);
  return conjugate_ ? conj4(m) : m;
}

void LawTransient::mu_and_rate(double t, Eigen::Vector4d& mu_out, Eigen::Vector4d& mu_dot_out) const {
  if (scalar_) return scalar_->mu_and_rate(t, mu_out, mu_dot_out);
  if (matrix_) {
    const Eigen::Matrix<double, 6, 1> x = matrix_->state(t);
    mu_out = {x[0], x[1], x[2], 0.0};
    mu_dot_out = {x[3], x[4], x[5], 0.0};
    return;
  }
  Eigen::Vector4d m, m_dot;
  quaternion_->mu_and_rate(t, m, m_dot);
  mu_out = conjugate_ ? conj4(m) : m;
  mu_dot_out = conjugate_ ? conj4(m_dot) : m_dot;
}

Eigen::Vector4d LawTransient::mu_dot(double t) const {
  Eigen::Vector4d m, m_dot;
  mu_and_rate(t, m, m_dot);
  return m_dot;
}

}  // namespace etalon
