#define BOOST_TEST_MODULE runtime_loop_divergence
// A simulated loop that leaves the finite numbers raises LoopDivergence naming the state and the
// time (runtime/simulation/loop_divergence.hpp), never a sample that is not finite, in both the
// continuous and the sampled loop, for every law.
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/loop_divergence.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace etalon;

namespace {

const ScalarGains kGains(1.0, 0.25);
const RestProgram kRest(Eigen::Quaterniond::Identity());
const BodyState kStart{Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, -1).normalized())),
                       Eigen::Vector3d(0.01, 0.0, -0.02)};

ExternalTorque constant(const Eigen::Vector3d& M) {
  return [M](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return M; };
}

// A program whose ε_Z° jumps to 1e300 rad/s² at t = 1 s (not a program any body follows): the law
// asks for that acceleration, the body's rate overflows.
class RunawayProgram final : public ProgramMotion {
 public:
  ProgramSample at(double t) const override {
    return {Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
            Eigen::Vector3d(t > 1 ? 1e300 : 0.0, 0, 0)};
  }
};

using Run = std::function<std::vector<LoopSample>(const LoopSetup&)>;

// run() must throw LoopDivergence naming one of `states`, at a time in [t_lo, t_hi].
void require_divergence(const Run& run, const LoopSetup& setup, std::initializer_list<std::string> states,
                        double t_lo, double t_hi, const std::string& what) {
  try {
    const std::vector<LoopSample> samples = run(setup);
    BOOST_ERROR(what << ": the run returned " << samples.size() << " samples, expected LoopDivergence");
  } catch (const LoopDivergence& e) {
    const std::string message = e.what();
    BOOST_TEST_MESSAGE(what << ": " << message);
    bool named = false;
    for (const std::string& s : states) named = named || e.state() == s;
    BOOST_TEST(named, what << ": state \"" << e.state() << "\"");
    BOOST_TEST(message.find(e.state()) != std::string::npos, message);
    BOOST_TEST(message.find("t = " + format_number(e.time()) + " s") != std::string::npos, message);
    BOOST_TEST(e.time() >= t_lo, what);
    BOOST_TEST(e.time() <= t_hi, what);
    BOOST_TEST(!(std::abs(e.value()) <= 1e154), what << ": value " << e.value());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_torque_beyond_the_squarable_range_is_a_divergence_not_a_sample) {
  // M = (1e308, 1e308, 1e308) is compensated: U_X = … − M has entries −1e308 and |U_X| = ∞ (before:
  // "max_torque": null and a body that never moved). Both loops, every law, at t = 0.
  const InertiaTensor J(test::scenario_inertia());
  const ExternalTorque M = constant(Eigen::Vector3d::Constant(1e308));
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LoopSetup setup{law, test::gains_for(law, kGains), J};
      require_divergence([&](const LoopSetup& s) { return simulate_closed_loop(s, kRest, M, kStart, 10.0, 1.0); },
                         setup, {"torque"}, 0.0, 0.0, "continuous, M = 1e308");
      require_divergence([&](const LoopSetup& s) { return simulate_onboard(s, kRest, M, kStart, 1.0, 0.01); },
                         setup, {"torque"}, 0.0, 0.0, "sampled, M = 1e308");
      // A disturbance that turns huge later: the samples before it are fine, the first after is not
      // (continuous: the end of the first accepted step past 2.5 s, whatever the output interval;
      // sampled: M jumps within a held step, uncompensated, and the body's rate runs away in it).
      const ExternalTorque late = [](double t, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
        return Eigen::Vector3d(t > 2.5 ? 1e200 : 0.0, 0, 0);
      };
      require_divergence([&](const LoopSetup& s) { return simulate_closed_loop(s, kRest, late, kStart, 10.0, 1.0); },
                         setup, {"torque"}, 2.5, 3.0, "continuous, M = 1e200 from t = 2.5 s");
      require_divergence([&](const LoopSetup& s) { return simulate_onboard(s, kRest, late, kStart, 10.0, 0.01); },
                         setup, {"torque", "omega_x"}, 2.5, 2.52, "sampled, M = 1e200 from t = 2.5 s");
    }
  }
}

BOOST_AUTO_TEST_CASE(a_state_that_overflows_is_named_with_its_time) {
  // ε_Z° = 1e300 from t = 1 s: the body's rate runs away within the next output interval.
  const InertiaTensor J(test::scenario_inertia());
  const RunawayProgram runaway;
  const ExternalTorque none = constant(Eigen::Vector3d::Zero());
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LoopSetup setup{law, test::gains_for(law, kGains), J};
      require_divergence([&](const LoopSetup& s) { return simulate_closed_loop(s, runaway, none, kStart, 5.0, 0.5); },
                         setup, {"omega_x", "torque", "lambda", "mu"}, 1.0, 1.5, "continuous, runaway program");
    }
  }
}

BOOST_AUTO_TEST_CASE(the_finiteness_tests_name_the_part_and_its_entry) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const auto state = [](std::array<double, 9> x) {
    try {
      require_finite_state(x, 4.25);
    } catch (const LoopDivergence& e) {
      return e.state() + " " + format_number(e.value()) + " " + format_number(e.time());
    }
    return std::string("finite");
  };
  BOOST_TEST(state({1, 0, 0, 0, 0.1, 0.2, 0.3, 1, 0}) == "finite");
  BOOST_TEST(state({1, 0, 0, 0, 1e150, -1e150, 1e150, 1, 0}) == "finite");  // squares 3e300 < max
  BOOST_TEST(state({1, 0, 0, 0, 0.1, -inf, 0.3, 1, 0}) == "omega_x -inf 4.25");
  BOOST_TEST(state({1, 0, 0, 0, 2e154, 0, 0, 1, 0}) == "omega_x 2e+154 4.25");
  BOOST_TEST(state({nan, 0, 0, 0, 0, 0, 0, 1, 0}) == "lambda nan 4.25");
  BOOST_TEST(state({1, 0, 0, 0, 0, 0, 0, 1, inf}) == "omega0 inf 4.25");
  BOOST_TEST(state({1, 0, 0, 0, 0, 0, 0, nan, 0}) == "s nan 4.25");
  LoopSample sample{1.5, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), 1, 0,
                    Eigen::Vector3d(1, 2, 3), Eigen::Vector4d::Zero(), 0};
  BOOST_CHECK_NO_THROW(require_finite_sample(sample));
  sample.mu[2] = nan;
  test::require_throw_naming<LoopDivergence>([&] { require_finite_sample(sample); },
                                             {"t = 1.5 s", "mu", "nan", "not finite"});
  sample.mu[2] = 0;
  sample.torque[1] = -1e300;
  test::require_throw_naming<LoopDivergence>([&] { require_finite_sample(sample); },
                                             {"torque", "-1e+300", "1e154"});
}
