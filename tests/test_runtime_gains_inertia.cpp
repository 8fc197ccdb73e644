#define BOOST_TEST_MODULE runtime_gains_inertia
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"
#include "tests/test_runtime_support.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

using namespace etalon;
using etalon::test::require_throw_naming;

BOOST_AUTO_TEST_CASE(regimes_follow_p_squared_against_4q) {
  BOOST_TEST(ScalarGains(1.0, 1.0).regime() == Regime::underdamped);  // 1 < 4
  BOOST_TEST(ScalarGains(2.0, 1.0).regime() == Regime::critical);     // 4 = 4
  BOOST_TEST(ScalarGains(3.0, 1.0).regime() == Regime::overdamped);   // 9 > 4
  // p = 2√q rounds: still critical.
  BOOST_TEST(ScalarGains(2.0 * std::sqrt(2.0), 2.0).regime() == Regime::critical);
  BOOST_TEST(ScalarGains(2.0 * std::sqrt(0.37), 0.37).regime() == Regime::critical);
  // A relative gap of 1e-9 is far outside the 1e-12 band.
  BOOST_TEST(ScalarGains(2.0, 1.0 + 1e-9).regime() == Regime::underdamped);
  BOOST_TEST(ScalarGains(2.0, 1.0 - 1e-9).regime() == Regime::overdamped);
  BOOST_TEST(ScalarGains(2.0, 1.0 + 0.5e-12).regime() == Regime::critical);
  BOOST_TEST(std::string(to_string(Regime::underdamped)) == "underdamped");
  BOOST_TEST(std::string(to_string(Regime::critical)) == "critical");
  BOOST_TEST(std::string(to_string(Regime::overdamped)) == "overdamped");
}

BOOST_AUTO_TEST_CASE(law_gains_pack_in_the_generated_structs_order) {
  // What the generated kernels read: ScalarGainInputs (p0, q0), MatrixGainInputs (p0[3], p_v[3],
  // q0[3], q_v[3]), QuaternionGainInputs (p[4], q[4]), unpacked by the generated from().
  const LawGains s = ScalarGains(1.5, 0.25);  // implicit, as every scalar law takes it
  BOOST_TEST(s.structure() == GainStructure::scalar);
  BOOST_TEST(s.size() == generated::ScalarGainInputs::size);
  const auto sg = generated::ScalarGainInputs::from(s.packed());
  BOOST_TEST(sg.p0 == 1.5);
  BOOST_TEST(sg.q0 == 0.25);
  BOOST_TEST(s.scalar().p0() == 1.5);
  BOOST_TEST(s.scalar().q0() == 0.25);
  BOOST_TEST(s.scalar().regime() == Regime::overdamped);  // p0² = 2.25 > 4 q0 = 1

  const LawGains m = LawGains::matrix({1, 2, 3}, {-0.1, 0.2, -0.3}, {4, 5, 6}, {0.4, -0.5, 0.6});
  BOOST_TEST(m.structure() == GainStructure::matrix);
  BOOST_TEST(m.size() == generated::MatrixGainInputs::size);
  const auto mg = generated::MatrixGainInputs::from(m.packed());
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST(mg.p0[i] == 1.0 + i);
    BOOST_TEST(mg.q0[i] == 4.0 + i);
  }
  BOOST_TEST(mg.p_v[2] == -0.3);
  BOOST_TEST(mg.q_v[1] == -0.5);

  const LawGains q = LawGains::quaternion({1.2, 0.1, -0.2, 0.3}, {0.8, -0.4, 0.5, 0.6});
  BOOST_TEST(q.structure() == GainStructure::quaternion);
  BOOST_TEST(q.size() == generated::QuaternionGainInputs::size);
  const auto qg = generated::QuaternionGainInputs::from(q.packed());
  BOOST_TEST(qg.p[0] == 1.2);
  BOOST_TEST(qg.p[3] == 0.3);
  BOOST_TEST(qg.q[0] == 0.8);
  BOOST_TEST(qg.q[3] == 0.6);
  BOOST_TEST(q.describe() == "quaternion gains (1.2, 0.1, -0.2, 0.3, 0.8, -0.4, 0.5, 0.6)");
  BOOST_TEST(s.describe() == "scalar gains (1.5, 0.25)");
}

