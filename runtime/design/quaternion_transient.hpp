#pragma once
// Exact transient of (1.7) μ̈ + p∘μ̇ + q∘μ = 0 with quaternion gains (sec. 3.2). Distinct roots:
// the general solution (3.8) μ = e^{z1 t}∘c1 + e^{z2 t}∘c2 with
// c1 = (z2 − z1)⁻¹∘[z2∘μ(0) − μ̇(0)], c2 = −(z2 − z1)⁻¹∘[z1∘μ(0) − μ̇(0)].
// Repeated (or nearly merged) roots: the one-root form of the .cpp, valid for any root z.
#include "etalon/runtime/design/quaternion_roots.hpp"

#include <Eigen/Core>

namespace etalon {

class QuaternionTransient {
 public:
  // (3.8) is used while |z1 − z2| > merge_tolerance · max(|z1|, |z2|); below it the constants c1, c2
  // lose about eps/merge_tolerance of relative accuracy, so the one-root form takes over.
  static constexpr double merge_tolerance = 1e-3;

  // p, q, mu0 = μ(0), mu_dot0 = μ̇(0) finite, else std::invalid_argument naming the bad one.
  QuaternionTransient(const Eigen::Vector4d& p, const Eigen::Vector4d& q, const Eigen::Vector4d& mu0,
                      const Eigen::Vector4d& mu_dot0);

  Eigen::Vector4d mu(double t) const;
  Eigen::Vector4d mu_dot(double t) const;
  Eigen::Vector4d mu_ddot(double t) const;  // −p∘μ̇ − q∘μ, from (1.7)
  // μ(t) and μ̇(t) at once, sharing their exponentials: the values mu() and mu_dot() give, to the bit.
  void mu_and_rate(double t, Eigen::Vector4d& mu, Eigen::Vector4d& mu_dot) const;

  const QuaternionRoots& roots() const noexcept { return roots_; }
  // true: (3.8) with c1(), c2(); false: the one-root form (repeated or nearly merged roots).
  bool uses_general_solution() const noexcept { return two_root_; }
  const Eigen::Vector4d& c1() const noexcept { return c1_; }
  const Eigen::Vector4d& c2() const noexcept { return c2_; }

 private:
  Eigen::Vector4d p_, q_, mu0_, mu_dot0_;
  QuaternionRoots roots_;
  bool two_root_ = true;
  Eigen::Vector4d c1_ = Eigen::Vector4d::Zero(), c2_ = Eigen::Vector4d::Zero();
};

// e^{z t} = e^{z0 t}[cos(|z_v| t) + z_v/|z_v| sin(|z_v| t)] (sec. 3.2).
Eigen::Vector4d quaternion_exp(const Eigen::Vector4d& z, double t);

}  // namespace etalon
