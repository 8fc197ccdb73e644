#define BOOST_TEST_MODULE runtime_quaternion
#include "etalon/runtime/flight/quaternion.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <limits>

using namespace etalon;
using etalon::test::require_throw_naming;

BOOST_AUTO_TEST_CASE(layout_is_scalar_first) {
  const Eigen::Quaterniond q(0.1, 0.2, 0.3, 0.4);  // Eigen's (w, x, y, z) constructor
  const Eigen::Vector4d v = to_vector4(q);
  BOOST_TEST(v[0] == 0.1);
  BOOST_TEST(v[1] == 0.2);
  BOOST_TEST(v[2] == 0.3);
  BOOST_TEST(v[3] == 0.4);
  double a[4];
  to_array(q, a);
  BOOST_TEST(a[0] == 0.1);
  BOOST_TEST(a[3] == 0.4);
  BOOST_TEST(to_vector4(from_array(a)) == v);
  BOOST_TEST(to_vector4(from_vector4(v)) == v);
  BOOST_TEST(to_vector4(make_quaternion(0.5, {1, 2, 3})) == Eigen::Vector4d(0.5, 1, 2, 3));
  BOOST_TEST(to_vector4(pure({1, 2, 3})) == Eigen::Vector4d(0, 1, 2, 3));
}

BOOST_AUTO_TEST_CASE(eigen_product_is_the_hamilton_product_of_math_md) {
  // a∘b = a0 b0 − a_v·b_v + a0 b_v + b0 a_v + a_v × b_v, written out here independently.
  const Eigen::Vector4d a(0.3, -1.2, 0.7, 2.0), b(-0.4, 0.5, 1.1, -0.9);
  const Eigen::Vector3d av = a.tail<3>(), bv = b.tail<3>();
  Eigen::Vector4d expected;
  expected[0] = a[0] * b[0] - av.dot(bv);
  expected.tail<3>() = a[0] * bv + b[0] * av + av.cross(bv);
  const Eigen::Vector4d got = to_vector4(from_vector4(a) * from_vector4(b));
  BOOST_TEST((got - expected).norm() < 1e-15);
  // i1∘i2 = i3
  BOOST_TEST(to_vector4(pure({1, 0, 0}) * pure({0, 1, 0})) == Eigen::Vector4d(0, 0, 0, 1));
}

BOOST_AUTO_TEST_CASE(rotation_increment_solves_the_kinematics_for_a_held_rate) {
  const Eigen::Vector3d omega(0.4, -1.3, 2.2);
  const double dt = 0.37;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -1, 2).normalized()));
  // Classical RK4 on 2 q̇ = q∘ω with many small steps as the independent reference.
  Eigen::Vector4d q = to_vector4(q0);
  const int n = 2000;
  const double h = dt / n;
  auto f = [&](const Eigen::Vector4d& x) -> Eigen::Vector4d {
    return 0.5 * to_vector4(from_vector4(x) * pure(omega));
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector4d k1 = f(q), k2 = f(q + 0.5 * h * k1), k3 = f(q + 0.5 * h * k2),
                          k4 = f(q + h * k3);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Vector4d exact = to_vector4(q0 * rotation_increment(omega, dt));
  BOOST_TEST((exact - q).norm() < 1e-13);
  BOOST_TEST(std::abs(exact.norm() - 1.0) < 1e-15);
  // Small rates take the series branch: continuous with the closed form across it.
  const Eigen::Vector3d tiny = Eigen::Vector3d(1, 2, -2) * (1e-4 / 3);  // |ω dt / 2| = 0.5e-4·dt
  const Eigen::Vector3d above = tiny * (2.0001e-4 / 1e-4);
  for (const Eigen::Vector3d& w : {tiny, above}) {
    const double x = 0.5 * w.norm();
    const Eigen::Vector4d closed(std::cos(x), 0, 0, 0);
    Eigen::Vector4d ref = closed;
    ref.tail<3>() = std::sin(x) / x * 0.5 * w;
    BOOST_TEST((to_vector4(rotation_increment(w, 1.0)) - ref).norm() < 1e-17);
  }
  BOOST_TEST(to_vector4(rotation_increment(Eigen::Vector3d::Zero(), 1.0)) ==
             Eigen::Vector4d(1, 0, 0, 0));
}

BOOST_AUTO_TEST_CASE(bad_quaternions_are_named) {
  require_throw_naming([] { require_unit(Eigen::Quaterniond(1.0, 0.0, 0.0, 1e-4), "lambda"); },
                       {"lambda", "unit", "1.000000005"});
  require_throw_naming([] { require_unit(Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0), "lambda_p"); },
                       {"lambda_p", "(2, 0, 0, 0)"});
  require_throw_naming(
      [] { require_unit(Eigen::Quaterniond(std::nan(""), 0.0, 0.0, 0.0), "lambda0"); },
      {"lambda0", "finite", "nan"});
  // Within the 1e-9 tolerance: accepted.
  BOOST_CHECK_NO_THROW(require_unit(Eigen::Quaterniond(1.0 + 5e-10, 0, 0, 0), "lambda"));
  require_throw_naming(
      [] { rotation_increment({0, std::numeric_limits<double>::infinity(), 0}, 0.1); },
      {"omega", "inf"});
}

