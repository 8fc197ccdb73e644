#define BOOST_TEST_MODULE runtime_plant_truth
// Where the plant differs from the law's model (runtime/simulation/): the actuators' limits against
// their definitions, the gyro's and the attitude sensor's errors against the statistics they claim
// (sample moments over many readings), and the loops under them: a torque limit is what the plant
// gets, a plant tensor equal to the law's changes nothing, an unequal one moves the run off its
// exact transient.
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/actuator.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

BodyState slew_start() {
  const Eigen::Quaterniond l(Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 2, -1).normalized()));
  return {l, Eigen::Vector3d::Zero()};
}

ExternalTorque no_torque() {
  return [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
}

}  // namespace

BOOST_AUTO_TEST_CASE(actuator_limits_are_their_definitions) {
  bool sat = false;
  const Eigen::Vector3d u(3, -0.5, -4);
  ActuatorLimits box{ActuatorLimits::Kind::box, 1.0};
  BOOST_TEST((box.limit(u, sat) - Eigen::Vector3d(1, -0.5, -1)).norm() == 0.0);
  BOOST_TEST(sat);
  ActuatorLimits norm{ActuatorLimits::Kind::norm, 2.0};
  const Eigen::Vector3d n = norm.limit(u, sat);
  BOOST_TEST(std::abs(n.norm() - 2.0) < 1e-15);
  BOOST_TEST(n.normalized().dot(u.normalized()) > 1 - 1e-15);  // the direction kept
  BOOST_TEST(sat);
  BOOST_TEST((norm.limit(Eigen::Vector3d(0.1, 0, 0), sat) - Eigen::Vector3d(0.1, 0, 0)).norm() == 0.0);
  BOOST_TEST(!sat);
  ActuatorLimits rate{ActuatorLimits::Kind::none, INFINITY, 10.0};
  const Eigen::Vector3d held(0, 0, 0);
  const Eigen::Vector3d r = rate.limit(u, held, 0.01, sat);  // at most 0.1 N m per axis in 0.01 s
  BOOST_TEST((r - Eigen::Vector3d(0.1, -0.1, -0.1)).norm() < 1e-15);
  BOOST_TEST(sat);
  require_throw_naming<std::invalid_argument>([] { require_valid(ActuatorLimits{ActuatorLimits::Kind::box, 0.0}); },
                                              {"max_torque", "0"});
}

BOOST_AUTO_TEST_CASE(gyro_errors_have_the_statistics_they_claim) {
  GyroErrors e;
  e.noise_rad_s = 1e-3;
  e.bias = Eigen::Vector3d(2e-4, -1e-4, 0);
  e.scale_factor = Eigen::Vector3d(0.01, -0.02, 0.005);
  GyroSensor g(e, 11);
  const Eigen::Vector3d w(0.3, -0.2, 0.1);
  const int n = 20000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d m = g(0.01 * k, w);
    mean += m / n;
    sq += m.cwiseProduct(m) / n;
  }
  const Eigen::Vector3d expected = w + e.scale_factor.cwiseProduct(w) + e.bias;
  const Eigen::Vector3d sd = (sq - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST(std::abs(mean[i] - expected[i]) < 4 * e.noise_rad_s / std::sqrt(n));
    BOOST_TEST(std::abs(sd[i] / e.noise_rad_s - 1) < 0.03);
  }
  // Bias random walk: b(T) − b(0) has variance q² T per axis (2000 gyros, T = 100 s in 1-s steps).
  GyroErrors walk;
  walk.bias_walk = 1e-4;
  double var = 0;
  const int gyros = 2000;
  for (int j = 0; j < gyros; ++j) {
    GyroSensor s(walk, static_cast<std::uint64_t>(100 + j));
    for (int k = 0; k <= 100; ++k) s(k, Eigen::Vector3d::Zero());
    var += s.bias().squaredNorm() / (3.0 * gyros);
  }
  BOOST_TEST(std::abs(var / (walk.bias_walk * walk.bias_walk * 100) - 1) < 0.06);
  GyroErrors bad;
  bad.scale_factor = Eigen::Vector3d(-1, 0, 0);
  require_throw_naming<std::invalid_argument>([&] { GyroSensor(bad, 1); }, {"scale factor"});
}

BOOST_AUTO_TEST_CASE(attitude_sensor_noise_is_a_small_rotation_of_the_stated_size) {
  // θ with three independent N(0, σ²) components: E|θ|² = 3σ².
  const double sigma = 5e-5;
  AttitudeSensor s(sigma, 3);
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(1.0, Eigen::Vector3d(0, 1, 1).normalized()));
  double ms = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond m = s(k, truth);
    const double a = error_angle(m, truth);
    ms += a * a / n;
  }
  BOOST_TEST(std::abs(ms / (3 * sigma * sigma) - 1) < 0.03);
  require_throw_naming<std::invalid_argument>([] { AttitudeSensor(-1.0, 1); }, {"noise", "-1"});
}

BOOST_AUTO_TEST_CASE(the_plant_gets_the_limited_torque_and_its_own_body) {
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(Eigen::Quaterniond::Identity());
  LoopSetup exact{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), J};
  // A plant tensor equal to the law's is the law's model: the same samples.
  LoopSetup same = exact;
  same.plant.inertia = J;
  const auto a = simulate_closed_loop(exact, rest, no_torque(), slew_start(), 60, 1);
  const auto b = simulate_closed_loop(same, rest, no_torque(), slew_start(), 60, 1);
  for (std::size_t k = 0; k < a.size(); ++k) BOOST_TEST((a[k].mu - b[k].mu).norm() == 0.0);
  // A norm limit: every sample's delivered torque within it, some saturated, the run still converges.
  LoopSetup limited = exact;
  limited.plant.actuator = ActuatorLimits{ActuatorLimits::Kind::norm, 1.0};
  int saturated = 0;
  double last_phi = 0;
  fly_closed_loop(limited, rest, no_torque(), slew_start(), 120, [&](const LoopSample& s) {
    BOOST_TEST(s.torque.norm() <= 1.0 + 1e-12);
    saturated += s.saturated;
    last_phi = error_angle(s.lambda, Eigen::Quaterniond::Identity());
  });
  BOOST_TEST(saturated > 0);
  BOOST_TEST(last_phi < 1e-6);
  // A continuous law has no control steps for a rate limit.
  limited.plant.actuator.max_rate = 5;
  require_throw_naming<std::invalid_argument>(
      [&] { simulate_closed_loop(limited, rest, no_torque(), slew_start(), 10, 1); }, {"max_rate", "sampled"});
}
