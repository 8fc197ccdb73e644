#define BOOST_TEST_MODULE runtime_quaternion_gains_transient
// The exact transient with quaternion gains — (3.8) and the one-root form for merged roots — against
// the matrix exponential of the 8×8 first-order form of (1.11), built from Eigen's quaternion product.
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/quaternion_transient.hpp"
#include "tests/test_runtime_quaternion_gains_support.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <iostream>
#include <limits>

using namespace etalon;
using namespace etalon::test;

namespace {

// max over t of |(μ, μ̇) − e^{At}(μ(0), μ̇(0))|∞ / max(|x(0)|∞, |x(t)|∞): relative to the state's size.
double deviation_from_expm(const QuaternionTransient& tr, const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                           const Eigen::Vector4d& mu0, const Eigen::Vector4d& mu_dot0,
                           std::initializer_list<double> times) {
  const Matrix8d A = reference_system(p, q);
  Vector8d x0;
  x0 << mu0, mu_dot0;
  double worst = 0;
  for (double t : times) {
    const Vector8d ref = expm_state(A, mu0, mu_dot0, t);
    Vector8d got;
    got << tr.mu(t), tr.mu_dot(t);
    const double scale = std::max(x0.cwiseAbs().maxCoeff(), ref.cwiseAbs().maxCoeff());
    worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / scale);
    // μ̈ from (1.7) against the lower half of A x(t).
    const Eigen::Vector4d acc_ref = (A * ref).tail<4>();
    const double acc_scale = std::max(scale, acc_ref.cwiseAbs().maxCoeff());
    worst = std::max(worst, (tr.mu_ddot(t) - acc_ref).cwiseAbs().maxCoeff() / acc_scale);
  }
  return worst;
}

Eigen::Vector4d rotated(const Eigen::Matrix3d& R, const Eigen::Vector4d& x) {
  Eigen::Vector4d y = x;
  y.tail<3>() = R * x.tail<3>();
  return y;
}

const Eigen::Vector4d kMu0(-0.9, 0.3, -0.25, 0.2);
const Eigen::Vector4d kMuDot0(0.15, -0.4, 0.6, 0.05);

}  // namespace

BOOST_AUTO_TEST_CASE(random_gains_and_states_match_the_matrix_exponential) {
  std::mt19937_64 rng(1002);
  const int pairs = 1500;
  double worst = 0, worst_stable = 0;
  int general = 0, stable = 0;
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -1, 3), q = uniform_quaternion(rng, -2, 3);
    const Eigen::Vector4d mu0 = uniform_quaternion(rng, -2, 1), mu_dot0 = uniform_quaternion(rng, -2, 2);
    const QuaternionTransient tr(p, q, mu0, mu_dot0);
    general += tr.uses_general_solution();
    const double dev = deviation_from_expm(tr, p, q, mu0, mu_dot0, {0.0, 0.37, 1.3, 2.9});
    worst = std::max(worst, dev);
    if (tr.roots().z1[0] < 0 && tr.roots().z2[0] < 0) {
      ++stable;
      worst_stable = std::max(worst_stable, deviation_from_expm(tr, p, q, mu0, mu_dot0, {6.0, 15.0}));
    }
  }
  std::cout << "quaternion transient vs 8x8 expm at " << pairs << " random gain pairs and states ("
            << general << " by (3.8), " << pairs - general << " by the one-root form): max relative deviation "
            << worst << " for t <= 2.9 s; " << stable << " stable pairs also at t = 6, 15 s: " << worst_stable
            << "\n";
  BOOST_TEST(general == pairs);  // random pairs have well-separated roots
  BOOST_TEST(worst <= 1e-11);
  BOOST_TEST(worst_stable <= 1e-11);
}

