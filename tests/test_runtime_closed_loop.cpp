#define BOOST_TEST_MODULE runtime_closed_loop
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

// One gain set per regime: p² = 1.44 < 4q = 3.2; p² = 4 = 4q; p² = 9 > 4q = 4.
const ScalarGains kGains[] = {ScalarGains(1.2, 0.8), ScalarGains(2.0, 1.0), ScalarGains(3.0, 1.0)};

struct Deviation {
  double mu = 0;        // max over samples and components of |μ_sim − μ_exact|
  double final_angle = 0;
  double max_norm_drift = 0;
  double mu0_norm = 0;
};

// The law with gains equivalent to g (test::gains_for): its variable's exact transient is
// ScalarTransient(g, ...) whatever the law's gain structure.
Deviation run(const Law& law, const ScalarGains& g, double t_end, double interval,
              const IntegrationTolerances& tol) {
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program, test::scenario_angle_deg(law));
  const LawGains gains = test::gains_for(law, g);
  const std::vector<LoopSample> samples = simulate_closed_loop(
      {law, gains, J}, program, test::scenario_disturbance(J), start, t_end, interval, tol);
  const TransientStart s0 = transient_start(law, gains, start.lambda, start.omega_x, program.at(0.0));
  const ScalarTransient exact(g, s0.mu, s0.mu_dot);
  Deviation d;
  d.mu0_norm = s0.mu.norm();
  for (const LoopSample& s : samples) {
    d.mu = std::max(d.mu, (s.mu - exact.mu(s.t)).cwiseAbs().maxCoeff());
    d.max_norm_drift = std::max(d.max_norm_drift, s.norm_drift);
  }
  d.final_angle = test::error_angle(samples.back().lambda, program.at(samples.back().t).lambda);
  BOOST_TEST(samples.size() == static_cast<std::size_t>(t_end / interval + 1.5));
  BOOST_TEST(samples.back().t == t_end, boost::test_tools::tolerance(1e-12));
  return d;
}

}  // namespace

BOOST_AUTO_TEST_CASE(simulated_mu_follows_the_exact_transient) {
  // 170° initial error, rate error, non-diagonal J, disturbance, coning program; tol 1e-12.
  for (const Law& law : test::every_law())
    for (const ScalarGains& g : kGains) BOOST_TEST_CONTEXT(test::label(law) << " " << to_string(g.regime())) {
      const Deviation d = run(law, g, 20.0, 0.05, {1e-12, 1e-12});
      BOOST_TEST_MESSAGE(test::label(law) << " " << to_string(g.regime()) << ": max |mu_sim - mu_exact| = "
                                      << d.mu << ", final error angle " << d.final_angle
                                      << " rad, max | |lambda| - 1 | = " << d.max_norm_drift);
      // The start really is far away: |μ(0)| = |N − 1| = 2 sin(φ/4) > 1 at 170° for μ = N − 1 or
      // N* − 1; for a vector variable y, z = ν_v, ν*_v (or Θ = tan(φ/2) e) |x(0)| ≥ sin(φ/2),
      // 0.966 at the 150° a singular law starts from.
      BOOST_TEST(d.mu0_norm > (test::has_regular_error(law)
                                   ? 1.0
                                   : 0.999 * std::sin(test::scenario_angle_deg(law) * M_PI / 360)));
      BOOST_TEST(d.mu < 1e-9);
      BOOST_TEST(d.final_angle < 1e-2);   // and the body really converged onto the program
      BOOST_TEST(d.max_norm_drift < 1e-10);
    }
}

// The quaternion-gain laws with gains whose vector parts are not zero (modal design from two roots
// of (3.9)): the runtime closed loop follows LawTransient ((3.8), checked against the 8×8 matrix
// exponential in test_runtime_quaternion_gains_transient), and the body converges.
BOOST_AUTO_TEST_CASE(quaternion_gain_laws_follow_the_exact_transient_with_vector_gains) {
  Eigen::Vector4d z1, z2, z3, z4;
  z1 << -0.45, 0.30, -0.20, 0.10;
  z2 << -0.70, -0.15, 0.25, 0.35;
  z3 << -0.40, 0.0, 0.0, 0.0;
  z4 << -0.85, 0.20, -0.30, 0.15;
  const QuaternionGainPair pairs[] = {gains_from_roots(z1, z2), gains_from_roots(z3, z4)};
  const auto laws = test::laws_with(
      [](const Law& l) { return l.gain_structure() == GainStructure::quaternion; }, "quaternion gains");
  BOOST_TEST_REQUIRE(laws.size() >= 2u);
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  for (const Law& law : laws)
    for (const QuaternionGainPair& g : pairs) BOOST_TEST_CONTEXT(test::label(law) << " p0 = " << g.p[0]) {
      BOOST_TEST_REQUIRE(g.p.tail<3>().norm() > 0.05);
      const LawGains gains = LawGains::quaternion(g.p, g.q);
      const BodyState start = test::scenario_start(program, test::scenario_angle_deg(law));
      const std::vector<LoopSample> samples = simulate_closed_loop(
          {law, gains, J}, program, test::scenario_disturbance(J), start, 40.0, 0.1, {1e-12, 1e-12});
      const TransientStart s0 = transient_start(law, gains, start.lambda, start.omega_x, program.at(0.0));
      const LawTransient exact(law, gains, s0);
      double dev = 0;
      for (const LoopSample& s : samples) dev = std::max(dev, (s.mu - exact.mu(s.t)).cwiseAbs().maxCoeff());
      BOOST_TEST_MESSAGE(test::label(law) << ": max |mu_sim - mu_exact| = " << dev);
      BOOST_TEST(s0.mu.norm() > 1.0);   // 170°: |N − 1| = 2 sin(φ/4)
      BOOST_TEST(dev < 1e-9);
      BOOST_TEST(test::error_angle(samples.back().lambda, program.at(samples.back().t).lambda) < 1e-4);
    }
}