BOOST_AUTO_TEST_CASE(bad_law_gains_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  require_throw_naming([] { LawGains::matrix({1, 0, 1}, {0, 0, 0}, {1, 1, 1}, {0, 0, 0}); },
                       {"P0 diagonal", "0"});
  require_throw_naming([] { LawGains::matrix({1, 1, 1}, {0, 0, 0}, {1, -2, 1}, {0, 0, 0}); },
                       {"Q0 diagonal", "-2"});
  require_throw_naming([&] { LawGains::matrix({1, 1, 1}, {0, nan, 0}, {1, 1, 1}, {0, 0, 0}); },
                       {"p_v", "nan"});
  require_throw_naming([] { LawGains::quaternion({-1, 0, 0, 0}, {1, 0, 0, 0}); }, {"p0", "-1"});
  require_throw_naming([] { LawGains::quaternion({1, 0, 0, 0}, {0, 1, 0, 0}); }, {"q0", "0"});
  require_throw_naming([&] { LawGains::quaternion({1, 0, 0, 0}, {1, 0, HUGE_VAL, 0}); },
                       {"quaternion gain q", "inf"});
  require_throw_naming([] { LawGains::quaternion({1, 0, 0, 0}, {1, 0, 0, 0}).scalar(); },
                       {"scalar gains", "quaternion gains (1, 0, 0, 0, 1, 0, 0, 0)"});
}

BOOST_AUTO_TEST_CASE(bad_gains_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  require_throw_naming([] { ScalarGains(-1.0, 1.0); }, {"p0", "-1"});
  require_throw_naming([] { ScalarGains(0.0, 1.0); }, {"p0", "0"});
  require_throw_naming([] { ScalarGains(1.0, -2.5); }, {"q0", "-2.5"});
  require_throw_naming([] { ScalarGains(1.0, 0.0); }, {"q0", "0"});
  require_throw_naming([&] { ScalarGains(nan, 1.0); }, {"p0", "nan"});
  require_throw_naming([&] { ScalarGains(1.0, inf); }, {"q0", "inf"});
  require_throw_naming([] { ScalarGains(1e200, 1.0); }, {"p0", "1e+200"});
}

namespace {

Eigen::Matrix3d sample_inertia() {
  Eigen::Matrix3d J;
  J << 10.0, 0.5, -0.3,
        0.5, 8.0, 0.2,
       -0.3, 0.2, 6.0;
  return J;
}

}  // namespace

BOOST_AUTO_TEST_CASE(inertia_packs_in_kernel_order) {
  const InertiaTensor J(sample_inertia());
  const std::array<double, 6> p = J.packed();  // J11 J22 J33 J12 J13 J23
  BOOST_TEST(p[0] == 10.0);
  BOOST_TEST(p[1] == 8.0);
  BOOST_TEST(p[2] == 6.0);
  BOOST_TEST(p[3] == 0.5);
  BOOST_TEST(p[4] == -0.3);
  BOOST_TEST(p[5] == 0.2);
  BOOST_TEST((J.matrix() - sample_inertia()).norm() == 0.0);
  BOOST_TEST((J.matrix() * J.inverse() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(inertia_from_rotation_is_accepted_and_symmetric) {
  // R D Rᵀ is symmetric only up to rounding; the kept matrix is exactly symmetric.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d JD = R * Eigen::Vector3d(3.0, 5.0, 7.0).asDiagonal() * R.transpose();
  const InertiaTensor J(JD);
  BOOST_TEST((J.matrix() - J.matrix().transpose()).norm() == 0.0);
  BOOST_TEST((J.matrix() - JD).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(bad_inertia_is_named) {
  Eigen::Matrix3d asym = sample_inertia();
  asym(0, 1) = 0.7;
  require_throw_naming([&] { InertiaTensor{asym}; }, {"symmetric", "J12 = 0.7", "J21 = 0.5"});
  Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, -2.0, 3.0).asDiagonal();
  require_throw_naming([&] { InertiaTensor{indefinite}; }, {"positive definite", "-2"});
  Eigen::Matrix3d singular = Eigen::Vector3d(1.0, 0.0, 3.0).asDiagonal();
  require_throw_naming([&] { InertiaTensor{singular}; }, {"positive definite", "0"});
  Eigen::Matrix3d with_nan = sample_inertia();
  with_nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  require_throw_naming([&] { InertiaTensor{with_nan}; }, {"finite", "nan"});
}
