#define BOOST_TEST_MODULE runtime_gain_design_limits
#include "etalon/runtime/design/limit_design.hpp"
#include "tests/test_runtime_support.hpp"
#include "tests/test_runtime_transient_peaks_support.hpp"

#include <chrono>
#include <cmath>
#include <limits>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

LimitSearch scenario_search(double zeta_min = 1, double zeta_max = 1) {
  LimitSearch s;
  s.zeta_min = zeta_min;
  s.zeta_max = zeta_max;
  s.peaks = test::scenario_peak_options();
  return s;
}

// The demanding scenario starts with |rate error| ≈ 0.27 rad/s, |U_X| ≈ 19…40 N m at ω_n ≈ 1.
const Limits kLimits{0.5, 0.6, 6.0};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// The demanding scenario with the rate error (0.12, −0.2, 0.15) rad/s in the law's own sense
// (δω_X = ω_X − ω_Z° for N; Δω_X = ω_X − ν̄*∘ω_Z°∘ν* for N*, as test_runtime_scenario.hpp has it).
DesignScenario own_rate_error_scenario(const Law& law) {
  DesignScenario sc = test::demanding_scenario(law);
  sc.initial.omega_x = test::rate_for_error(law, sc.initial.lambda, sc.program->at(0),
                                            Eigen::Vector3d(0.12, -0.2, 0.15));
  return sc;
}

BOOST_AUTO_TEST_CASE(fastest_design_sits_on_the_binding_limit_and_simulation_agrees) {
  for (const Law& law : test::design_laws()) {
    const DesignScenario sc = own_rate_error_scenario(law);
    const auto t0 = std::chrono::steady_clock::now();
    const GainDesign d = fastest_within_limits(sc, kLimits, 0.02, scenario_search());
    const double ratio = limit_ratio(d.predicted, kLimits);
    BOOST_TEST_MESSAGE(test::label(law) << " (" << seconds_since(t0) << " s): " << describe(d)
                                    << "; binding " << binding_limit(d.predicted, kLimits)
                                    << ", ratio " << ratio);
    BOOST_TEST(ratio <= 1.0);
    BOOST_TEST(ratio >= 1 - 1e-6);
    BOOST_TEST(d.damping.zeta == 1.0, boost::test_tools::tolerance(1e-14));
    // A slightly faster loop breaks the binding limit.
    const GainDesign faster = predict(gains_from_damping(1.0, d.damping.omega_n * (1 + 1e-5)), sc,
                                      0.02, test::scenario_peak_options());
    BOOST_TEST(limit_ratio(faster.predicted, kLimits) > 1.0);
    // The simulated closed loop with the designed gains stays within the limits and touches the
    // binding one.
    const test::SimulatedPeaks s = test::simulated_peaks(sc, d.gains, d.peaks.horizon, 0.005);
    const PredictedFigures simulated{d.predicted.settling_s, d.predicted.overshoot, s.rate,
                                     s.accel, s.torque};
    BOOST_TEST_MESSAGE("  simulated peaks: rate " << s.rate << ", accel " << s.accel << ", torque "
                                                  << s.torque << " (predicted "
                                                  << d.predicted.peak_rate << ", "
                                                  << d.predicted.peak_accel << ", "
                                                  << d.predicted.peak_torque
                                                  << "); simulated peak/limit - 1 = "
                                                  << limit_ratio(simulated, kLimits) - 1);
    BOOST_TEST(limit_ratio(simulated, kLimits) <= 1 + 2e-7);
    BOOST_TEST(limit_ratio(simulated, kLimits) >= 1 - 2e-6);
  }
}

