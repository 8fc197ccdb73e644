#define BOOST_TEST_MODULE runtime_transient_peaks
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "tests/test_runtime_support.hpp"
#include "tests/test_runtime_transient_peaks_support.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

// One gain set per regime: p² = 1.44 < 4q = 3.2; p² = 4 = 4q; p² = 9 > 4q = 4.
const ScalarGains kGains[] = {ScalarGains(1.2, 0.8), ScalarGains(2.0, 1.0), ScalarGains(3.0, 1.0)};

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

BOOST_AUTO_TEST_CASE(reconstructed_state_is_the_simulated_state) {
  // λ, ω_X, s, ω0 rebuilt from the exact μ(t), μ̇(t) against the Odeint closed loop.
  for (const Law& law : test::design_laws())
    for (const ScalarGains& g : kGains) {
      const DesignScenario sc = test::demanding_scenario(law);
      const ExactTrajectory exact(g, sc);
      const std::vector<LoopSample> sim = test::simulated_peaks(sc, g, 15.0, 0.1).samples;
      double d_lambda = 0, d_omega = 0, d_s = 0, d_omega0 = 0;
      for (const LoopSample& s : sim) {
        const TransientState st = exact.state(s.t);
        d_lambda = std::max(d_lambda, (st.lambda.coeffs() - s.lambda.coeffs()).cwiseAbs().maxCoeff());
        d_omega = std::max(d_omega, (st.omega_x - s.omega_x).cwiseAbs().maxCoeff());
        d_s = std::max(d_s, std::abs(st.s - s.s));
        d_omega0 = std::max(d_omega0, std::abs(st.omega0 - s.omega0));
      }
      BOOST_TEST_MESSAGE(test::label(law) << " " << to_string(g.regime()) << ": max |dlambda| "
                                      << d_lambda << ", |domega_x| " << d_omega << ", |ds| " << d_s
                                      << ", |domega0| " << d_omega0);
      BOOST_TEST(d_lambda < 1e-9);
      BOOST_TEST(d_omega < 1e-9);
      BOOST_TEST(d_s < 1e-9);
      BOOST_TEST(d_omega0 < 1e-9);
    }
}

BOOST_AUTO_TEST_CASE(law_acceleration_is_the_derivative_of_the_reconstructed_rate) {
  // (L1): ω̇_X = ε_X. The exact reconstruction's ω_X, differentiated numerically, against the
  // generated law's ε_X at the same state: a check of the reconstruction's internal consistency.
  for (const Law& law : test::design_laws()) {
    const DesignScenario sc = test::demanding_scenario(law);
    const ExactTrajectory exact(kGains[0], sc);
    double worst = 0;
    for (double t = 0.05; t < 12; t += 0.37) {
      const double h = 1e-4;
      const Eigen::Vector3d dw =
          (exact.state(t + h).omega_x - exact.state(t - h).omega_x) / (2 * h);
      const TransientState st = exact.state(t);
      const Eigen::Vector3d M = sc.disturbance(t, st.lambda, st.omega_x);
      const LawOutput out = law.evaluate(st.lambda, st.omega_x, st.program,
                                         LawStates(st.s, st.omega0), kGains[0], sc.inertia, M);
      worst = std::max(worst, (dw - out.eps_x).norm() / std::max(1.0, out.eps_x.norm()));
    }
    BOOST_TEST_MESSAGE(test::label(law) << ": max |d omega_x/dt - eps_x| " << worst);
    BOOST_TEST(worst < 1e-6);
  }
}

