#define BOOST_TEST_MODULE runtime_modal_design
// Gains from chosen roots / eigenvalues, checked by recomputing the roots with (3.10)-(3.13) and the
// eigenvalues with Eigen's EigenSolver.
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/design/quaternion_roots.hpp"
#include "tests/test_runtime_quaternion_gains_support.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <iostream>
#include <limits>

using namespace etalon;
using namespace etalon::test;

namespace {

using cd = std::complex<double>;

// Largest distance in a greedy nearest matching of two eigenvalue lists of equal length.
double match(std::vector<cd> got, const std::vector<cd>& want) {
  double worst = 0;
  for (const cd& w : want) {
    auto best = got.begin();
    for (auto it = got.begin(); it != got.end(); ++it)
      if (std::abs(*it - w) < std::abs(*best - w)) best = it;
    worst = std::max(worst, std::abs(*best - w));
    got.erase(best);
  }
  return worst;
}

std::vector<cd> eigenvalues6(const Eigen::Matrix<double, 6, 6>& A) {
  const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> es(A, false);
  return {es.eigenvalues().data(), es.eigenvalues().data() + 6};
}

// The two roots of λ² + p0 λ + q0.
EigenvaluePair quadratic_roots(double p0, double q0) {
  const cd s = std::sqrt(cd(0.25 * p0 * p0 - q0));
  return {-0.5 * p0 + s, -0.5 * p0 - s};
}

EigenvaluePair mode_of(const Eigen::Vector4d& z) {
  const double w = z.tail<3>().norm();
  return {cd(z[0], w), cd(z[0], -w)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(quaternion_gains_from_random_roots_have_exactly_those_roots) {
  std::mt19937_64 rng(31);
  double worst_roots = 0, worst_eigen = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d z1 = uniform_quaternion(rng, -3, 1), z2 = uniform_quaternion(rng, -3, 1);
    const QuaternionGainPair g = gains_from_roots(z1, z2);
    // Both chosen roots satisfy (3.9) for the designed p, q (Eigen's product here).
    for (const Eigen::Vector4d& z : {z1, z2}) {
      const double res = (hamilton(z, z) + hamilton(g.p, z) + g.q).norm() /
                         (z.squaredNorm() + g.p.norm() * z.norm() + g.q.norm());
      BOOST_TEST(res <= 1e-14);
    }
    // Recomputed by (3.10)-(3.13): z1 of the result is the root with the larger scalar part.
    const QuaternionRoots r = quaternion_roots(g.p, g.q);
    BOOST_TEST(r.structure == RootStructure::distinct);
    const Eigen::Vector4d &hi = z1[0] > z2[0] ? z1 : z2, &lo = z1[0] > z2[0] ? z2 : z1;
    const double scale = z1.norm() + z2.norm();
    worst_roots = std::max(worst_roots, std::max((r.z1 - hi).norm(), (r.z2 - lo).norm()) / scale);
    // The 8×8 eigenvalues are z_i0 ± i|z_iv| of the chosen roots, each twice.
    std::vector<cd> want;
    for (const Eigen::Vector4d& z : {z1, z2})
      for (int k = 0; k < 2; ++k) want.insert(want.end(), {mode_of(z).first, mode_of(z).second});
    worst_eigen = std::max(worst_eigen, match(sorted_eigenvalues(reference_system(g.p, g.q)), want) / scale);
  }
  std::cout << "gains from " << n << " random root pairs: max relative root error after (3.10)-(3.13) "
            << worst_roots << ", max relative 8x8 eigenvalue error " << worst_eigen << "\n";
  BOOST_TEST(worst_roots <= 1e-13);
  BOOST_TEST(worst_eigen <= 1e-13);
}

BOOST_AUTO_TEST_CASE(special_root_pairs) {
  // Real roots −1, −2: p = 3, q = 2.
  QuaternionGainPair g = gains_from_roots({-1, 0, 0, 0}, {-2, 0, 0, 0});
  BOOST_TEST((g.p - Eigen::Vector4d(3, 0, 0, 0)).norm() < 1e-15);
  BOOST_TEST((g.q - Eigen::Vector4d(2, 0, 0, 0)).norm() < 1e-15);
  // Equal scalar parts, different |z_v|: the d = 0 branch of the roots (z_i0 = −p0/2).
  const Eigen::Vector4d z1(-0.5, 0.3, -1.0, 0.2), z2(-0.5, 0.1, 0.4, 0.7);
  g = gains_from_roots(z1, z2);
  QuaternionRoots r = quaternion_roots(g.p, g.q);
  BOOST_TEST(std::min((r.z1 - z1).norm() + (r.z2 - z2).norm(), (r.z1 - z2).norm() + (r.z2 - z1).norm()) < 1e-12);
  // One real root, one not.
  g = gains_from_roots({-1.5, 0, 0, 0}, {-0.5, 1, 0.5, 0});
  r = quaternion_roots(g.p, g.q);
  BOOST_TEST((r.z1 - Eigen::Vector4d(-0.5, 1, 0.5, 0)).norm() < 1e-12);
  BOOST_TEST((r.z2 - Eigen::Vector4d(-1.5, 0, 0, 0)).norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(similar_or_bad_roots_are_refused) {
  require_throw_naming([] { gains_from_roots({-1, 0.3, 0, 0}, {-1, 0.3, 0, 0}); }, {"z1", "similar"});
  // Similar but distinct: −1 ± i1 would need p = 2, q = 2, whose roots are the whole sphere −1 + n.
  require_throw_naming([] { gains_from_roots({-1, 1, 0, 0}, {-1, 0, -0.6, 0.8}); }, {"similar", "sphere"});
  require_throw_naming([] { gains_from_roots({NAN, 0, 0, 0}, {-1, 0, 0, 0}); }, {"z1", "nan"});
  require_throw_naming([] { gains_from_roots({-1, 0, 0, 0}, {-1, INFINITY, 0, 0}); }, {"z2", "inf"});
}

BOOST_AUTO_TEST_CASE(diagonal_matrix_gains_place_three_axis_pairs) {
  const std::array<EigenvaluePair, 3> axes{EigenvaluePair{cd(-0.4, 1.3), cd(-0.4, -1.3)},
                                           EigenvaluePair{cd(-0.5, 0), cd(-2.5, 0)},
                                           EigenvaluePair{cd(-1.2, 0), cd(-1.2, 0)}};
  const MatrixGains g = diagonal_gains(axes);
  BOOST_TEST(g.p_v.isZero(0.0));
  BOOST_TEST(g.q_v.isZero(0.0));
  std::vector<cd> want;
  for (const auto& a : axes) want.insert(want.end(), {a.first, a.second});
  for (MatrixForm form : {MatrixForm::form_1_1, MatrixForm::form_1_2}) {
    const double err = match(eigenvalues6(first_order_matrix(g, form)), want);
    BOOST_TEST(err <= 1e-7);  // the repeated real pair −1.2 is defective: O(eps^{1/2})
  }
  // Without the defective pair the placement is exact to rounding.
  const MatrixGains h = diagonal_gains({axes[0], axes[1], EigenvaluePair{cd(-3, 0.5), cd(-3, -0.5)}});
  BOOST_TEST(match(eigenvalues6(first_order_matrix(h, MatrixForm::form_1_1)),
                   {axes[0].first, axes[0].second, axes[1].first, axes[1].second, cd(-3, 0.5), cd(-3, -0.5)}) <= 1e-14);
  // ζ, ωn per axis: λ = −ζ ωn ± i ωn (1 − ζ²)^{1/2}.
  const Eigen::Vector3d zeta(0.3, 0.7, 1.5), wn(2.0, 0.5, 1.0);
  const MatrixGains d = diagonal_gains_from_damping(zeta, wn);
  std::vector<cd> want_d;
  for (int k = 0; k < 3; ++k) {
    const cd s = std::sqrt(cd(zeta[k] * zeta[k] - 1.0)) * wn[k];
    want_d.insert(want_d.end(), {-zeta[k] * wn[k] + s, -zeta[k] * wn[k] - s});
  }
  BOOST_TEST(match(eigenvalues6(first_order_matrix(d, MatrixForm::form_1_1)), want_d) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(skew_matrix_gains_place_the_axial_pair_and_the_quaternion_modes) {
  // Realizable specifications from random quaternion gains: the axial pair solves λ² + p0 λ + q0,
  // the modes are z_i0 ± i|z_iv| of the roots of (3.9). The design must reproduce them in the 6×6
  // system of both (1.1) and (1.2).
  std::mt19937_64 rng(37);
  double worst = 0;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -1, 3), q = uniform_quaternion(rng, -1, 3);
    const QuaternionRoots r = quaternion_roots(p, q);
    const EigenvaluePair axial = quadratic_roots(p[0], q[0]), m1 = mode_of(r.z1), m2 = mode_of(r.z2);
    const MatrixGains g = skew_gains(axial, m1, m2);
    BOOST_TEST(std::abs(g.p_v.norm() - p.tail<3>().norm()) <= 1e-12);
    BOOST_TEST(std::abs(g.p_v.dot(g.q_v) - p.tail<3>().dot(q.tail<3>())) <= 1e-12);
    const std::vector<cd> want{axial.first, axial.second, m1.first, m1.second, m2.first, m2.second};
    for (MatrixForm form : {MatrixForm::form_1_1, MatrixForm::form_1_2})
      worst = std::max(worst, match(eigenvalues6(first_order_matrix(g, form)), want));
  }
  std::cout << "skew matrix gains from " << n << " specifications: max 6x6 eigenvalue error " << worst << "\n";
  BOOST_TEST(worst <= 1e-12);
}

BOOST_AUTO_TEST_CASE(unrealizable_specifications_are_refused) {
  const EigenvaluePair axial{cd(-1, 1), cd(-1, -1)};
  // Trace: sum(mode1) + sum(mode2) must be 2 sum(axial) = −4.
  require_throw_naming([&] { skew_gains(axial, {cd(-1, 2), cd(-1, -2)}, {cd(-2, 1), cd(-2, -1)}); },
                       {"sum(mode1) + sum(mode2) = -6", "-4"});
  // Trace right, but (p_v·q_v)² would exceed |p_v|²|q_v|².
  require_throw_naming([&] { skew_gains(axial, {cd(-0.5, 2), cd(-0.5, -2)}, {cd(-1.5, 0.5), cd(-1.5, -0.5)}); },
                       {"not realizable", "exceed"});
  require_throw_naming([&] { diagonal_gains({EigenvaluePair{cd(-1, 1), cd(-2, -1)}, EigenvaluePair{}, EigenvaluePair{}}); },
                       {"axis 1", "neither real nor a conjugate pair"});
  require_throw_naming([&] { diagonal_gains({EigenvaluePair{}, EigenvaluePair{cd(NAN, 0), cd(-1, 0)}, EigenvaluePair{}}); },
                       {"axis 2", "nan"});
  require_throw_naming([&] { diagonal_gains_from_damping({0.5, 0.5, 0.5}, {1, 0, 1}); }, {"omega_n[2]", "0"});
  require_throw_naming([&] { diagonal_gains_from_damping({0.5, NAN, 0.5}, {1, 1, 1}); }, {"zeta", "nan"});
}