BOOST_AUTO_TEST_CASE(a_zeta_range_is_never_slower_than_its_grid) {
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const DesignScenario sc = own_rate_error_scenario(law);
      const auto t0 = std::chrono::steady_clock::now();
      LimitSearch range = scenario_search(0.5, 1.5);
      range.zeta_points = 5;  // 0.5, 0.75, 1, 1.25, 1.5
      const GainDesign best = fastest_within_limits(sc, kLimits, 0.02, range);
      BOOST_TEST_MESSAGE("zeta in [0.5, 1.5] (" << seconds_since(t0) << " s): " << describe(best));
      BOOST_TEST(limit_ratio(best.predicted, kLimits) <= 1.0);
      BOOST_TEST(best.damping.zeta >= 0.5);
      BOOST_TEST(best.damping.zeta <= 1.5);
      for (double zeta : {0.5, 1.0, 1.5}) {
        const GainDesign fixed = fastest_within_limits(sc, kLimits, 0.02, scenario_search(zeta, zeta));
        BOOST_TEST_MESSAGE("  fixed zeta " << zeta << ": settling " << fixed.predicted.settling_s);
        BOOST_TEST(best.predicted.settling_s <= fixed.predicted.settling_s * (1 + 1e-9));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(limits_below_the_start_are_unattainable_with_the_closest_figures) {
  // The rate error at t = 0 does not depend on the gains: a bound below it cannot be met.
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const DesignScenario sc = own_rate_error_scenario(law);
      const Limits impossible{0.2, kLimits.max_accel, kLimits.max_torque};
      try {
        fastest_within_limits(sc, impossible, 0.02, scenario_search());
        BOOST_ERROR("expected UnattainableSpecification");
      } catch (const UnattainableSpecification& e) {
        const std::string what = e.what();
        BOOST_TEST_MESSAGE(what);
        BOOST_TEST(what.find("unattainable") != std::string::npos);
        BOOST_TEST(what.find("closest attainable") != std::string::npos);
        BOOST_TEST(what.find("peak rate") != std::string::npos);
        BOOST_TEST(e.closest().predicted.peak_rate > 0.2);
        const double start_rate = ExactTrajectory(e.closest().gains, sc).figures(0).rate;
        BOOST_TEST(start_rate > 0.2);
        BOOST_TEST(e.closest().predicted.peak_rate >= start_rate);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(a_settling_time_faster_than_the_limits_allow_is_unattainable) {
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const DesignScenario sc = own_rate_error_scenario(law);
      const PeakOptions o = test::scenario_peak_options();
      // Settling 3 s at 5 % overshoot needs far more torque than 6 N m.
      const GainDesign fast = predict(gains_for_settling_and_overshoot(3.0, 0.02, 0.05), sc, 0.02, o);
      try {
        require_within_limits(fast, sc, kLimits, scenario_search());
        BOOST_ERROR("expected UnattainableSpecification");
      } catch (const UnattainableSpecification& e) {
        const std::string what = e.what();
        BOOST_TEST_MESSAGE(what);
        BOOST_TEST(what.find("violates the limits") != std::string::npos);
        BOOST_TEST(what.find("closest attainable design") != std::string::npos);
        BOOST_TEST(e.closest().predicted.settling_s > 3.0);
        BOOST_TEST(limit_ratio(e.closest().predicted, kLimits) <= 1.0);
        BOOST_TEST(e.closest().damping.zeta == fast.damping.zeta, boost::test_tools::tolerance(1e-14));
        // The closest design's settling time, asked for, passes the same check.
        const GainDesign slow = predict(
            gains_for_settling_and_overshoot(e.closest().predicted.settling_s * 1.001, 0.02, 0.05), sc,
            0.02, o);
        BOOST_CHECK_NO_THROW(require_within_limits(slow, sc, kLimits, scenario_search()));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(limits_that_never_bind_return_the_top_of_the_range) {
  // From rest at the program, no error: nothing moves, any gain is within the limits.
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      DesignScenario sc = own_rate_error_scenario(law);
      sc.program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
      sc.initial = {Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
      sc.disturbance = nullptr;
      LimitSearch s;
      s.omega_max = 50;
      const GainDesign d = fastest_within_limits(sc, kLimits, 0.05, s);
      BOOST_TEST(d.damping.omega_n == 50.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_limits_and_families_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const DesignScenario sc = own_rate_error_scenario(law);
      require_throw_naming([&] { fastest_within_limits(sc, {0.0, inf, inf}, 0.02); },
                           {"max rate", "0"});
      require_throw_naming([&] { fastest_within_limits(sc, {inf, -1.0, inf}, 0.02); },
                           {"max accel", "-1"});
      require_throw_naming([&] { fastest_within_limits(sc, {inf, inf, nan}, 0.02); },
                           {"max torque", "nan"});
      require_throw_naming([&] { fastest_within_limits(sc, {}, 0.02); }, {"no finite limit"});
      require_throw_naming([&] { fastest_within_limits(sc, kLimits, 1.5); }, {"settling band", "1.5"});
      LimitSearch s;
      s.zeta_min = 1.2;
      s.zeta_max = 0.8;
      require_throw_naming([&] { fastest_within_limits(sc, kLimits, 0.02, s); },
                           {"zeta range is empty", "0.8"});
      s = {};
      s.zeta_min = 0;
      require_throw_naming<UnstableRequest>([&] { fastest_within_limits(sc, kLimits, 0.02, s); },
                                            {"zeta = 0", "marginal"});
      s = {};
      s.omega_min = -1;
      require_throw_naming([&] { fastest_within_limits(sc, kLimits, 0.02, s); }, {"omega_min", "-1"});
    }
  }
}
