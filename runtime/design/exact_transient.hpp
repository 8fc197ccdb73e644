#pragma once
// Exact transient of the scalar-gain algorithms, sec. 3.1: every component of μ = N − 1 (δ) or
// μ* = N* − 1 (Δ) obeys μ̈ + p μ̇ + q μ = 0, solved by (3.2), (3.4), (3.6) with constants from (3.7).
#include "runtime/flight/algorithm.hpp"
#include "runtime/flight/error_quaternion.hpp"
#include "runtime/flight/program_motion.hpp"
#include "runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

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
  Eigen::Vector4d mu;      // μ(0)
  Eigen::Vector4d mu_dot;  // μ̇(0)
};

// Initial constants (3.7) from the state at t = 0 (s(0), ω0(0) as the controller starts them):
// δ: μ(0) = N − 1,  μ̇(0) = ½ Λ∘δΩ_X∘λ̄°,  δΩ_X = ω0 + ω_X − ω_Z°;
// Δ: μ(0) = N* − 1, μ̇(0) = ½ N*∘ΔΩ_X,     ΔΩ_X = ω0 + ω_X − ν̄*∘ω_Z°∘ν*,  ν* = λ̄°∘λ.
// Throws std::invalid_argument naming the input unless λ, λ° are unit, rates finite and s0 > 0.
TransientStart transient_start(Algorithm algorithm, const Eigen::Quaterniond& lambda0,
                               const Eigen::Vector3d& omega_x0, const ProgramSample& program0,
                               double s0 = 1.0, double omega00 = 0.0);

}  // namespace etalon
