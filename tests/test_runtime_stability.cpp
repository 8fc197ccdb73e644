#define BOOST_TEST_MODULE runtime_stability
// The three stability tests of sec. 3.2 against the eigenvalues of the 8×8 first-order form of (1.11).
#include "etalon/runtime/design/stability.hpp"
#include "tests/test_runtime_quaternion_gains_support.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <iostream>
#include <limits>

using namespace etalon;
using namespace etalon::test;

namespace {

// Characteristic polynomial of an n×n matrix by Faddeev–LeVerrier: det(sE − A) = Σ c_k s^k, c_n = 1.
Eigen::VectorXd characteristic_polynomial(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 1);
  c[n] = 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    M = A * M + c[n - k + 1] * Eigen::MatrixXd::Identity(n, n);
    c[n - k] = -(A * M).trace() / double(k);
  }
  return c;
}

// Hurwitz matrix of a monic polynomial a_n s^n + … + a_0 (coefficients highest first) and its
// leading principal minors, built generically — not the quartic's closed-form determinants.
std::vector<double> hurwitz_minors(const std::vector<double>& a_high_first) {
  const int n = int(a_high_first.size()) - 1;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int k = 2 * (j + 1) - (i + 1);  // H_ij = a_{2j−i} in the 1-based convention
      if (k >= 0 && k <= n) H(i, j) = a_high_first[k];
    }
  std::vector<double> minors;
  for (int k = 1; k <= n; ++k) minors.push_back(H.topLeftCorner(k, k).determinant());
  return minors;
}

}  // namespace

BOOST_AUTO_TEST_CASE(runtime_matrices_are_the_independent_ones) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 2), q = uniform_quaternion(rng, -2, 2);
    BOOST_TEST((left_product_matrix(p) - left_matrix_by_columns(p)).norm() == 0.0);  // (1.13) as typed
    BOOST_TEST((first_order_matrix(p, q) - reference_system(p, q)).norm() == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(the_octic_is_the_square_of_the_printed_quartic_numerically) {
  // Numerical companion of the GiNaC proof: the 8×8's characteristic polynomial (Faddeev–LeVerrier)
  // equals [s⁴ + k3 s³ + k2 s² + k1 s + k0]².
  std::mt19937_64 rng(2);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 2), q = uniform_quaternion(rng, -2, 2);
    const Eigen::VectorXd c = characteristic_polynomial(reference_system(p, q));
    const CharacteristicQuartic k = characteristic_quartic(p, q);
    const std::array<double, 5> f{k.k0, k.k1, k.k2, k.k3, 1.0};  // lowest first
    Eigen::VectorXd sq = Eigen::VectorXd::Zero(9);
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b) sq[a + b] += f[a] * f[b];
    worst = std::max(worst, (c - sq).cwiseAbs().maxCoeff() / sq.cwiseAbs().maxCoeff());
  }
  std::cout << "det(sE - A) vs the squared quartic at 500 random pairs: max relative difference " << worst << "\n";
  BOOST_TEST(worst <= 1e-13);
}

