// Unstable and marginal quaternion gains are refused where gains are made (LawGains::quaternion),
// for (1.3) μ̈ + p∘μ̇ + q∘μ = 0 and (1.4) μ̈ + μ̇∘p + μ∘q = 0 alike: the two 8×8 forms have one
// spectrum (reference_form.hpp), shown here from products built independently of the library.
#define BOOST_TEST_MODULE runtime_quaternion_gains_refused
#include "etalon/runtime/design/stability.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include "test_runtime_support.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <random>

using namespace etalon;
using test::require_throw_naming;

namespace {

using Matrix8 = Eigen::Matrix<double, 8, 8>;

Eigen::Quaterniond quat(const Eigen::Vector4d& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector4d vec(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// y ↦ x∘y (left) or y∘x (right) as a matrix, column by column from Eigen's quaternion product.
Eigen::Matrix4d product_matrix(const Eigen::Vector4d& x, bool right) {
  Eigen::Matrix4d m;
  for (int j = 0; j < 4; ++j) {
    const Eigen::Quaterniond e = quat(Eigen::Vector4d::Unit(j));
    m.col(j) = vec(right ? e * quat(x) : quat(x) * e);
  }
  return m;
}

Matrix8 first_order(const Eigen::Vector4d& p, const Eigen::Vector4d& q, bool right) {
  Matrix8 A = Matrix8::Zero();
  A.topRightCorner<4, 4>().setIdentity();
  A.bottomLeftCorner<4, 4>() = -product_matrix(q, right);
  A.bottomRightCorner<4, 4>() = -product_matrix(p, right);
  return A;
}

Eigen::Matrix<std::complex<double>, 8, 1> eigenvalues(const Matrix8& A) {
  return Eigen::EigenSolver<Matrix8>(A, false).eigenvalues();
}

double max_real(const Matrix8& A) { return eigenvalues(A).real().maxCoeff(); }

// The largest distance from an eigenvalue of a to the nearest of b, relative to 1 + |eigenvalue|.
double spectrum_distance(const Matrix8& a, const Matrix8& b) {
  const auto ea = eigenvalues(a), eb = eigenvalues(b);
  double worst = 0;
  for (int i = 0; i < 8; ++i) {
    double nearest = HUGE_VAL;
    for (int j = 0; j < 8; ++j) nearest = std::min(nearest, std::abs(ea[i] - eb[j]));
    worst = std::max(worst, nearest / (1 + std::abs(ea[i])));
  }
  return worst;
}

const Eigen::Vector4d kUnstableP(0.3, 0, 0, 0), kUnstableQ(0.25, 0, 0, 1.5);

std::vector<Law> quaternion_gain_laws() {
  return test::laws_with([](const Law& law) { return law.gain_structure() == GainStructure::quaternion; },
                         "with quaternion gains");
}

// A pair with a root z = (0, v) of z² + p∘z + q = 0 (3.9): an eigenvalue ±i|v| on the imaginary axis.
std::pair<Eigen::Vector4d, Eigen::Vector4d> marginal_pair(std::mt19937& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    Eigen::Vector4d p(std::abs(n(rng)) + 0.1, n(rng), n(rng), n(rng));
    const Eigen::Quaterniond z(0, n(rng), n(rng), n(rng));
    const Eigen::Vector4d q = -(vec(z * z) + vec(quat(p) * z));
    if (q[0] > 0) return {p, q};
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(left_and_right_products_give_one_spectrum) {
  // 2000 random pairs; measured worst distance 2.4e-15 (relative), asserted at 1e-14.
  std::mt19937 rng(16);
  std::normal_distribution<double> n;
  double worst = 0, forms_differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector4d p(n(rng), n(rng), n(rng), n(rng)), q(n(rng), n(rng), n(rng), n(rng));
    worst = std::max(worst, spectrum_distance(first_order(p, q, false), first_order(p, q, true)));
    forms_differ = std::max(forms_differ, (first_order(p, q, false) - first_order(p, q, true)).norm());
  }
  BOOST_TEST_MESSAGE("left vs right product forms: worst eigenvalue distance " << worst);
  BOOST_TEST(worst < 1e-14);
  BOOST_TEST(forms_differ > 1.0);  // the matrices themselves differ
  // The library's forms of the two laws are these matrices (so the law-free check covers both).
  const Eigen::Vector4d p(1.4, 0.3, -0.2, 0.5), q(1.1, -0.4, 0.6, 0.2);
  bool left = false, right = false;
  for (const Law& law : quaternion_gain_laws()) {
    const bool body = law.error_variable() == ErrorVariable::N_star;
    (body ? right : left) = true;
    const Matrix8 A = reference_form_system(law, LawGains::quaternion(p, q));
    BOOST_TEST((A - first_order(p, q, body)).norm() < 1e-15, test::label(law));
  }
  BOOST_TEST(left);
  BOOST_TEST(right);
}

BOOST_AUTO_TEST_CASE(unstable_quaternion_gains_are_refused_naming_p_q_and_the_eigenvalue) {
  const double re = max_real(first_order(kUnstableP, kUnstableQ, false));
  BOOST_TEST(re == 0.653011206895, boost::test_tools::tolerance(1e-11));
  BOOST_TEST(max_real(first_order(kUnstableP, kUnstableQ, true)) == re, boost::test_tools::tolerance(1e-13));
  BOOST_TEST(quaternion_gains_rightmost_eigenvalue(kUnstableP, kUnstableQ).real() == re,
             boost::test_tools::tolerance(1e-13));
  BOOST_TEST(!quaternion_gains_stable(kUnstableP, kUnstableQ));
  const std::initializer_list<std::string> naming{"p = (0.3, 0, 0, 0)", "q = (0.25, 0, 0, 1.5)",
                                                 "eigenvalue 0.6530112", "real part 0.6530112", ">= 0"};
  require_throw_naming([] { LawGains::quaternion(kUnstableP, kUnstableQ); }, naming);
  require_throw_naming([] { require_stable_quaternion_gains(kUnstableP, kUnstableQ); }, naming);
  // Growth, not decay: the refused pair is not a matter of rounding.
  BOOST_TEST(re > 0.6);
}

BOOST_AUTO_TEST_CASE(marginal_quaternion_gains_are_refused_at_any_scale) {
  // (s² + p0 s + q0)² + c² = 0 has the roots ±i√q0 when c = p0 √q0: p = σ(1, 0, 0, 0),
  // q = σ²(1, 0, 0, 1) and the same about a tilted axis; also 200 random pairs with a root (0, v).
  std::vector<std::pair<Eigen::Vector4d, Eigen::Vector4d>> pairs;
  for (double sigma : {1e-100, 1e-3, 1.0, 1e3, 1e6, 1e100}) {
    pairs.emplace_back(Eigen::Vector4d(sigma, 0, 0, 0), sigma * sigma * Eigen::Vector4d(1, 0, 0, 1));
    pairs.emplace_back(Eigen::Vector4d(sigma, 0, 0, 0), sigma * sigma * Eigen::Vector4d(1, 0.6, 0, 0.8));
  }
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) pairs.push_back(marginal_pair(rng));
  double worst = 0;
  for (const auto& [p, q] : pairs) {
    const std::complex<double> z = quaternion_gains_rightmost_eigenvalue(p, q);
    worst = std::max(worst, std::abs(z.real()) / std::abs(z));
    BOOST_TEST(!quaternion_gains_stable(p, q), "p = " << format_vector(p) << ", q = " << format_vector(q));
    require_throw_naming([&] { LawGains::quaternion(p, q); },
                         {"p = " + format_vector(p), "q = " + format_vector(q), "eigenvalue", "real part"});
  }
  // On the imaginary axis to rounding (measured 3.2e-15 relative, asserted at 2e-14).
  BOOST_TEST_MESSAGE("marginal pairs: worst |Re z| / |z| of the rightmost eigenvalue " << worst);
  BOOST_TEST(worst < 2e-14);
  // Either side of the boundary, 1e-6 away: stable accepted, unstable refused.
  BOOST_TEST(quaternion_gains_stable({1, 0, 0, 0}, {1, 0, 0, 1 - 1e-6}));
  BOOST_CHECK_NO_THROW(LawGains::quaternion({1, 0, 0, 0}, {1, 0, 0, 1 - 1e-6}));
  BOOST_TEST(!quaternion_gains_stable({1, 0, 0, 0}, {1, 0, 0, 1 + 1e-6}));
  // The margin is relative: a slow but stable pair (eigenvalue ≈ −1e-14) is accepted.
  BOOST_CHECK_NO_THROW(LawGains::quaternion({1, 0, 0, 0}, {1e-14, 0, 0, 0}));
}

BOOST_AUTO_TEST_CASE(the_refusal_agrees_with_the_roots_of_3_9) {
  // 20000 random pairs with p0, q0 > 0 against the design library's own verdict (roots z_i0 < 0 by
  // (3.10)-(3.13)), away from the boundary (|Re| > 1e-6 of the rightmost eigenvalue).
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  int stable = 0, unstable = 0, disagree = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector4d p(std::abs(n(rng)), n(rng), n(rng), n(rng)), q(std::abs(n(rng)), n(rng), n(rng), n(rng));
    const double re = max_real(first_order(p, q, false));
    if (std::abs(re) < 1e-6) continue;
    const bool accepted = quaternion_gains_stable(p, q);
    bool constructed = true;
    try {
      (void)LawGains::quaternion(p, q);
    } catch (const std::invalid_argument&) {
      constructed = false;
    }
    disagree += accepted != (re < 0) || accepted != stability_tests(p, q).roots || accepted != constructed;
    (accepted ? stable : unstable) += 1;
  }
  BOOST_TEST_MESSAGE("random pairs: " << stable << " stable, " << unstable << " unstable, " << disagree << " disagree");
  BOOST_TEST(disagree == 0);
  BOOST_TEST(stable > 1000);
  BOOST_TEST(unstable > 1000);
}

BOOST_AUTO_TEST_CASE(stable_quaternion_gains_still_fly_and_a_refusal_leaves_the_controller_as_it_was) {
  const InertiaTensor J(Eigen::Matrix3d(Eigen::Vector3d(3, 4, 5).asDiagonal()));
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond lambda0(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, -1).normalized()));
  const Eigen::Vector4d p(1.4, 0.3, -0.2, 0.5), q(1.1, -0.4, 0.6, 0.2);
  BOOST_TEST(quaternion_gains_rightmost_eigenvalue(p, q).real() < -0.1);
  for (const Law& law : quaternion_gain_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = LawGains::quaternion(p, q);
      BOOST_CHECK_NO_THROW(require_stable_gains(law, gains));
      OnboardController c(law, gains, J, lambda0);
      Eigen::Vector3d omega(0.02, -0.01, 0.03);
      for (int k = 0; k < 5; ++k) c.update(0.01, omega, rest.at(0.01 * k), Eigen::Vector3d::Zero());
      const OnboardController before = c;
      require_throw_naming([&] { c = OnboardController(law, LawGains::quaternion(kUnstableP, kUnstableQ), J, lambda0); },
                           {"p = (0.3, 0, 0, 0)", "q = (0.25, 0, 0, 1.5)", "eigenvalue"});
      BOOST_TEST((c.lambda().coeffs() == before.lambda().coeffs()));
      BOOST_TEST((c.states() == before.states()));
      BOOST_TEST((c.previous_rate() == before.previous_rate()));
      OnboardController twin = before;
      const Eigen::Vector3d u = c.update(0.01, omega, rest.at(0.05), Eigen::Vector3d::Zero());
      const Eigen::Vector3d v = twin.update(0.01, omega, rest.at(0.05), Eigen::Vector3d::Zero());
      BOOST_TEST((u == v));
      BOOST_TEST(u.norm() > 0);
      BOOST_TEST((c.lambda().coeffs() == twin.lambda().coeffs()));
    }
  }
}