BOOST_AUTO_TEST_CASE(general_solution_3_8_meets_its_initial_values) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector4d p = uniform_quaternion(rng, -2, 2), q = uniform_quaternion(rng, -2, 2);
    const QuaternionTransient tr(p, q, kMu0, kMuDot0);
    BOOST_TEST(tr.uses_general_solution());
    const Eigen::Vector4d &z1 = tr.roots().z1, &z2 = tr.roots().z2;
    // μ(0) = c1 + c2, μ̇(0) = z1∘c1 + z2∘c2 — the printed c1, c2 solve exactly this.
    BOOST_TEST((tr.c1() + tr.c2() - kMu0).norm() < 1e-13);
    BOOST_TEST((hamilton(z1, tr.c1()) + hamilton(z2, tr.c2()) - kMuDot0).norm() < 1e-13);
    BOOST_TEST((tr.mu(0.0) - kMu0).norm() < 1e-13);
    BOOST_TEST((tr.mu_dot(0.0) - kMuDot0).norm() < 1e-13);
  }
}

BOOST_AUTO_TEST_CASE(repeated_roots_take_the_one_root_form) {
  // Exactly repeated: d = 0 and δ = 0 (z = −1/2 − i1 + i3/2), and the real critical case.
  std::mt19937_64 rng(17);
  const Eigen::Matrix3d R = random_rotation(rng);
  struct Case {
    Eigen::Vector4d p, q;
    const char* what;
  };
  for (const Case& c : {Case{{1, 2, 0, 0}, {-0.5, 1, 1, 0}, "d = 0, delta = 0"},
                        Case{{2, 0, 0, 0}, {1, 0, 0, 0}, "real critical p0^2 = 4 q0"},
                        Case{{-1, 2, 0, 0}, {-0.5, -1, 1, 0}, "repeated, unstable (p0 < 0)"}}) {
    for (bool rotate : {false, true}) {
      const Eigen::Vector4d p = rotate ? rotated(R, c.p) : c.p, q = rotate ? rotated(R, c.q) : c.q;
      const QuaternionTransient tr(p, q, kMu0, kMuDot0);
      const double dev = deviation_from_expm(tr, p, q, kMu0, kMuDot0, {0.0, 0.5, 2.0, 7.0, 20.0});
      std::cout << c.what << (rotate ? " (rotated)" : "") << ": roots " << to_string(tr.roots().structure)
                << ", one-root form, max relative deviation from expm " << dev << "\n";
      BOOST_TEST_CONTEXT(c.what << (rotate ? " (rotated)" : "")) {
        BOOST_TEST(!tr.uses_general_solution());
        if (!rotate) BOOST_TEST(tr.roots().structure == RootStructure::repeated);
        BOOST_TEST(dev <= 1e-12);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(nearly_merged_roots_on_both_sides_of_the_switch) {
  // q0 = −1/2 + ε from the repeated case: δ = ε, roots −a/2 ± ε^{1/2} in i1 (ε > 0), or ±r^{1/2}
  // in the scalar part (ε < 0). Both forms must match expm where each one is used.
  double worst_general = 0, worst_one_root = 0;
  for (double eps : {1e-1, 1e-3, 1e-5, 1e-6, 1e-7, 1e-9, 1e-12, 1e-15, -1e-15, -1e-9, -1e-6, -1e-3}) {
    const Eigen::Vector4d p(1, 2, 0, 0), q(-0.5 + eps, 1, 1, 0);
    const QuaternionTransient tr(p, q, kMu0, kMuDot0);
    const double dev = deviation_from_expm(tr, p, q, kMu0, kMuDot0, {0.5, 3.0, 12.0});
    std::cout << "eps " << eps << ": |z1 - z2| = " << (tr.roots().z1 - tr.roots().z2).norm()
              << (tr.uses_general_solution() ? " (3.8)" : " one-root") << ", deviation " << dev << "\n";
    (tr.uses_general_solution() ? worst_general : worst_one_root) =
        std::max(tr.uses_general_solution() ? worst_general : worst_one_root, dev);
  }
  BOOST_TEST(worst_general <= 1e-11);
  BOOST_TEST(worst_one_root <= 1e-11);
  BOOST_TEST(worst_general > 0.0);   // both branches were exercised
  BOOST_TEST(worst_one_root > 0.0);
}

BOOST_AUTO_TEST_CASE(degenerate_gains_match_the_matrix_exponential) {
  std::mt19937_64 rng(19);
  const Eigen::Matrix3d R = random_rotation(rng);
  const std::array<std::pair<Eigen::Vector4d, Eigen::Vector4d>, 6> cases{{
      {{1.5, 0, 0, 0}, {2.0, 0.3, -0.4, 1.2}},  // p_v = 0
      {{1, 0, 0, 0}, {1, 0, 0, 0}},             // sphere of roots
      {{3, 0, 0, 0}, {2, 0, 0, 0}},             // real overdamped
      {{1, 0.5, 0, 0}, {2, 1.5, 0, 0}},         // q_v ∥ p_v
      {{1, 2, 0, 0}, {1, 1, 1, 0}},             // d = 0, equal scalar parts
      {{1, 2, 0, 0}, {-2, 1, 1, 0}},            // d = 0, δ < 0
  }};
  for (const auto& [p0, q0] : cases)
    for (bool rotate : {false, true}) {
      const Eigen::Vector4d p = rotate ? rotated(R, p0) : p0, q = rotate ? rotated(R, q0) : q0;
      const QuaternionTransient tr(p, q, kMu0, kMuDot0);
      BOOST_TEST(deviation_from_expm(tr, p, q, kMu0, kMuDot0, {0.5, 3.0, 9.0}) <= 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(scalar_gains_reproduce_3_1_to_3_7) {
  // The existing scalar-gain transient (3.2), (3.4), (3.6) is an independent implementation.
  for (const auto& [p0, q0] : {std::pair{1.0, 1.0}, std::pair{2.0, 1.0}, std::pair{3.0, 1.0}}) {
    const QuaternionTransient tr({p0, 0, 0, 0}, {q0, 0, 0, 0}, kMu0, kMuDot0);
    const ScalarTransient sc(ScalarGains(p0, q0), kMu0, kMuDot0);
    for (double t : {0.0, 0.4, 2.0, 9.0}) {
      BOOST_TEST((tr.mu(t) - sc.mu(t)).norm() < 1e-14);
      BOOST_TEST((tr.mu_dot(t) - sc.mu_dot(t)).norm() < 1e-14);
    }
  }
}

BOOST_AUTO_TEST_CASE(quaternion_exponential_is_the_exponential) {
  // e^{zt} against the 4×4 matrix exponential of m(z) t acting on 1.
  std::mt19937_64 rng(23);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector4d z = uniform_quaternion(rng, -2, 2);
    const Eigen::Matrix4d M = left_matrix_by_columns(z) * 1.7;
    const Eigen::Vector4d ref = M.exp().col(0);
    BOOST_TEST((quaternion_exp(z, 1.7) - ref).norm() <= 1e-13 * ref.norm());
  }
  BOOST_TEST((quaternion_exp({0.3, 0, 0, 0}, 2.0) - Eigen::Vector4d(std::exp(0.6), 0, 0, 0)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(bad_inputs_name_the_value) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector4d p(1, 0.2, 0, 0), q(1, 0, 0.3, 0);
  require_throw_naming([&] { QuaternionTransient(p, q, {nan, 0, 0, 0}, kMuDot0); }, {"mu0", "nan"});
  require_throw_naming([&] { QuaternionTransient(p, q, kMu0, {0, 0, 0, -INFINITY}); }, {"mu_dot0", "-inf"});
  require_throw_naming([&] { QuaternionTransient({1, nan, 0, 0}, q, kMu0, kMuDot0); }, {"p", "nan"});
  const QuaternionTransient tr(p, q, kMu0, kMuDot0);
  require_throw_naming([&] { tr.mu(nan); }, {"t", "nan"});
}
