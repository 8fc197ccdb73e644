#pragma once
// What the two engines' suites (test_verify_simbody.cpp, test_verify_mujoco.cpp) test the body with:
// one non-diagonal inertia tensor, one attitude and rate, and Euler's equations solved for ω̇.
#include <Eigen/Dense>

namespace etalon::test {

inline Eigen::Matrix3d test_inertia() {
  Eigen::Matrix3d J;
  J << 12.0, -1.5, 0.8,
       -1.5, 9.0, -0.6,
        0.8, -0.6, 7.0;
  return J;
}

// ω̇ from J ω̇ + ω × J ω = U.
inline Eigen::Vector3d euler_rhs(const Eigen::Matrix3d& J, const Eigen::Vector3d& w, const Eigen::Vector3d& U) {
  return J.ldlt().solve(U - w.cross(J * w));
}

inline const Eigen::Quaterniond kLambda = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
inline const Eigen::Vector3d kOmega(0.4, -0.25, 0.6);

}  // namespace etalon::test
