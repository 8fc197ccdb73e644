#include "runtime/flight/inertia_tensor.hpp"

#include "runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>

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
  const Eigen::Matrix3d symmetric = 0.5 * (J + J.transpose());
  const Eigen::Vector3d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(symmetric, Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (!(eigenvalues.minCoeff() > 0))
    throw std::invalid_argument("inertia tensor J must be positive definite, got eigenvalues " +
                                format_vector(eigenvalues));
  return symmetric;
}

}  // namespace

InertiaTensor::InertiaTensor(const Eigen::Matrix3d& J)
    : J_(validated(J)), J_inverse_(J_.inverse()) {}

std::array<double, 6> InertiaTensor::packed() const noexcept {
  return {J_(0, 0), J_(1, 1), J_(2, 2), J_(0, 1), J_(0, 2), J_(1, 2)};
}

}  // namespace etalon
