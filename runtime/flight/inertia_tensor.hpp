#pragma once
// The body's full inertia tensor J (body axes) of Euler's equations and of the torque (5.6)/(5.12).
#include <Eigen/Core>

#include <array>

namespace etalon {

class InertiaTensor {
 public:
  // J must be finite, symmetric to within symmetry_tolerance · max|J_ij| (a J built as R D Rᵀ is
  // symmetric only up to rounding; the mean of J and Jᵀ is kept), and a real body's:
  //  - principal moments I1 ≤ I2 ≤ I3 (eigenvalues) positive and within
  //    [min_principal_moment, max_principal_moment], so that J, J⁻¹ and J ω × ω stay far from
  //    overflow and underflow for any rate a body can have;
  //  - the triangle inequality I1 + I2 ≥ I3 (I = ∫(r²E − r rᵀ) dm gives I_i + I_j − I_k =
  //    2∫r_k² dm ≥ 0), to within triangle_tolerance · I3 (a flat plate is at equality);
  //  - condition number I3 / I1 ≤ max_condition_number, so that J⁻¹ (formed here from the
  //    eigen-decomposition, V diag(1/I) Vᵀ) keeps about 8 significant digits of the 16 of J.
  // Throws std::invalid_argument naming the offending entries or principal moments otherwise.
  static constexpr double symmetry_tolerance = 1e-12;
  static constexpr double triangle_tolerance = 1e-12;
  static constexpr double max_condition_number = 1e8;
  static constexpr double min_principal_moment = 1e-100;
  static constexpr double max_principal_moment = 1e100;
  explicit InertiaTensor(const Eigen::Matrix3d& J);

  const Eigen::Matrix3d& matrix() const noexcept { return J_; }
  // J⁻¹, formed once here because every evaluation of Euler's equations needs it.
  const Eigen::Matrix3d& inverse() const noexcept { return J_inverse_; }
  // I1 ≤ I2 ≤ I3, the eigenvalues of J.
  const Eigen::Vector3d& principal_moments() const noexcept { return moments_; }
  // Matrix entries J11 J22 J33 J12 J13 J23: the layout the generated kernels take.
  std::array<double, 6> packed() const noexcept {
    return {J_(0, 0), J_(1, 1), J_(2, 2), J_(0, 1), J_(0, 2), J_(1, 2)};
  }

 private:
  Eigen::Matrix3d J_;
  Eigen::Vector3d moments_;
  Eigen::Matrix3d J_inverse_;
};

}  // namespace etalon
