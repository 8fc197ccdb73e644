#define BOOST_TEST_MODULE runtime_quaternion
#include "runtime/flight/quaternion.hpp"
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
