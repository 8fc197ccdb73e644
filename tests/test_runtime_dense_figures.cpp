#define BOOST_TEST_MODULE runtime_dense_figures
// A run's figures from its continuous solution (run_figures.hpp, dense_figure.hpp) against what
// does not come from the loop's figure code: the exact transient's peaks (transient_peaks.hpp,
// reconstructed from μ(t) and refined by Brent on the transient itself), the exact transient's
// settling, the loop's own rows at a fine output interval, and the saturated set measured from the
// commanded torque at fine rows. And the same figures and trajectory at two output intervals.
#include "etalon/runtime/campaign/campaign.hpp"
#include "etalon/runtime/scenario/run_figures.hpp"
#include "etalon/runtime/campaign/run_outcome.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_support.hpp"
#include "tests/test_runtime_transient_peaks_support.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace etalon;

namespace {

constexpr double kPi = 3.14159265358979323846;

RunFigures figures_of(const LoopSetup& setup, const ProgramMotion& program, const LawTransient& exact,
                      std::vector<LoopSample>* rows = nullptr) {
  (void)rows;
  return RunFigures(program, exact, setup.law.error_variable(), 1.0);
}

LawTransient transient_of(const LoopSetup& setup, const ProgramMotion& program, const BodyState& start) {
  return LawTransient(setup.law, setup.gains,
                      transient_start(setup.law, setup.gains, start.lambda, start.omega_x, program.at(0),
                                      setup.law.initial_states()));
}

// The slew of examples/saturated-slew.json: 170° rest to rest, (5.7)-(5.12) with p0 = 1, q0 = 0.25,
// |U_X| <= 1 N m.
struct SaturatedSlew {
  InertiaTensor J{(Eigen::Matrix3d() << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7).finished()};
  RestProgram program{Eigen::Quaterniond::Identity()};
  BodyState start{Eigen::Quaterniond(0.08715574274765814, 0.4066947824651193, 0.8133895649302386,
                                     -0.4066947824651193).normalized(),
                  Eigen::Vector3d::Zero()};
  LoopSetup setup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), J};
  ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d::Zero().eval();
  };
  SaturatedSlew() {
    setup.plant.actuator.kind = ActuatorLimits::Kind::norm;
    setup.plant.actuator.max_torque = 1.0;
  }
};

// A campaign's nominal run of `law` on `program`: from the identity at rest on the body of
// examples/montecarlo-regular.json, no torque, continuous, at the campaign runs' tolerance 1e-10.
RunSpec rest_run(const Law& law, const LawGains& gains, const std::shared_ptr<const ProgramMotion>& program,
                 double duration) {
  RunSpec spec(LoopSetup{law, gains, InertiaTensor((Eigen::Matrix3d() << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7).finished())});
  spec.program = program;
  spec.torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  spec.initial = BodyState{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
  spec.duration = duration;
  spec.tolerances = {1e-10, 1e-10};
  return spec;
}

}  // namespace