namespace {

// Predicted against simulated peaks (sampled every 5 ms over the prediction's horizon, parabolic
// interpolation at the largest sample): agreement to 2e-7 relative, and no sample above a
// predicted peak beyond integration error.
TransientPeaks check_against_simulation(const DesignScenario& sc, const ScalarGains& g,
                                        const PeakOptions& o, const std::string& label) {
  const TransientPeaks p = transient_peaks(g, sc, o);
  const test::SimulatedPeaks s = test::simulated_peaks(sc, g, p.horizon, 0.005);
  BOOST_TEST_MESSAGE(label << " (horizon " << p.horizon << " s, " << p.samples
                           << " samples): rate " << p.rate.value << " at " << p.rate.t
                           << " s (sim " << s.rate << "), accel " << p.accel.value << " at "
                           << p.accel.t << " s (sim " << s.accel << "), torque " << p.torque.value
                           << " at " << p.torque.t << " s (sim " << s.torque << "); rel. errors "
                           << relative(s.rate, p.rate.value) << ", "
                           << relative(s.accel, p.accel.value) << ", "
                           << relative(s.torque, p.torque.value));
  BOOST_TEST(relative(s.rate, p.rate.value) < 2e-7);
  BOOST_TEST(relative(s.accel, p.accel.value) < 2e-7);
  BOOST_TEST(relative(s.torque, p.torque.value) < 2e-7);
  BOOST_TEST(s.rate_sample <= p.rate.value * (1 + 1e-10));
  BOOST_TEST(s.accel_sample <= p.accel.value * (1 + 1e-10));
  BOOST_TEST(s.torque_sample <= p.torque.value * (1 + 1e-10));
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(predicted_peaks_are_the_simulated_peaks) {
  // The demanding scenario: 170° error, rate error, coning program, disturbance.
  for (const Law& law : test::design_laws())
    for (const ScalarGains& g : kGains)
      check_against_simulation(test::demanding_scenario(law), g, test::scenario_peak_options(),
                               test::label(law) + " " + to_string(g.regime()));
}

BOOST_AUTO_TEST_CASE(interior_peaks_are_found_by_the_refinement) {
  // Peaks inside the transient, not at t = 0: the rate error from an attitude error at rest; the
  // acceleration and torque from a pure rate error with light damping (ζ = 0.15: −q0 μ near a
  // quarter period outgrows −p0 μ̇ at the start). A grid ten times finer never beats the refined
  // peaks, and the simulation confirms them.
  const InertiaTensor J(test::scenario_inertia());
  const auto rest = std::make_shared<RestProgram>(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized())));
  const Eigen::Quaterniond error(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 0.5).normalized()));
  struct Case {
    const char* label;
    BodyState start;
    ScalarGains gains;
  };
  const Case cases[] = {
      {"attitude error at rest", {rest->at(0).lambda * error, Eigen::Vector3d::Zero()}, kGains[0]},
      {"rate error, zeta 0.15", {rest->at(0).lambda, Eigen::Vector3d(0.3, -0.2, 0.1)},
       ScalarGains(0.3, 1.0)}};
  for (const Law& law : test::design_laws())
    for (const Case& c : cases) {
      const DesignScenario sc{law, J, rest, c.start, nullptr};
      const TransientPeaks p = check_against_simulation(
          sc, c.gains, {}, test::label(law) + " " + c.label);
      if (c.start.omega_x.isZero()) {
        BOOST_TEST(p.rate.t > 0.5);
      } else {
        BOOST_TEST(p.accel.t > 0.5);
        BOOST_TEST(p.torque.t > 0.5);
      }
      const ExactTrajectory exact(c.gains, sc);
      double rate = 0, accel = 0, torque = 0;
      const int n = 10 * static_cast<int>(p.samples);
      for (int i = 0; i <= n; ++i) {
        const auto f = exact.figures(p.horizon * i / n);
        rate = std::max(rate, f.rate);
        accel = std::max(accel, f.accel);
        torque = std::max(torque, f.torque);
      }
      BOOST_TEST_MESSAGE("  refined - 10x denser grid: " << p.rate.value - rate << ", "
                                                         << p.accel.value - accel << ", "
                                                         << p.torque.value - torque);
      for (const auto& [peak, dense] :
           {std::pair{p.rate.value, rate}, std::pair{p.accel.value, accel},
            std::pair{p.torque.value, torque}}) {
        BOOST_TEST(peak >= dense * (1 - 1e-14));
        BOOST_TEST(peak <= dense * (1 + 1e-5));
      }
    }
}

BOOST_AUTO_TEST_CASE(rest_start_at_the_program_has_no_transient) {
  // Zero error and zero rate error: μ ≡ 0, every peak is zero.
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      DesignScenario sc = test::demanding_scenario(law);
      sc.program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
      sc.initial = {Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};
      sc.disturbance = nullptr;
      const TransientPeaks p = transient_peaks(kGains[1], sc);
      BOOST_TEST(p.rate.value == 0.0);
      BOOST_TEST(p.accel.value == 0.0);
      BOOST_TEST(p.torque.value == 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Law& law : test::design_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      DesignScenario sc = test::demanding_scenario(law);
      DesignScenario no_program = sc;
      no_program.program = nullptr;
      require_throw_naming([&] { transient_peaks(kGains[0], no_program); }, {"no program"});
      DesignScenario bad_lambda = sc;
      bad_lambda.initial.lambda.coeffs() *= 1.1;
      require_throw_naming([&] { transient_peaks(kGains[0], bad_lambda); }, {"initial lambda"});
      DesignScenario bad_rate = sc;
      bad_rate.initial.omega_x[1] = nan;
      require_throw_naming([&] { transient_peaks(kGains[0], bad_rate); }, {"initial omega_x", "nan"});
      PeakOptions o;
      o.points_per_radian = 0;
      require_throw_naming([&] { transient_peaks(kGains[0], sc, o); }, {"points_per_radian", "0"});
      o = {};
      o.max_step = -1;
      require_throw_naming([&] { transient_peaks(kGains[0], sc, o); }, {"max_step", "-1"});
      o = {};
      o.max_samples = 100;
      require_throw_naming<std::runtime_error>([&] { transient_peaks(kGains[0], sc, o); },
                                               {"max_samples"});
      const ProgramSample p = sc.program->at(0);
      require_throw_naming([&] {
        reconstruct_state(law, 0, p, Eigen::Vector4d(nan, 0, 0, 0), Eigen::Vector4d::Zero());
      }, {"mu", "nan"});
      require_throw_naming<std::runtime_error>([&] {
        reconstruct_state(law, 2.5, p, Eigen::Vector4d(-1, 0, 0, 0), Eigen::Vector4d::Zero());
      }, {"N = 0", "2.5"});
    }
  }
}

BOOST_AUTO_TEST_CASE(reconstruction_refuses_a_law_that_is_not_regular) {
  // reconstruct_state needs μ = N − 1 or N* − 1. Every other error variable must be refused by
  // name, whether or not the catalogue has such a law now: each is tried on an entry of the
  // catalogue's shape with only its variable changed (no kernel is called).
  const ProgramSample p = test::scenario_program().at(0);
  for (ErrorVariable v : {ErrorVariable::nu_v, ErrorVariable::theta_xi, ErrorVariable::nu_star_v,
                          ErrorVariable::theta_x}) {
    generated::LawEntry entry = Law::catalogue().front().entry();
    entry.error_variable = v;
    require_throw_naming([&] {
      reconstruct_state(Law(entry), 0, p, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero());
    }, {"regular law", entry.id});
  }
  // ... and so must every law of the catalogue that is not regular.
  for (const Law& law : Law::catalogue())
    if (!test::has_regular_error(law))
      require_throw_naming([&] {
        reconstruct_state(law, 0, p, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero());
      }, {"regular law", law.id()});
}