// The same laws on board (OnboardController: s, ω0 integrated in real time from the gyro samples):
// the sampled loop converges and its offset from the continuous loop is second order in dt.
BOOST_AUTO_TEST_CASE(quaternion_gain_laws_on_board_with_vector_gains) {
  Eigen::Vector4d z1, z2;
  z1 << -0.45, 0.30, -0.20, 0.10;
  z2 << -0.70, -0.15, 0.25, 0.35;
  const QuaternionGainPair g = gains_from_roots(z1, z2);
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  for (const Law& law : test::laws_with(
           [](const Law& l) { return l.gain_structure() == GainStructure::quaternion; }, "quaternion gains"))
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = LawGains::quaternion(g.p, g.q);
      const BodyState start = test::scenario_start(program, test::scenario_angle_deg(law));
      const LoopSetup setup{law, gains, J};
      const auto continuous = simulate_closed_loop(setup, program, test::scenario_disturbance(J), start,
                                                   40.0, 1.0, {1e-12, 1e-12});
      const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
        return Eigen::Vector3d::Zero().eval();
      };
      auto offset = [&](const ProgramMotion& prog, const std::vector<LoopSample>& reference, double dt) {
        const auto sampled = simulate_onboard(setup, prog, &prog == &program ? test::scenario_disturbance(J) : none,
                                              start, 40.0, dt, {1e-12, 1e-12});
        return test::error_angle(sampled.back().lambda, reference.back().lambda);
      };
      // The coning program: the torque held over a step tracks it to first order (ratio 2).
      const double e100 = offset(program, continuous, 0.01), e50 = offset(program, continuous, 0.02);
      // At rest: second order (ratio 4), as the propagation of λ, s and ω0 is.
      const RestProgram rest(program.at(0.0).lambda);
      const auto at_rest = simulate_closed_loop(setup, rest, none, start, 40.0, 1.0, {1e-12, 1e-12});
      const double r100 = offset(rest, at_rest, 0.01), r50 = offset(rest, at_rest, 0.02);
      BOOST_TEST_MESSAGE(test::label(law) << " on board, vector gains: offset from the continuous loop, coning "
                                          << e100 << " rad at 100 Hz, " << e50 << " at 50 Hz (ratio "
                                          << e50 / e100 << "); rest " << r100 << ", " << r50 << " (ratio "
                                          << r50 / r100 << ")");
      BOOST_TEST(test::error_angle(continuous.back().lambda, program.at(40.0).lambda) < 1e-4);
      BOOST_TEST(e100 < 5e-3);
      BOOST_TEST(e50 / e100 > 1.8);
      BOOST_TEST(r50 / r100 > 3.0);
    }
}

BOOST_AUTO_TEST_CASE(deviation_shrinks_with_the_tolerance) {
  // The deviation is integration error, not a modelling difference: it follows the tolerance.
  // Outputs 2 s apart, so the step size is the tolerance's choice, not the output grid's.
  for (const Law& law : test::every_law()) BOOST_TEST_CONTEXT(test::label(law)) {
    const Deviation loose = run(law, kGains[0], 10.0, 2.0, {1e-6, 1e-6});
    const Deviation tight = run(law, kGains[0], 10.0, 2.0, {1e-10, 1e-10});
    BOOST_TEST_MESSAGE(test::label(law) << ", outputs every 2 s: tol 1e-6: " << loose.mu
                                        << ", tol 1e-10: " << tight.mu);
    BOOST_TEST(loose.mu > 1e-9);  // the loose run does show integration error
    BOOST_TEST(tight.mu < 1e-2 * loose.mu);
  }
}

BOOST_AUTO_TEST_CASE(bad_simulation_inputs_are_named) {
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  const ExternalTorque M = test::scenario_disturbance(J);
  for (const Law& law : test::every_law()) BOOST_TEST_CONTEXT(test::label(law)) {
    const LoopSetup setup{law, test::gains_for(law, kGains[0]), J};
    require_throw_naming([&] { simulate_closed_loop(setup, program, M, start, -1.0, 0.1); },
                         {"t_end", "-1"});
    require_throw_naming([&] { simulate_closed_loop(setup, program, M, start, 1.0, 0.0); },
                         {"output_interval", "0"});
    require_throw_naming([&] { simulate_closed_loop(setup, program, M, start, 1.0, 0.1, {0.0, 1e-9}); },
                         {"abs_tol", "0"});
    require_throw_naming(
        [&] {
          simulate_closed_loop(setup, program, M, {Eigen::Quaterniond(1, 1, 0, 0), start.omega_x},
                               1.0, 0.1);
        },
        {"initial lambda"});
    const ExternalTorque nan_torque = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
      return Eigen::Vector3d(0, std::nan(""), 0);
    };
    require_throw_naming([&] { simulate_closed_loop(setup, program, nan_torque, start, 1.0, 0.1); },
                         {"external torque M", "nan"});
}
}
