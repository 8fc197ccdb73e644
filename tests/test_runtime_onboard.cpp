#define BOOST_TEST_MODULE runtime_onboard
#include "runtime/flight/onboard_controller.hpp"
#include "runtime/simulation/closed_loop.hpp"
#include "runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const ScalarGains kGains(1.2, 0.8);
const double kTEnd = 15.0;

struct Gap {
  double mu = 0;      // max |μ_onboard − μ_continuous| at common times
  double state = 0;   // max |λ_onboard − λ_continuous| + |ω_onboard − ω_continuous|
  double final_angle = 0;
};

// The onboard loop at step dt against the continuous law, on the continuous run's 0.1 s grid.
Gap gap(Algorithm a, double dt) {
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  const ExternalTorque M = test::scenario_disturbance(J);
  const LoopSetup setup{a, kGains, J};
  const double grid = 0.1;
  const std::vector<LoopSample> cont = simulate_closed_loop(setup, program, M, start, kTEnd, grid);
  const std::vector<LoopSample> onboard =
      simulate_onboard(setup, program, M, start, kTEnd, dt, {1e-11, 1e-11});
  const auto stride = static_cast<std::size_t>(std::lround(grid / dt));
  BOOST_TEST(onboard.size() == (cont.size() - 1) * stride + 1);
  Gap g;
  for (std::size_t i = 0; i < cont.size(); ++i) {
    const LoopSample& c = cont[i];
    const LoopSample& o = onboard[i * stride];
    BOOST_TEST(o.t == c.t, boost::test_tools::tolerance(1e-12));
    g.mu = std::max(g.mu, (o.mu - c.mu).norm());
    g.state = std::max(g.state, (o.lambda.coeffs() - c.lambda.coeffs()).norm() +
                                    (o.omega_x - c.omega_x).norm());
  }
  g.final_angle = test::error_angle(onboard.back().lambda, program.at(onboard.back().t).lambda);
  return g;
}

}  // namespace

BOOST_AUTO_TEST_CASE(onboard_controller_converges_with_first_order_error_in_dt) {
  // 50 Hz and 100 Hz. Torque held over each step and λ propagated with the held measured rate:
  // a first-order method, so halving dt should halve the gap to the continuous law (ratio → 2).
  for (Algorithm a : {Algorithm::delta_5_1_5_6, Algorithm::Delta_5_7_5_12}) {
    const Gap coarse = gap(a, 0.02);
    const Gap fine = gap(a, 0.01);
    const double ratio_mu = coarse.mu / fine.mu;
    const double ratio_state = coarse.state / fine.state;
    BOOST_TEST_MESSAGE(equations(a) << ": dt 0.02: |dmu| " << coarse.mu << ", |dx| " << coarse.state
                                    << "; dt 0.01: |dmu| " << fine.mu << ", |dx| " << fine.state
                                    << "; ratios " << ratio_mu << ", " << ratio_state
                                    << "; final angle " << coarse.final_angle << ", " << fine.final_angle);
    BOOST_TEST(coarse.final_angle < 1e-2);  // converged from 170° onto the moving program
    BOOST_TEST(fine.final_angle < 1e-2);
    // What is left after convergence is O(dt) as well: the held torque's lag and the drift of λ
    // integrated from the held rate (sec. 5 has no absolute attitude fix).
    BOOST_TEST(coarse.final_angle / fine.final_angle > 1.8);
    BOOST_TEST(coarse.final_angle / fine.final_angle < 2.2);
    BOOST_TEST(coarse.mu < 0.05);
    BOOST_TEST(ratio_mu > 1.8);
    BOOST_TEST(ratio_mu < 2.2);
    BOOST_TEST(ratio_state > 1.8);
    BOOST_TEST(ratio_state < 2.2);
  }
}

BOOST_AUTO_TEST_CASE(controller_starts_at_s_1_omega0_0_and_integrates_the_attitude) {
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  OnboardController c(Algorithm::Delta_5_7_5_12, kGains, InertiaTensor(test::scenario_inertia()),
                      start.lambda);
  BOOST_TEST(c.s() == 1.0);
  BOOST_TEST(c.omega0() == 0.0);
  BOOST_TEST((c.lambda().coeffs() - start.lambda.coeffs()).norm() == 0.0);
  // With a held rate, n steps of dt give exactly λ∘exp(n ω dt / 2), whatever the torques.
  const Eigen::Vector3d omega(0.3, -0.2, 0.1);
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k)
    c.update(dt, omega, program.at(k * dt), program.at((k + 1) * dt), Eigen::Vector3d::Zero());
  const Eigen::Quaterniond expected = start.lambda * rotation_increment(omega, 100 * dt);
  BOOST_TEST((c.lambda().coeffs() - expected.coeffs()).norm() < 1e-14);
  BOOST_TEST(c.s() != 1.0);
  BOOST_TEST(c.omega0() != 0.0);
}

BOOST_AUTO_TEST_CASE(bad_controller_inputs_are_named) {
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  const InertiaTensor J(test::scenario_inertia());
  require_throw_naming(
      [&] { OnboardController(Algorithm::delta_5_1_5_6, kGains, J, Eigen::Quaterniond(0, 0, 0, 0)); },
      {"lambda0", "(0, 0, 0, 0)"});
  OnboardController c(Algorithm::delta_5_1_5_6, kGains, J, start.lambda);
  const ProgramSample p0 = program.at(0.0), p1 = program.at(0.01);
  require_throw_naming([&] { c.update(0.0, start.omega_x, p0, p1, Eigen::Vector3d::Zero()); },
                       {"dt", "0"});
  require_throw_naming(
      [&] { c.update(0.01, {std::nan(""), 0, 0}, p0, p1, Eigen::Vector3d::Zero()); },
      {"omega_x", "nan"});
  ProgramSample flipped = p1;
  flipped.lambda.coeffs() = -p1.lambda.coeffs();
  require_throw_naming([&] { c.update(0.01, start.omega_x, p0, flipped, Eigen::Vector3d::Zero()); },
                       {"continuous", "dot product"});
  // A rejected step leaves the state untouched.
  BOOST_TEST(c.s() == 1.0);
  BOOST_TEST((c.lambda().coeffs() - start.lambda.coeffs()).norm() == 0.0);
  require_throw_naming(
      [&] { simulate_onboard({Algorithm::delta_5_1_5_6, kGains, J}, program,
                             test::scenario_disturbance(J), start, 1.0, -0.01); },
      {"dt", "-0.01"});
}