BOOST_AUTO_TEST_CASE(peaks_and_settling_of_an_ideal_run_are_the_exact_transients) {
  // The demanding scenario (170° about a skew axis, coning program, compensated disturbance): the
  // loop follows its exact transient to ~1e-11, so its dense figures must be the transient's.
  // Measured: peak rate to 4.5e-13 relative, torque 3.3e-16, settling 7.8e-11 s.
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const DesignScenario sc = test::demanding_scenario(law);
      const ScalarGains gains(1.0, 0.25);
      const TransientPeaks exact_peaks = transient_peaks(gains, sc, test::scenario_peak_options());
      const LoopSetup setup{law, gains, sc.inertia};
      const LawTransient exact = transient_of(setup, *sc.program, sc.initial);
      RunFigures f = figures_of(setup, *sc.program, exact);
      fly_closed_loop_intervals(setup, *sc.program, sc.disturbance, sc.initial, 60.0, std::ref(f));
      // transient_peaks' rate is the law's own rate error: Δω_X (the campaign's) for N* laws only.
      if (law.error_variable() == ErrorVariable::N_star)
        BOOST_TEST(std::abs(f.peak_rate / exact_peaks.rate.value - 1) < 5e-12,
                   "peak rate " << f.peak_rate << " vs exact " << exact_peaks.rate.value);
      BOOST_TEST(std::abs(f.peak_torque / exact_peaks.torque.value - 1) < 5e-15,
                 "peak torque " << f.peak_torque << " vs exact " << exact_peaks.torque.value);
      BOOST_TEST_MESSAGE(test::label(law) << ": peak rate rel " << std::abs(f.peak_rate / exact_peaks.rate.value - 1)
                                          << ", torque rel " << std::abs(f.peak_torque / exact_peaks.torque.value - 1)
                                          << ", settling " << std::abs(f.settling_time() - f.predicted_settling_time()));
      BOOST_TEST(std::abs(f.settling_time() - f.predicted_settling_time()) < 8e-10,
                 "settling " << f.settling_time() << " vs exact " << f.predicted_settling_time());
      BOOST_TEST(f.max_mu_error < 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_peak_between_steps_is_found) {
  // A start like a campaign's run (φ0 ≈ 169°, a small rate, rest program): its peak rate lies
  // between two of the integrator's steps (the largest step end reads low; the test requires it to,
  // by more than 3e-5, so it stays a test of the refinement). The dense figure must be the exact
  // transient's peak (measured: 1.4e-14 relative; the largest step end 7e-5 low) and above every step end.
  const Law law = Law::find("(5.7)-(5.12)");
  const InertiaTensor J((Eigen::Matrix3d() << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7).finished());
  auto program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond l0(Eigen::AngleAxisd(169.39 * kPi / 180, Eigen::Vector3d(0.3, -0.8, 0.52).normalized()));
  const BodyState start{l0, Eigen::Vector3d(0.03, -0.02, 0.01)};
  const ScalarGains gains(1.0, 0.25);
  const DesignScenario sc{law, J, program, start, {}};
  const TransientPeaks exact_peaks = transient_peaks(gains, sc);
  const LoopSetup setup{law, gains, J};
  const LawTransient exact = transient_of(setup, *program, start);
  RunFigures f = figures_of(setup, *program, exact);
  double largest_end = 0;
  std::size_t steps = 0;
  const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d::Zero().eval();
  };
  fly_closed_loop_intervals(setup, *program, none, start, 300.0, [&](const LoopInterval& I) {
    f(I);
    largest_end = std::max(largest_end, f.relative_rate(I.end()));
    ++steps;
  });
  BOOST_TEST_MESSAGE("peak rate rel " << std::abs(f.peak_rate / exact_peaks.rate.value - 1) << ", exact " << exact_peaks.rate.value << ", largest step end "
                                  << largest_end << " over " << steps << " steps");
  BOOST_TEST(exact_peaks.rate.t > 1.0);
  BOOST_TEST(largest_end < exact_peaks.rate.value * (1 - 3e-5));
  BOOST_TEST(std::abs(f.peak_rate / exact_peaks.rate.value - 1) < 1.4e-13);
  BOOST_TEST(f.peak_rate >= largest_end);
}

BOOST_AUTO_TEST_CASE(a_saturated_run_does_not_depend_on_its_output_interval) {
  // The saturation switches are located: the trajectory at common times is the same at output
  // intervals 1 s and 0.01 s (measured: equal to the last bit), and the figures are the solution's.
  SaturatedSlew c;
  const std::vector<LoopSample> coarse = simulate_closed_loop(c.setup, c.program, c.none, c.start, 120.0, 1.0);
  const std::vector<LoopSample> fine = simulate_closed_loop(c.setup, c.program, c.none, c.start, 120.0, 0.01);
  BOOST_TEST_REQUIRE(coarse.size() == 121u);
  BOOST_TEST_REQUIRE(fine.size() == 12001u);
  double worst = 0;
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    worst = std::max(worst, (coarse[k].lambda.coeffs() - fine[100 * k].lambda.coeffs()).norm());
    worst = std::max(worst, (coarse[k].omega_x - fine[100 * k].omega_x).norm());
  }
  BOOST_TEST(worst <= 1e-12, "largest difference at common times " << worst);
}

BOOST_AUTO_TEST_CASE(the_saturated_time_is_the_measure_of_the_clipped_set) {
  // The measure of {t : |U_cmd(t)| > U_max} counted on 1e-4-s rows, the commanded torque formed
  // here by Law::evaluate at each row's state (not the loop's branch flag): within two rows' width
  // of the event-located saturated time. Measured: 8.1278 s, rows within 1e-4 s; the dense
  // max |μ − μ_exact| 0.345858, 2.6e-13 above the largest row.
  SaturatedSlew c;
  const LawTransient exact = transient_of(c.setup, c.program, c.start);
  RunFigures f = figures_of(c.setup, c.program, exact);
  fly_closed_loop_intervals(c.setup, c.program, c.none, c.start, 20.0, std::ref(f));
  const double h = 1e-4;
  const std::vector<LoopSample> rows = simulate_closed_loop(c.setup, c.program, c.none, c.start, 20.0, h);
  std::size_t clipped = 0;
  for (const LoopSample& s : rows) {
    const LawOutput out = c.setup.law.evaluate(s.lambda, s.omega_x, c.program.at(s.t), LawStates(s.s, s.omega0),
                                               c.setup.gains, c.J, Eigen::Vector3d::Zero());
    if (out.torque.norm() > c.setup.plant.actuator.max_torque) ++clipped;
  }
  const double measured = static_cast<double>(clipped) * h;
  BOOST_TEST_MESSAGE("saturated " << f.saturated_time << " s, rows " << measured << " s, dense max mu " << f.max_mu_error);
  BOOST_TEST(f.saturated_time > 8.0);
  BOOST_TEST(std::abs(f.saturated_time - measured) <= 2 * h);
  // The maxima against the fine rows: at or above every row, by less than a row's curvature.
  double row_mu = 0;
  for (const LoopSample& s : rows) row_mu = std::max(row_mu, (s.mu - exact.mu(s.t)).norm());
  BOOST_TEST_MESSAGE("dense max mu / rows - 1 = " << f.max_mu_error / row_mu - 1);
  BOOST_TEST(f.max_mu_error >= row_mu);
  BOOST_TEST(f.max_mu_error <= row_mu * (1 + 3e-12), "dense " << f.max_mu_error << " rows " << row_mu);
}

