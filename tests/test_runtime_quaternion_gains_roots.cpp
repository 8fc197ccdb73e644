#define BOOST_TEST_MODULE runtime_quaternion_gains_roots
// Roots of (3.9) by (3.10)-(3.13): the residual of (3.9) itself, the eigenvalues of the 8×8 form of
// (1.11), the printed formulas read literally in the canonical axes, and every degenerate case.
#include "etalon/runtime/design/quaternion_roots.hpp"
#include "tests/test_runtime_quaternion_gains_support.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <iostream>
#include <limits>

using namespace etalon;
using namespace etalon::test;

namespace {

Eigen::Vector4d quat(double s, const Eigen::Vector3d& v) { return {s, v[0], v[1], v[2]}; }

// Largest distance between the roots' eigenvalues z_i0 ± i|z_iv| (each twice) and EigenSolver's.
double eigenvalue_mismatch(const QuaternionRoots& r, const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  const auto ours = characteristic_eigenvalues(r);
  std::vector<std::complex<double>> mine(ours.begin(), ours.end());
  std::vector<std::complex<double>> ref = sorted_eigenvalues(reference_system(p, q));
  // Greedy matching: each reference eigenvalue takes the nearest unused one of ours.
  double worst = 0;
  for (const auto& e : ref) {
    auto best = mine.begin();
    for (auto it = mine.begin(); it != mine.end(); ++it)
      if (std::abs(*it - e) < std::abs(*best - e)) best = it;
    worst = std::max(worst, std::abs(*best - e));
    mine.erase(best);
  }
  return worst;
}

// Rotate the gains' vector parts by R (an automorphism: the roots rotate with them).
Eigen::Vector4d rotated(const Eigen::Matrix3d& R, const Eigen::Vector4d& x) {
  return quat(x[0], R * x.tail<3>());
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_gains_roots_satisfy_3_9_and_match_the_8x8_eigenvalues) {
  std::mt19937_64 rng(20020301);
  double worst_residual = 0, worst_eigen = 0;
  int n = 0;
  for (; n < 2000; ++n) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -3, 3), q = uniform_quaternion(rng, -3, 3);
    const QuaternionRoots r = quaternion_roots(p, q);
    BOOST_TEST(r.structure == RootStructure::distinct);
    BOOST_TEST(r.r > 0.0);
    // z1 carries the + sign of (3.10): z10 − z20 = 2 r^{1/2}.
    BOOST_TEST(std::abs(r.z1[0] - r.z2[0] - 2.0 * std::sqrt(r.r)) <= 1e-12 * (1 + std::sqrt(r.r)));
    worst_residual = std::max(worst_residual, r.residual);
    // The residual is recomputed here with Eigen's product, not the runtime's.
    for (const Eigen::Vector4d& z : {r.z1, r.z2}) {
      const double scale = z.squaredNorm() + p.norm() * z.norm() + q.norm();
      const double res = (hamilton(z, z) + hamilton(p, z) + q).norm() / scale;
      BOOST_TEST(res <= 1e-14);
    }
    const double mismatch = eigenvalue_mismatch(r, p, q) / (1.0 + r.z1.norm() + r.z2.norm());
    worst_eigen = std::max(worst_eigen, mismatch);
  }
  std::cout << "roots of (3.9) at " << n << " random gain pairs: max relative residual " << worst_residual
            << ", max eigenvalue mismatch vs EigenSolver of the 8x8 " << worst_eigen << "\n";
  BOOST_TEST(worst_residual <= 1e-14);
  BOOST_TEST(worst_eigen <= 1e-12);
}

BOOST_AUTO_TEST_CASE(canonical_frame_puts_p_on_i1_and_q_in_the_i1_i2_plane) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 2), q = uniform_quaternion(rng, -2, 2);
    const CanonicalFrame f = canonical_frame(p.tail<3>(), q.tail<3>());
    BOOST_TEST((f.rotation * f.rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    BOOST_TEST(std::abs(f.rotation.determinant() - 1.0) < 1e-14);
    BOOST_TEST((f.rotation * p.tail<3>() - Eigen::Vector3d(f.a, 0, 0)).norm() < 1e-14);
    BOOST_TEST((f.rotation * q.tail<3>() - Eigen::Vector3d(f.c, f.b, 0)).norm() < 1e-14);
    BOOST_TEST(f.a >= 0.0);
    BOOST_TEST(f.b >= 0.0);
    // (3.13) as printed.
    const double a = p.tail<3>().norm(), c = p.tail<3>().dot(q.tail<3>()) / a;
    BOOST_TEST(std::abs(f.a - a) < 1e-14);
    BOOST_TEST(std::abs(f.c - c) < 1e-13);
    BOOST_TEST(std::abs(f.b - std::sqrt(q.tail<3>().squaredNorm() - c * c)) < 1e-7);  // printed form cancels
  }
  // p_v = 0: q_v goes on i1.
  CanonicalFrame f = canonical_frame(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 3, 4));
  BOOST_TEST(f.a == 0.0);
  BOOST_TEST(f.c == 5.0);
  BOOST_TEST(f.b == 0.0);
  BOOST_TEST((f.rotation * Eigen::Vector3d(0, 3, 4) - Eigen::Vector3d(5, 0, 0)).norm() < 1e-15);
  // q_v ∥ p_v: b = 0 and the frame is still a proper rotation.
  f = canonical_frame(Eigen::Vector3d(1, 2, 2), Eigen::Vector3d(-2, -4, -4));
  BOOST_TEST(f.a == 3.0);
  BOOST_TEST(std::abs(f.c + 6.0) < 1e-15);
  BOOST_TEST(f.b == 0.0);
  BOOST_TEST(std::abs(f.rotation.determinant() - 1.0) < 1e-14);
  // Both zero: identity.
  f = canonical_frame(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  BOOST_TEST(f.rotation.isIdentity(0.0));
}

