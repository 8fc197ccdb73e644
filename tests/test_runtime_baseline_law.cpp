#define BOOST_TEST_MODULE runtime_baseline_law
// The classical baselines (runtime/flight/baseline_law.hpp) against torques worked by hand at fixed
// states, the shadow-set switch, the hysteresis, and the classic failure they are known for: near
// 180° a small measurement noise makes the memoryless quaternion PD switch sign again and again,
// which the hysteretic law does not (Mayhew, Sanfelice, Teel 2011). The loop is held-torque at 100 Hz
// with the plant of runtime/simulation/plant_step.hpp.
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

constexpr double kPi = 3.14159265358979323846;
const InertiaTensor kJ(Eigen::Vector3d(2, 3, 4).asDiagonal().toDenseMatrix());
const ProgramSample kRest{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

Eigen::Quaterniond about_x(double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180, Eigen::Vector3d::UnitX())); }

}  // namespace

BOOST_AUTO_TEST_CASE(torques_at_fixed_states_are_the_hand_computed_ones) {
  // ζ = 0.5, ω_n = 1: k = 2, c = 1 (quaternion), K = 4, P = 1 (MRP). λ: 90° about x, ω = (0.1, 0.2, 0),
  // J = diag(2, 3, 4): ω × Jω = (0, 0, 0.02); q_v = (√2/2, 0, 0), σ = (tan 22.5°, 0, 0).
  const Eigen::Vector3d w(0.1, 0.2, 0);
  BaselineLaw pd(BaselineKind::quaternion_pd, 0.5, 1.0, kJ);
  const Eigen::Vector3d U = pd.torque(about_x(90), w, kRest, Eigen::Vector3d::Zero());
  const double qx = std::sqrt(0.5);
  BOOST_TEST((U - Eigen::Vector3d(-2 * (2 * qx + 0.1), -3 * 0.2, 0.02)).norm() < 1e-14);
  BaselineLaw mrp(BaselineKind::mrp_pd, 0.5, 1.0, kJ);
  const Eigen::Vector3d V = mrp.torque(about_x(90), w, kRest, Eigen::Vector3d(0.5, 0, 0));
  BOOST_TEST((V - Eigen::Vector3d(-2 * (4 * std::tan(kPi / 8) + 0.1) - 0.5, -0.6, 0.02)).norm() < 1e-14);
  BOOST_TEST(pd.position_gain() == 2.0);
  BOOST_TEST(mrp.position_gain() == 4.0);
  require_throw_naming<std::invalid_argument>([] { BaselineLaw(BaselineKind::mrp_pd, 0, 1, kJ); }, {"zeta"});
  require_throw_naming<std::invalid_argument>(
      [&] { pd.torque(Eigen::Quaterniond(2, 0, 0, 0), w, kRest, Eigen::Vector3d::Zero()); }, {"lambda"});
}

BOOST_AUTO_TEST_CASE(the_shadow_set_and_the_memoryless_sign_turn_the_short_way) {
  // 190° about x is 170° the other way: σ = tan(47.5°) > 1 switches to the shadow set
  // −q_v/(1 − q0), |σ_s| = tan(42.5°), and both memoryless laws push +x (the short way).
  BaselineLaw mrp(BaselineKind::mrp_pd, 1.0, 1.0, kJ);
  const Eigen::Vector3d U = mrp.torque(about_x(190), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(mrp.last_sign() == -1);
  BOOST_TEST(std::abs(U[0] - 2 * 4 * std::tan(42.5 * kPi / 180)) < 1e-12);
  BaselineLaw pd(BaselineKind::quaternion_pd, 1.0, 1.0, kJ);
  const Eigen::Vector3d P = pd.torque(about_x(190), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(pd.last_sign() == -1);
  BOOST_TEST(P[0] > 0);
  mrp.torque(about_x(170), Eigen::Vector3d::Zero(), kRest, Eigen::Vector3d::Zero());
  BOOST_TEST(mrp.last_sign() == 1);
}

BOOST_AUTO_TEST_CASE(the_hysteresis_switches_only_beyond_its_width) {
  BaselineLaw h(BaselineKind::hysteretic_quaternion_pd, 1.0, 1.0, kJ, 0.2);
  auto at_q0 = [](double q0) { return Eigen::Quaterniond(q0, std::sqrt(1 - q0 * q0), 0, 0); };
  const Eigen::Vector3d w = Eigen::Vector3d::Zero();
  h.torque(at_q0(0.1), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == 1);
  h.torque(at_q0(-0.1), w, kRest, w);  // h q0 = −0.1 > −0.2: kept (the long way, by design)
  BOOST_TEST(h.hysteresis_state() == 1);
  h.torque(at_q0(-0.3), w, kRest, w);  // beyond the width: switched
  BOOST_TEST(h.hysteresis_state() == -1);
  h.torque(at_q0(0.1), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == -1);
  h.torque(at_q0(0.3), w, kRest, w);
  BOOST_TEST(h.hysteresis_state() == 1);
}

BOOST_AUTO_TEST_CASE(noise_near_180_deg_chatters_the_memoryless_switch_not_the_hysteretic_one) {
  // From 179.5° at rest, attitude measured with 0.02 rad of noise per axis at 100 Hz, 1 s, slow
  // gains (ω_n = 0.2): q0 starts at 0.0044 with noise of about 0.01. Count the sign switches.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -1).normalized();
  auto switches = [&](BaselineKind kind) {
    BaselineLaw law(kind, 1.0, 0.2, kJ, 0.2);
    const Eigen::Quaterniond l0(Eigen::AngleAxisd(179.5 * kPi / 180, axis));
    PlantState x{l0.w(), l0.x(), l0.y(), l0.z(), 0, 0, 0};
    std::mt19937_64 engine(5);
    std::normal_distribution<double> noise(0.0, 0.02);
    const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
    int count = 0, last = 0;
    for (int k = 0; k < 100; ++k) {
      const Eigen::Quaterniond truth = Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
      const Eigen::Vector3d theta(noise(engine), noise(engine), noise(engine));
      const Eigen::Quaterniond measured = truth * rotation_increment(theta, 1.0);
      const Eigen::Vector3d U = law.torque(measured, Eigen::Vector3d(x[4], x[5], x[6]), kRest, Eigen::Vector3d::Zero());
      if (k > 0 && law.last_sign() != last) ++count;
      last = law.last_sign();
      propagate_plant(kJ, none, U, x, 0.01 * k, 0.01 * (k + 1), {});
    }
    return count;
  };
  const int memoryless = switches(BaselineKind::quaternion_pd);
  const int hysteretic = switches(BaselineKind::hysteretic_quaternion_pd);
  BOOST_TEST_MESSAGE("sign switches in the first second: memoryless " << memoryless << ", hysteretic " << hysteretic);
  BOOST_TEST(memoryless > 1);
  BOOST_TEST(hysteretic <= 1);
}