BOOST_AUTO_TEST_CASE(printed_routh_hurwitz_conditions_are_the_hurwitz_minors_of_the_quartic) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 3), q = uniform_quaternion(rng, -2, 3);
    const CharacteristicQuartic k = characteristic_quartic(p, q);
    const std::vector<double> m = hurwitz_minors({1.0, k.k3, k.k2, k.k1, k.k0});
    const HurwitzDeterminants h = hurwitz_determinants(k);
    const double s = 1 + std::abs(h.d3) + std::abs(h.d4);
    BOOST_TEST(std::abs(m[0] - h.d1) <= 1e-13 * s);
    BOOST_TEST(std::abs(m[1] - h.d2) <= 1e-13 * s);
    BOOST_TEST(std::abs(m[2] - h.d3) <= 1e-12 * s);
    BOOST_TEST(std::abs(m[3] - h.d4) <= 1e-12 * s);
    // The printed expressions, typed from the paper (p∘q + q∘p = 2 p·q, ‖x‖ = Σ x_i²).
    const double pq2 = 2 * p.dot(q), pp = p.squaredNorm(), qq = q.squaredNorm(), p0 = p[0], q0 = q[0];
    BOOST_TEST(std::abs(2 * p0 * (2 * q0 + pp) - pq2 - h.d2) <= 1e-13 * s);
    BOOST_TEST(std::abs(2 * p0 * (2 * q0 + pp) * pq2 - 4 * p0 * p0 * qq - pq2 * pq2 - h.d3) <= 1e-12 * s);
    // The unprinted D4 = ‖q‖ D3 > 0 follows from the printed three.
    if (h.d1 > 0 && h.d2 > 0 && h.d3 > 0) BOOST_TEST(h.d4 > 0);
  }
  // q = 0: D3 = 0, so the printed conditions already reject the marginal loop (a zero eigenvalue).
  const Eigen::Vector4d p(2, 0.1, 0.2, 0.3), q = Eigen::Vector4d::Zero();
  BOOST_TEST(!stability_tests(p, q).routh_hurwitz);
  BOOST_TEST(std::abs(max_real_part(reference_system(p, q))) < 1e-15);
}

BOOST_AUTO_TEST_CASE(all_three_tests_against_the_8x8_eigenvalues_at_ten_thousand_pairs) {
  // Near-marginal pairs (|max Re λ| below the margin) are excluded and counted: the verdicts of all
  // tests and of EigenSolver there are decided by rounding.
  constexpr double margin = 1e-6;
  std::mt19937_64 rng(20020302);
  int sampled = 0, excluded = 0, stable = 0, unstable = 0;
  int roots_disagree = 0, rh_disagree = 0, s315_on_unstable = 0, s315_on_stable = 0, s315_missed = 0;
  // Half the pairs uniform, half with components ±10^U(−2, 1): gains spread over three decades.
  std::uniform_real_distribution<double> decade(-2, 1), sign(-1, 1);
  const auto spread = [&] {
    Eigen::Vector4d x;
    for (int i = 0; i < 4; ++i) x[i] = std::copysign(std::pow(10.0, decade(rng)), sign(rng) + (i == 0 ? 0.6 : 0));
    return x;
  };
  for (; sampled < 12000; ++sampled) {
    const bool uniform = sampled % 2 == 0;
    const Eigen::Vector4d p = uniform ? uniform_quaternion(rng, -1, 3) : spread();
    const Eigen::Vector4d q = uniform ? uniform_quaternion(rng, -2, 3) : spread();
    const double re = max_real_part(reference_system(p, q));
    if (std::abs(re) < margin) {
      ++excluded;
      continue;
    }
    const bool eig_stable = re < 0;
    (eig_stable ? stable : unstable) += 1;
    const StabilityVerdict v = stability_tests(p, q);
    roots_disagree += v.roots != eig_stable;
    rh_disagree += v.routh_hurwitz != eig_stable;
    if (v.sufficient_3_15) (eig_stable ? s315_on_stable : s315_on_unstable) += 1;
    if (eig_stable && !v.sufficient_3_15) ++s315_missed;
  }
  std::cout << "stability at " << sampled << " random pairs (margin " << margin << " on max Re lambda): "
            << excluded << " excluded as near-marginal, " << stable << " stable, " << unstable
            << " unstable by the 8x8 eigenvalues\n"
            << "  roots test z_i0 < 0 disagrees " << roots_disagree << " times; printed Routh-Hurwitz disagrees "
            << rh_disagree << " times\n"
            << "  (3.15) holds for " << s315_on_stable << " stable and " << s315_on_unstable
            << " unstable pairs; misses " << s315_missed << " stable pairs\n";
  BOOST_TEST(sampled - excluded >= 10000);
  BOOST_TEST(stable > 2000);
  BOOST_TEST(unstable > 2000);
  BOOST_TEST(roots_disagree == 0);
  BOOST_TEST(rh_disagree == 0);
  BOOST_TEST(s315_on_unstable == 0);
  // Derived in stability.cpp: with the single positive root of (3.11), (3.15) is also necessary.
  BOOST_TEST(s315_missed == 0);
}

