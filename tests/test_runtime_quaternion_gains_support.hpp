#pragma once
// Independent references for the quaternion-gain suites: the 8×8 first-order form of (1.11) built
// from Eigen's own quaternion product (m(x) column j = x∘e_j, not the typed (1.13)), its matrix
// exponential and eigenvalues, and random gains.
#include "etalon/runtime/design/quaternion_roots.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <complex>
#include <ostream>
#include <random>
#include <vector>

namespace etalon {
// Boost.Test prints the enum through this (found by ADL).
inline std::ostream& boost_test_print_type(std::ostream& os, RootStructure s) { return os << to_string(s); }
}  // namespace etalon

namespace etalon::test {

using Matrix8d = Eigen::Matrix<double, 8, 8>;
using Vector8d = Eigen::Matrix<double, 8, 1>;

inline Eigen::Vector4d hamilton(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const Eigen::Quaterniond c = Eigen::Quaterniond(a[0], a[1], a[2], a[3]) *
                               Eigen::Quaterniond(b[0], b[1], b[2], b[3]);
  return {c.w(), c.x(), c.y(), c.z()};
}

inline Eigen::Matrix4d left_matrix_by_columns(const Eigen::Vector4d& x) {
  Eigen::Matrix4d m;
  for (int j = 0; j < 4; ++j) m.col(j) = hamilton(x, Eigen::Vector4d::Unit(j));
  return m;
}

// ẋ = A x, x = (μ, μ̇), from (1.11) μ̈ + m(p) μ̇ + m(q) μ = 0.
inline Matrix8d reference_system(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  Matrix8d A = Matrix8d::Zero();
  A.topRightCorner<4, 4>().setIdentity();
  A.bottomLeftCorner<4, 4>() = -left_matrix_by_columns(q);
  A.bottomRightCorner<4, 4>() = -left_matrix_by_columns(p);
  return A;
}

inline Vector8d expm_state(const Matrix8d& A, const Eigen::Vector4d& mu0,
                           const Eigen::Vector4d& mu_dot0, double t) {
  Vector8d x0;
  x0 << mu0, mu_dot0;
  const Matrix8d At = A * t;
  return At.exp() * x0;
}

inline std::vector<std::complex<double>> sorted_eigenvalues(const Matrix8d& A) {
  const Eigen::EigenSolver<Matrix8d> es(A, false);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + 8);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return ev;
}

inline double max_real_part(const Matrix8d& A) {
  const Eigen::EigenSolver<Matrix8d> es(A, false);
  return es.eigenvalues().real().maxCoeff();
}

inline Eigen::Vector4d uniform_quaternion(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng), u(rng)};
}

// A uniformly random proper rotation (from a normalized Gaussian quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

}  // namespace etalon::test
