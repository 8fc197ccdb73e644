#include "etalon/runtime/flight/inertia_tensor.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

Eigen::Matrix3d validated(const Eigen::Matrix3d& J) {
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> entries(J.data());
  if (!J.allFinite())
    throw std::invalid_argument("inertia tensor J must be finite, got entries (column-major) " +
                                format_vector(entries));
  const double scale = J.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!(std::abs(J(i, j) - J(j, i)) <= InertiaTensor::symmetry_tolerance * scale))
        throw std::invalid_argument(
            "inertia tensor J must be symmetric, got J" + std::to_string(i + 1) +
            std::to_string(j + 1) + " = " + format_number(J(i, j)) + " but J" +
            std::to_string(j + 1) + std::to_string(i + 1) + " = " + format_number(J(j, i)));
  return 0.5 * (J + J.transpose());
}

// The principal moments, ascending, checked against the bounds of the header.
Eigen::Vector3d checked_moments(const Eigen::Vector3d& I) {
  const std::string moments = " (principal moments " + format_vector(I) + ")";
  if (!(I[0] > 0))
    throw std::invalid_argument("inertia tensor J must be positive definite, got eigenvalues " +
                                format_vector(I));
  if (!(I[0] >= InertiaTensor::min_principal_moment && I[2] <= InertiaTensor::max_principal_moment))
    throw std::invalid_argument("inertia tensor J: principal moments must lie in [" +
                                format_number(InertiaTensor::min_principal_moment) + ", " +
                                format_number(InertiaTensor::max_principal_moment) + "], got " +
                                format_vector(I));
  if (!(I[0] + I[1] >= I[2] * (1 - InertiaTensor::triangle_tolerance)))
    throw std::invalid_argument(
        "inertia tensor J is no real body's: principal moments must satisfy I1 + I2 >= I3, got " +
        format_number(I[0]) + " + " + format_number(I[1]) + " < " + format_number(I[2]) + moments);
  const double condition = I[2] / I[0];
  if (!(condition <= InertiaTensor::max_condition_number))
    throw std::invalid_argument("inertia tensor J is ill-conditioned: I3 / I1 = " +
                                format_number(condition) + " exceeds " +
                                format_number(InertiaTensor::max_condition_number) + moments);
  return I;
}

}  // namespace

InertiaTensor::InertiaTensor(const Eigen::Matrix3d& J) : J_(validated(J)) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(J_);
  moments_ = checked_moments(eigen.eigenvalues());
  const Eigen::Matrix3d& V = eigen.eigenvectors();
  J_inverse_ = V * moments_.cwiseInverse().asDiagonal() * V.transpose();
}

}  // namespace etalon