namespace {

// 2 q̇ = q∘ω(t), ω linear from wa to wb over [0, dt], by 2000 RK4 steps: the reference.
Eigen::Quaterniond fine_increment(const Eigen::Vector3d& wa, const Eigen::Vector3d& wb, double dt) {
  Eigen::Vector4d q(1, 0, 0, 0);
  const int n = 2000;
  const double h = dt / n;
  auto f = [&](double t, const Eigen::Vector4d& y) {
    const Eigen::Vector3d w = wa + (wb - wa) * (t / dt);
    return Eigen::Vector4d(0.5 * etalon::quaternion_product(y, Eigen::Vector4d(0, w.x(), w.y(), w.z())));
  };
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const Eigen::Vector4d k1 = f(t, q), k2 = f(t + h / 2, q + h / 2 * k1), k3 = f(t + h / 2, q + h / 2 * k2),
                          k4 = f(t + h, q + h * k3);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return etalon::from_vector4(q);
}

double distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return (a.coeffs() - b.coeffs()).norm();
}

}  // namespace

BOOST_AUTO_TEST_CASE(coning_increment_is_third_order_per_step_and_its_sign_matters) {
  // Per step the coning increment's error for a linearly varying rate is O(dt⁴) (ratio 16 when dt
  // halves); the same formula with the coning term's sign flipped, or without it, is O(dt³)
  // (ratio 8): the test tells the right sign from the wrong one.
  const Eigen::Vector3d wa(0.9, -0.4, 0.3), wb(-0.2, 0.8, 0.5);
  auto mutant = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double dt, double sign) {
    return etalon::rotation_increment((a + b) * dt / 2 + sign * dt * dt / 12 * a.cross(b), 1.0);
  };
  double prev = 0, prev_flipped = 0, prev_none = 0;
  for (double dt : {0.4, 0.2, 0.1}) {
    const Eigen::Vector3d b = wa + (wb - wa) * dt;  // the same rate slope for every dt
    const Eigen::Quaterniond ref = fine_increment(wa, b, dt);
    const double e = distance(etalon::coning_increment(wa, b, dt, dt), ref);
    const double e_flipped = distance(mutant(wa, b, dt, -1), ref);
    const double e_none = distance(mutant(wa, b, dt, 0), ref);
    BOOST_TEST(distance(mutant(wa, b, dt, +1), etalon::coning_increment(wa, b, dt, dt)) < 1e-15);
    BOOST_TEST_MESSAGE("dt " << dt << ": coning " << e << ", flipped " << e_flipped << ", none " << e_none);
    if (prev > 0) {
      BOOST_TEST(prev / e > 12.0);
      BOOST_TEST(prev_flipped / e_flipped < 10.0);
      BOOST_TEST(prev_none / e_none < 10.0);
    }
    prev = e, prev_flipped = e_flipped, prev_none = e_none;
  }
  // At a fraction τ of the interval it is the increment of the same rate over [0, τ].
  const double dt = 0.2, tau = 0.05;
  const Eigen::Vector3d b = wa + (wb - wa) * dt;
  BOOST_TEST(distance(etalon::coning_increment(wa, b, dt, tau),
                      etalon::coning_increment(wa, wa + (b - wa) * (tau / dt), tau, tau)) < 1e-14);
}

BOOST_AUTO_TEST_CASE(hemisphere_and_normalization_within_the_tolerance) {
  const Eigen::Quaterniond ref = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  const Eigen::Quaterniond q = Eigen::Quaterniond(-0.5, 0.5, 0.5, -0.5);
  BOOST_TEST(q.dot(ref) < 0);
  const Eigen::Quaterniond h = etalon::in_hemisphere_of(q, ref);
  BOOST_TEST(h.dot(ref) > 0);
  BOOST_TEST((h.coeffs() + q.coeffs()).norm() == 0.0);
  BOOST_TEST((etalon::in_hemisphere_of(ref, ref).coeffs() - ref.coeffs()).norm() == 0.0);
  const Eigen::Quaterniond within(ref.coeffs() * (1 + 0.9 * etalon::unit_quaternion_tolerance));
  BOOST_TEST(std::abs(etalon::normalized_unit(within, "q").norm() - 1) < 1e-15);
  const Eigen::Quaterniond beyond(ref.coeffs() * (1 + 2 * etalon::unit_quaternion_tolerance));
  BOOST_CHECK_THROW(etalon::normalized_unit(beyond, "q"), std::invalid_argument);
}
