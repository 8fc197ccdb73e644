#pragma once
// The body's full inertia tensor J (body axes) of Euler's equations and of the torque (5.6)/(5.12).
#include <Eigen/Core>

#include <array>

namespace etalon {

class InertiaTensor {
 public:
  // J must be finite, symmetric to within symmetry_tolerance · max|J_ij| (a J built as R D Rᵀ is
  // symmetric only up to rounding; the mean of J and Jᵀ is kept) and positive definite.
  // Throws std::invalid_argument naming the offending entries or eigenvalue otherwise.
  static constexpr double symmetry_tolerance = 1e-12;
  explicit InertiaTensor(const Eigen::Matrix3d& J);

  const Eigen::Matrix3d& matrix() const noexcept { return J_; }
  // J⁻¹, formed once here because every evaluation of Euler's equations needs it.
  const Eigen::Matrix3d& inverse() const noexcept { return J_inverse_; }
  // Matrix entries J11 J22 J33 J12 J13 J23: the layout the generated kernels take.
  std::array<double, 6> packed() const noexcept;

 private:
  Eigen::Matrix3d J_;
  Eigen::Matrix3d J_inverse_;
};

}  // namespace etalon