BOOST_AUTO_TEST_CASE(degenerate_gains_get_the_right_verdicts) {
  struct Case {
    Eigen::Vector4d p, q;
    bool stable;
  };
  for (const Case& c : {Case{{1.5, 0, 0, 0}, {2.0, 0.3, -0.4, 1.2}, true},   // p_v = 0
                        Case{{0.2, 0, 0, 0}, {2.0, 0.3, -0.4, 1.2}, false},  // p_v = 0, q_v too strong
                        Case{{1, 0, 0, 0}, {1, 0, 0, 0}, true},              // sphere of roots
                        Case{{1, 0, 0, 0}, {-1, 0, 0, 0}, false},            // real, q0 < 0
                        Case{{1, 2, 0, 0}, {1, 1, 1, 0}, true},              // d = 0, equal z_i0 = −1/2
                        Case{{-1, 2, 0, 0}, {1, -1, 1, 0}, false},           // d = 0, z_i0 = 1/2
                        Case{{1, 2, 0, 0}, {-2, 1, 1, 0}, false},            // d = 0, δ < 0: r > p0²/4
                        Case{{1, 2, 0, 0}, {-0.5, 1, 1, 0}, true}}) {        // repeated root
    const StabilityVerdict v = stability_tests(c.p, c.q);
    const double re = max_real_part(reference_system(c.p, c.q));
    BOOST_TEST_CONTEXT("p = " << c.p.transpose() << ", q = " << c.q.transpose() << ", max Re " << re) {
      BOOST_TEST((re < 0) == c.stable);
      BOOST_TEST(v.roots == c.stable);
      BOOST_TEST(v.routh_hurwitz == c.stable);
      BOOST_TEST(v.sufficient_3_15 == c.stable);
    }
  }
}

BOOST_AUTO_TEST_CASE(sufficient_3_15_is_f_at_p0_squared_over_4) {
  // In the canonical axes (3.15) is the cubic (3.11) at r = p0²/4; the runtime's frame-free form
  // must equal the printed one there.
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector4d g = uniform_quaternion(rng, -2, 2);
    const double p0 = g[0], q0 = g[1], a = std::abs(g[2]) + 0.1, c = g[3];
    const double b = std::uniform_real_distribution<double>(0, 2)(rng);
    const double printed = q0 * std::pow(p0, 4) + a * c * std::pow(p0, 3) + (a * a * q0 - b * b - c * c) * p0 * p0 +
                           a * a * a * c * p0 - a * a * c * c;
    const double a1 = q0 + 0.25 * (a * a - p0 * p0), a2 = std::pow(c - 0.5 * p0 * a, 2), r = p0 * p0 / 4;
    const double f = 16 * r * r * r + 4 * (4 * a1 + a * a) * r * r + 4 * (a1 * a * a - b * b - a2) * r - a2 * a * a;
    const double lhs = sufficient_3_15_lhs({p0, a, 0, 0}, {q0, c, b, 0});
    const double s = 1 + std::abs(printed);
    BOOST_TEST(std::abs(lhs - printed) <= 1e-12 * s);
    BOOST_TEST(std::abs(f - printed) <= 1e-12 * s);
  }
}

BOOST_AUTO_TEST_CASE(bad_inputs_name_the_value) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  require_throw_naming([&] { stability_tests({nan, 0, 0, 0}, {1, 0, 0, 0}); }, {"p", "nan"});
  require_throw_naming([&] { stability_tests({1, 0, 0, 0}, {1, 0, INFINITY, 0}); }, {"q", "inf"});
  require_throw_naming([&] { first_order_matrix({1, 0, 0, 0}, {1, nan, 0, 0}); }, {"q", "nan"});
}