BOOST_AUTO_TEST_CASE(sampled_loop_figures_come_from_the_body_between_control_steps) {
  // The sampled loop at 4 Hz (the body moves between the control steps): the dense peak rate is at
  // or above the largest control-step sample and the body's rows at 1e-3 s under the held torque,
  // and exceeds the latter by no more than rounding (measured: equal); the saturated time of a box limit is an
  // integer number of control intervals.
  SaturatedSlew c;
  c.setup.plant.actuator.kind = ActuatorLimits::Kind::box;
  c.setup.plant.actuator.max_torque = 0.8;
  const double dt = 0.25;
  const LawTransient exact = transient_of(c.setup, c.program, c.start);
  RunFigures f = figures_of(c.setup, c.program, exact);
  double row_peak = 0, sample_peak = 0;
  std::size_t saturated_steps = 0;
  fly_onboard_intervals(c.setup, c.program, c.none, c.start, 60.0, dt, RateSensor(), [&](const LoopInterval& I) {
    f(I);
    if (I.saturated()) ++saturated_steps;
    sample_peak = std::max(sample_peak, f.relative_rate(I.start()));
    for (int k = 0; k <= 500; ++k) row_peak = std::max(row_peak, f.relative_rate(I.at(I.start().t + k * dt / 500)));
  });
  BOOST_TEST_MESSAGE("dense peak " << f.peak_rate << ", rows " << row_peak << ", samples " << sample_peak);
  BOOST_TEST_MESSAGE("dense peak / rows - 1 = " << f.peak_rate / row_peak - 1);
  BOOST_TEST(f.peak_rate >= row_peak);
  BOOST_TEST(f.peak_rate <= row_peak * (1 + 1e-12));
  BOOST_TEST(f.peak_rate >= sample_peak);
  BOOST_TEST(saturated_steps > 0u);
  BOOST_TEST(std::abs(f.saturated_time - static_cast<double>(saturated_steps) * dt) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(a_campaigns_peak_rate_is_each_runs_exact_transient_peak) {
  // The campaign of examples/montecarlo-regular.json for (5.7)-(5.12) (SO(3) starts, rates up to 1
  // rad/s, the body ±20 % with turned axes, seed 17, the campaign's 1e-10 tolerance): every run's
  // peak |Δω_X| against the exact transient's peak on the run's own body and start
  // (transient_peaks). Measured: within 2.7e-11 relative over 120 runs; taken at the interval ends
  // alone (the refinement disabled) the worst reads 0.81 % low.
  Campaign c;
  const auto program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  c.laws = {rest_run(Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), program, 300)};
  c.environment = [program](const std::vector<std::pair<std::string, double>>&, const InertiaTensor&) {
    return Environment{program, [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); }, {}};
  };
  c.seed = 17;
  c.criteria = ConvergenceCriteria{0.01, 1e-4, 1};
  c.dispersions.attitude = AttitudeDispersion{AttitudeDispersion::Kind::so3, {}};
  c.dispersions.rate = RateDispersion{{0, 1}};
  c.dispersions.inertia = InertiaDispersion{InertiaDispersion::Distribution::uniform, {-0.2, 0.2}, 0, true};
  double worst = 0;
  std::size_t runs = 0;
  for (std::uint64_t k = 0; k < 120; ++k) {
    const RunDraw draw = draw_run(c.seed, k, c.dispersions, nominal_run(c.laws.front()));
    const RunResult r = fly_run(c, 0, draw);
    if (r.outcome == RunOutcome::refused) continue;
    const RunSpec run = build_run(c, 0, draw);
    const DesignScenario sc{run.setup.law, run.setup.inertia, run.program, run.initial, {}};
    const TransientPeaks exact = transient_peaks(run.setup.gains, sc);
    worst = std::max(worst, std::abs(r.peak_rate / exact.rate.value - 1));
    ++runs;
  }
  BOOST_TEST_MESSAGE("peak rate against the exact transient's over " << runs << " runs: " << worst << " relative");
  BOOST_TEST(runs >= 100u);
  BOOST_TEST(worst <= 2.7e-10);
}
