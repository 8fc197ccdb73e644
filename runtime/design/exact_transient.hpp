#pragma once
// Exact transient of the scalar-gain algorithms, sec. 3.1: every component of μ = N − 1 (δ) or
// μ* = N* − 1 (Δ) obeys μ̈ + p μ̇ + q μ = 0, solved by (3.2), (3.4), (3.6) with constants from (3.7).
// Matrix gains (1.1), (1.2): the 6×6 first-order system of (y, ẏ) solved by its matrix exponential.
#include "etalon/runtime/design/quaternion_transient.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace etalon {

// μ(t) for μ(0) = mu0, μ̇(0) = mu_dot0 (quaternions as scalar-first Vector4d).
class ScalarTransient {
 public:
  // mu0, mu_dot0 finite, else std::invalid_argument.
  ScalarTransient(const ScalarGains& gains, const Eigen::Vector4d& mu0,
                  const Eigen::Vector4d& mu_dot0);

  Eigen::Vector4d mu(double t) const;
  Eigen::Vector4d mu_dot(double t) const;
  // Both at once, one basis: the values mu() and mu_dot() give, to the bit.
  void mu_and_rate(double t, Eigen::Vector4d& mu, Eigen::Vector4d& mu_dot) const;
  Regime regime() const noexcept { return gains_.regime(); }

 private:
  ScalarGains gains_;
  Eigen::Vector4d mu0_;
  Eigen::Vector4d mu_dot0_;
};

// x(t) = e^{At} x(0) for x = (y, ẏ) of the matrix-gain forms (1.1), (1.2), A the 6×6 matrix of
// reference_form_system (runtime/flight/reference_form.hpp):
//   (1.1) ÿ = −(P0 + K(p_v)) ẏ − (Q0 + K(q_v)) y,   (1.2) z̈ = −(P0 − K(p_v)) ż − (Q0 − K(q_v)) z.
// e^{At} by Eigen's MatrixFunctions (scaling and squaring with Padé approximants).
class MatrixTransient {
 public:
  // A finite 6×6, y0 and y_dot0 finite, else std::invalid_argument naming the value.
  MatrixTransient(const Eigen::Matrix<double, 6, 6>& A, const Eigen::Vector3d& y0,
                  const Eigen::Vector3d& y_dot0);
  Eigen::Vector3d y(double t) const;
  Eigen::Vector3d y_dot(double t) const;
  // (y, ẏ)(t).
  Eigen::Matrix<double, 6, 1> state(double t) const;
  const Eigen::Matrix<double, 6, 6>& system() const noexcept { return A_; }

 private:
  Eigen::Matrix<double, 6, 6> A_;
  Eigen::Matrix<double, 6, 1> x0_;
};

struct TransientStart {
  Eigen::Vector4d mu;      // x(0): μ(0) for (1.3), (1.4); y(0), z(0) (three components) for (1.1), (1.2)
  Eigen::Vector4d mu_dot;  // ẋ(0)
};

// Initial constants (3.7) from the state at t = 0: the law's error variable and its rate from its
// generated error kernel (Law::error), e.g. for (5.1)-(5.6) μ(0) = N − 1, μ̇(0) = ½ Λ∘δΩ_X∘λ̄°.
// The states default to the law's start (s(0) = 1, ω0(0) = 0); λ(0) is taken in λ°(0)'s
// hemisphere, as every loop starts (onboard_controller.hpp). Throws std::invalid_argument
// naming the input as Law::error does.
TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0, const LawStates& states0);
TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0);

// The exact solution of a law's reference form from its start: scalar gains, every component by
// ScalarTransient (any form); quaternion gains, (1.3) by QuaternionTransient and (1.4) by the same
// on the conjugates (μ̈* + μ̇*∘p + μ*∘q = 0 ⇔ its conjugate obeys (1.7) with p̄, q̄); matrix gains,
// (1.1) or (1.2) by MatrixTransient (the fourth component 0). The gains need not be stable: an
// unstable form has an exact solution too (the controllers refuse them, not the transient).
// std::invalid_argument naming the law for gains of another structure than the law's.
class LawTransient {
 public:
  LawTransient(const Law& law, const LawGains& gains, const TransientStart& start);
  Eigen::Vector4d mu(double t) const;
  Eigen::Vector4d mu_dot(double t) const;
  // μ(t) and μ̇(t) at once (one matrix exponential, one pair of quaternion exponentials, one basis):
  // the values mu() and mu_dot() give, to the bit, at about the cost of one of them.
  void mu_and_rate(double t, Eigen::Vector4d& mu, Eigen::Vector4d& mu_dot) const;

 private:
  std::optional<ScalarTransient> scalar_;
  std::optional<QuaternionTransient> quaternion_;
  std::optional<MatrixTransient> matrix_;
  bool conjugate_ = false;
};

}  // namespace etalon