BOOST_AUTO_TEST_CASE(printed_3_10_to_3_13_read_literally_give_the_roots) {
  // In the canonical axes the print is evaluated verbatim: r from (3.11) by bisection here (not the
  // runtime's Newton), then (3.10) with its own z_i1 expression.
  std::mt19937_64 rng(11);
  for (int i = 0; i < 300; ++i) {
    const double p0 = std::uniform_real_distribution<double>(-2, 2)(rng);
    const double q0 = std::uniform_real_distribution<double>(-2, 2)(rng);
    const double a = std::uniform_real_distribution<double>(0.1, 2)(rng);
    const double b = std::uniform_real_distribution<double>(0.1, 2)(rng);
    const double c = std::uniform_real_distribution<double>(-2, 2)(rng);
    const double a1 = q0 + 0.25 * (a * a - p0 * p0), a2 = std::pow(c - 0.5 * p0 * a, 2);  // (3.12)
    const auto f = [&](double r) {                                                          // (3.11)
      return 16 * r * r * r + 4 * (4 * a1 + a * a) * r * r + 4 * (a1 * a * a - b * b - a2) * r - a2 * a * a;
    };
    BOOST_TEST(f(0.0) < 0.0);  // (3.14) holds for these a, c almost surely
    double lo = 0, hi = 1;
    while (f(hi) <= 0) hi *= 2;
    for (int k = 0; k < 200; ++k) (f(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    const double r = 0.5 * (lo + hi), sr = std::sqrt(r);
    const Eigen::Vector4d p(p0, a, 0, 0), q(q0, c, b, 0);
    const QuaternionRoots got = quaternion_roots(p, q);
    BOOST_TEST(std::abs(got.r - r) <= 1e-13 * (1 + r));
    for (int s : {1, -1}) {
      const double u = s * sr;
      const Eigen::Vector4d printed(u - p0 / 2, -((u - p0 / 2) * a + c) / (2 * u),
                                    -2 * u * b / (4 * r + a * a), a * b / (4 * r + a * a));
      const Eigen::Vector4d& z = s > 0 ? got.z1 : got.z2;
      BOOST_TEST((z - printed).norm() <= 1e-11 * (1 + printed.norm()));
    }
  }
}

BOOST_AUTO_TEST_CASE(roots_rotate_with_the_gains) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 2), q = uniform_quaternion(rng, -2, 2);
    const Eigen::Matrix3d R = random_rotation(rng);
    const QuaternionRoots r0 = quaternion_roots(p, q), r1 = quaternion_roots(rotated(R, p), rotated(R, q));
    BOOST_TEST((rotated(R, r0.z1) - r1.z1).norm() < 1e-12);
    BOOST_TEST((rotated(R, r0.z2) - r1.z2).norm() < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(degenerate_cases_where_3_14_fails) {
  const Eigen::Matrix3d R = random_rotation(*std::make_unique<std::mt19937_64>(5));
  const auto check = [&](const Eigen::Vector4d& p, const Eigen::Vector4d& q, RootStructure expected,
                         const char* what) {
    for (bool rotate : {false, true}) {
      const Eigen::Vector4d pp = rotate ? rotated(R, p) : p, qq = rotate ? rotated(R, q) : q;
      const QuaternionRoots r = quaternion_roots(pp, qq);
      BOOST_TEST_CONTEXT(what << (rotate ? " (rotated)" : "")) {
        if (!rotate) BOOST_TEST(r.structure == expected);
        BOOST_TEST(r.residual <= 1e-15);
        // A fourfold eigenvalue (repeated root) is defective in the 8×8: EigenSolver resolves it
        // only to O(eps^{1/2}); double ones (distinct roots) to rounding.
        const double tol = expected == RootStructure::repeated ? 1e-7 : 1e-13;
        const double m = eigenvalue_mismatch(r, pp, qq);
        std::cout << what << (rotate ? " (rotated)" : "") << ": residual " << r.residual
                  << ", eigenvalue mismatch " << m << "\n";
        BOOST_TEST(m <= tol);
      }
    }
  };
  // p_v = 0, q_v ≠ 0: two distinct roots although a = 0 violates (3.14).
  check({1.5, 0, 0, 0}, {2.0, 0.3, -0.4, 1.2}, RootStructure::distinct, "p_v = 0");
  {
    const QuaternionRoots r = quaternion_roots({1.5, 0, 0, 0}, {2.0, 0.3, -0.4, 1.2});
    BOOST_TEST((r.z1 - r.z2).norm() > 0.5);
  }
  // Real p, q: two real roots, one repeated root (p0² = 4 q0), or a sphere (p0² < 4 q0).
  check({3, 0, 0, 0}, {2, 0, 0, 0}, RootStructure::distinct, "real, p0² > 4q0");
  BOOST_TEST((quaternion_roots({3, 0, 0, 0}, {2, 0, 0, 0}).z1 - Eigen::Vector4d(-1, 0, 0, 0)).norm() < 1e-15);
  BOOST_TEST((quaternion_roots({3, 0, 0, 0}, {2, 0, 0, 0}).z2 - Eigen::Vector4d(-2, 0, 0, 0)).norm() < 1e-15);
  check({2, 0, 0, 0}, {1, 0, 0, 0}, RootStructure::repeated, "real, p0² = 4q0");
  check({1, 0, 0, 0}, {1, 0, 0, 0}, RootStructure::sphere, "real, p0² < 4q0");
  {
    // Every −p0/2 + l n is a root on the sphere.
    const Eigen::Vector4d p(1, 0, 0, 0), q(1, 0, 0, 0);
    const QuaternionRoots r = quaternion_roots(p, q);
    const double l = r.z1.tail<3>().norm();
    const Eigen::Vector4d z(-0.5, l * 0.6, 0, l * 0.8);
    BOOST_TEST(characteristic_residual(z, p, q) < 1e-15);
  }
  // q_v ∥ p_v with c ≠ p0 a/2: (3.14) holds, b = 0.
  check({1, 0.5, 0, 0}, {2, 1.5, 0, 0}, RootStructure::distinct, "q_v parallel to p_v");
  // c = p0 a/2 (d = 0), a ≠ 0. With a = 2, p0 = 1: c = 1, a1 = q0 + 3/4, δ = a1 − (b/a)².
  check({1, 2, 0, 0}, {1, 1, 1, 0}, RootStructure::distinct, "d = 0, delta > 0 (equal scalar parts)");
  {
    const QuaternionRoots r = quaternion_roots({1, 2, 0, 0}, {1, 1, 1, 0});
    BOOST_TEST(r.z1[0] == r.z2[0]);  // both −p0/2
    BOOST_TEST(r.r == 0.0);
  }
  check({1, 2, 0, 0}, {-2, 1, 1, 0}, RootStructure::distinct, "d = 0, delta < 0");
  BOOST_TEST(quaternion_roots({1, 2, 0, 0}, {-2, 1, 1, 0}).r > 0.0);
  // δ = 0: q0 = (b/a)² − 3/4 = 1/4 − 3/4 with b = 1, a = 2 → the repeated root −1/2 − i1 + i3/2.
  check({1, 2, 0, 0}, {-0.5, 1, 1, 0}, RootStructure::repeated, "d = 0, delta = 0");
  BOOST_TEST((quaternion_roots({1, 2, 0, 0}, {-0.5, 1, 1, 0}).z1 - Eigen::Vector4d(-0.5, -1, 0, 0.5)).norm() == 0.0);
  // Zero gains: the repeated root 0.
  check({0, 0, 0, 0}, {0, 0, 0, 0}, RootStructure::repeated, "p = q = 0");
}

BOOST_AUTO_TEST_CASE(near_the_3_14_boundary_the_roots_stay_accurate) {
  // d = c − p0 a/2 → 0 with δ > 0: r ~ d² is tiny and the roots approach the d = 0 pair.
  for (double d : {1e-2, 1e-5, 1e-8, 1e-12}) {
    const Eigen::Vector4d p(1, 2, 0, 0), q(1, 1 + d, 1, 0);
    const QuaternionRoots r = quaternion_roots(p, q);
    BOOST_TEST(r.residual <= 1e-15);
    BOOST_TEST(r.r > 0.0);
    // The two roots are the 8×8 form's eigenvalues, not one root twice.
    QuaternionRoots twice = r;
    twice.z2 = r.z1;
    const double m = eigenvalue_mismatch(r, p, q), m_twice = eigenvalue_mismatch(twice, p, q);
    std::cout << "near (3.14), d = " << d << ": eigenvalue mismatch " << m << " (one root twice: " << m_twice
              << ")\n";
    BOOST_TEST(m <= 1e-14);      // measured up to 2.7e-15
    BOOST_TEST(m_twice > 0.1);   // measured 1.73: the comparison can fail
  }
}

BOOST_AUTO_TEST_CASE(bad_inputs_name_the_value) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  require_throw_naming([&] { quaternion_roots({1, nan, 0, 0}, {1, 0, 0, 0}); }, {"p", "nan"});
  require_throw_naming([&] { quaternion_roots({1, 0, 0, 0}, {1, 0, inf, 0}); }, {"q", "inf"});
  require_throw_naming([&] { quaternion_roots({1, 1e200, 0, 0}, {1, 0, 1e200, 0}); }, {"too large", "(3.11)"});
}
