#pragma once
// Exact transient of the scalar-gain algorithms, sec. 3.1: every component of μ = N − 1 (δ) or
// μ* = N* − 1 (Δ) obeys μ̈ + p μ̇ + q μ = 0, solved by (3.2), (3.4), (3.6) with constants from (3.7).
#include "runtime/design/quaternion_transient.hpp"
#include "runtime/flight/law.hpp"
#include "runtime/flight/law_gains.hpp"
#include "runtime/flight/program_motion.hpp"
#include "runtime/flight/scalar_gains.hpp"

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
  Regime regime() const noexcept { return gains_.regime(); }

 private:
  ScalarGains gains_;
  Eigen::Vector4d mu0_;
  Eigen::Vector4d mu_dot0_;
};

struct TransientStart {
  Eigen::Vector4d mu;      // x(0): μ(0) for (1.3), (1.4); y(0), z(0) (three components) for (1.1), (1.2)
  Eigen::Vector4d mu_dot;  // ẋ(0)
};

// Initial constants (3.7) from the state at t = 0: the law's error variable and its rate from its
// generated error kernel (Law::error), e.g. for (5.1)-(5.6) μ(0) = N − 1, μ̇(0) = ½ Λ∘δΩ_X∘λ̄°.
// The states default to the law's start (s(0) = 1, ω0(0) = 0). Throws std::invalid_argument
// naming the input as Law::error does.
TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0, const LawStates& states0);
TransientStart transient_start(const Law& law, const LawGains& gains,
                               const Eigen::Quaterniond& lambda0, const Eigen::Vector3d& omega_x0,
                               const ProgramSample& program0);

// The exact solution of a law's reference form from its start: scalar gains, every component by
// ScalarTransient (any form); quaternion gains, (1.3) by QuaternionTransient and (1.4) by the same
// on the conjugates (μ̈* + μ̇*∘p + μ*∘q = 0 ⇔ its conjugate obeys (1.7) with p̄, q̄). Matrix gains
// have no exact transient here yet: std::invalid_argument naming the law.
class LawTransient {
 public:
  LawTransient(const Law& law, const LawGains& gains, const TransientStart& start);
  Eigen::Vector4d mu(double t) const;
  Eigen::Vector4d mu_dot(double t) const;

 private:
  std::optional<ScalarTransient> scalar_;
  std::optional<QuaternionTransient> quaternion_;
  bool conjugate_ = false;
};

}  // namespace etalon
