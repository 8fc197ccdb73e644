// The probe law of a second shape, generated at build time (probe_generate) into its own catalogue,
// evaluated and simulated through the same runtime and Simbody paths as the printed laws: its
// variable z = ν*_v follows the exact solution of z̈ + p0 ż + q0 z = 0, on Odeint and on Simbody.
#define BOOST_TEST_MODULE probe_law_runtime
#include <boost/test/unit_test.hpp>

#include "etalon/generated/probe_catalogue.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "verify/crosscheck.hpp"
#include "tests/test_runtime_singular_support.hpp"

#include <cmath>

using namespace etalon;

namespace {
Law probe() { return Law(etalon::generated::probe_catalogue[0]); }
}  // namespace

BOOST_AUTO_TEST_CASE(the_generated_entry_describes_the_probe) {
  const Law law = probe();
  BOOST_TEST(std::string(law.id()) == "law_99_1");
  BOOST_TEST(std::string(law.reference_form()) == "(1.2)");
  BOOST_TEST(law.state_count() == 0);
  BOOST_TEST(law.error_dimension() == 3);
  BOOST_TEST(!law.inertial_error());
  BOOST_TEST(law.operations() > 0);
}

BOOST_AUTO_TEST_CASE(odeint_closed_loop_follows_the_exact_transient) {
  const Law law = probe();
  const ScalarGains g(1.0, 0.5);
  const InertiaTensor J(Eigen::Matrix3d((Eigen::Matrix3d() << 12, 0.8, -0.5, 0.8, 9, 0.3, -0.5, 0.3, 7).finished()));
  const ConingProgram program(Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(),
                              ConingAngle{0.05, 0.2, 0.3}, ConingAngle{0.02, 0.25, 0.15});
  const ProgramSample p0 = program.at(0.0);
  // 120° error (the law divides by ν0: it is not meant for 180°), with a rate error.
  const Eigen::Quaterniond error(Eigen::AngleAxisd(120 * M_PI / 180, Eigen::Vector3d(1, 2, -1).normalized()));
  const BodyState start{p0.lambda * error,
                        rotate_by_conjugate(error, p0.omega_z) + Eigen::Vector3d(0.05, -0.04, 0.03)};
  const ExternalTorque M = [](double t, const Eigen::Quaterniond&, const Eigen::Vector3d& w) -> Eigen::Vector3d {
    return Eigen::Vector3d(0.1 * std::sin(t), -0.05, 0.02) - 0.01 * w;
  };
  const auto samples = simulate_closed_loop({law, g, J}, program, M, start, 30.0, 0.1, {1e-12, 1e-12});
  const TransientStart s0 = transient_start(law, g, start.lambda, start.omega_x, p0);
  const LawTransient exact(law, g, s0);
  double worst = 0;
  for (const LoopSample& s : samples) worst = std::max(worst, (s.mu - exact.mu(s.t)).norm());
  BOOST_TEST_MESSAGE("probe (99.1), Odeint 30 s: max |z_sim - z_exact| = " << worst);
  BOOST_TEST(std::abs(s0.mu.head<3>().norm() - std::sin(60 * M_PI / 180)) < 1e-12);   // |ν*_v| = sin(φ/2)
  BOOST_TEST(s0.mu[3] == 0.0);
  BOOST_TEST(worst < 1e-9);
  BOOST_TEST(samples.back().mu.norm() < 1e-3 * s0.mu.norm());
  BOOST_TEST(samples.back().s == 0.0);   // no controller states
}

BOOST_AUTO_TEST_CASE(simbody_closed_loop_follows_the_exact_transient) {
  // The cross-check's own start for a singular law: 150° (default_initial_error_deg), the default
  // scenario's rate error, J, disturbance and program, 300 s.
  const CrosscheckScenario sc = default_scenario();
  BOOST_TEST(default_initial_error_deg(probe()) == 150.0);
  for (Regime r : {Regime::underdamped, Regime::critical, Regime::overdamped}) {
    const CrosscheckCase c(probe(), to_string(r), regime_gains(r));
    BOOST_TEST(c.initial_error_deg == 150.0);
    const CrosscheckResult res = run_crosscheck_case(sc, c);
    BOOST_TEST_MESSAGE("probe (99.1) on Simbody from " << res.initial_error_deg << " deg, " << res.regime
                                                      << ": max |z_sim - z_exact| = " << res.max_mu_error
                                                      << " over " << res.simulated_s << " s");
    BOOST_TEST(res.law == "law_99_1");
    BOOST_TEST(res.initial_error_deg == 150.0);
    BOOST_TEST(res.simulated_s == sc.duration);
    BOOST_TEST(res.max_mu_error <= sc.mu_tolerance);
    // |z(0)| = |ν*_v(0)| = sin 75°, and the transient decays.
    BOOST_TEST(std::abs(res.rows.front().mu.head<3>().norm() - std::sin(75 * M_PI / 180)) < 1e-12);
    BOOST_TEST(res.rows.back().mu.norm() < 1e-6 * res.rows.front().mu.norm());
  }
  // Started within its margin of 180°, the case is refused before any simulation, naming nu0.
  test::require_throw_naming(
      [&] { run_crosscheck_case(sc, CrosscheckCase(probe(), "critical", regime_gains(Regime::critical), 179.99)); },
      {"law law_99_1", "nu0"});
}

BOOST_AUTO_TEST_CASE(the_singular_probe_fails_safe_near_180) {
  const Law law = probe();
  BOOST_TEST(law.singular_at_180());
  test::check_singular_law_refuses_near_180(law, ScalarGains(1.2, 0.8));
  test::check_onboard_refuses_near_180(law, ScalarGains(1.2, 0.8));
  // The continuous loop from 150° converges (z → 0, ν0 → +1).
  const test::Convergence r = test::converge_from(law, ScalarGains(1.2, 0.8), 150.0, 60.0);
  BOOST_TEST_MESSAGE("probe from 150 deg: nu0 " << r.initial_nu0 << " -> " << r.final_nu0 << ", |z| "
                                                << r.initial_mu << " -> " << r.final_mu);
  BOOST_TEST(r.final_mu < 1e-6 * r.initial_mu);
  BOOST_TEST(std::abs(r.final_nu0 - 1.0) < 1e-9);
  // The continuous loop does not carry it through 180°: refused at its start there.
  test::require_throw_naming([&] { test::converge_from(law, ScalarGains(1.2, 0.8), 179.99, 1.0); },
                             {"law law_99_1", "nu0"});
}

BOOST_AUTO_TEST_CASE(the_onboard_controller_runs_it) {
  const Law law = probe();
  const InertiaTensor J(Eigen::Matrix3d(Eigen::Vector3d(3, 4, 5).asDiagonal()));
  const Eigen::Quaterniond lambda0(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  OnboardController ctl(law, ScalarGains(1.0, 0.25), J, lambda0);
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const Eigen::Vector3d U = ctl.update(0.01, Eigen::Vector3d(0.01, 0, 0), rest.at(0),
                                       Eigen::Vector3d::Zero());
  BOOST_TEST(U.allFinite());
  BOOST_TEST(U.norm() > 0);
  BOOST_TEST((ctl.states() == LawStates::Zero()));
  // Quaternion gains are not this law's: refused, naming the structure.
  BOOST_CHECK_THROW(OnboardController(law, LawGains::quaternion(Eigen::Vector4d(1, 0, 0, 0),
                                                                Eigen::Vector4d(1, 0, 0, 0)),
                                      J, lambda0),
                    std::invalid_argument);
}
