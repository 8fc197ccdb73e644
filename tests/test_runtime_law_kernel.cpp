#define BOOST_TEST_MODULE runtime_law_kernel
#include "runtime/flight/law_kernel.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <limits>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const Algorithm kBoth[] = {Algorithm::delta_5_1_5_6, Algorithm::Delta_5_7_5_12};
const ScalarGains kGains(1.2, 0.8);
const InertiaTensor kJ(test::scenario_inertia());
const ConingProgram kProgram = test::scenario_program();
const Eigen::Vector3d kM(0.03, -0.07, 0.02);

}  // namespace

BOOST_AUTO_TEST_CASE(algorithm_names) {
  BOOST_TEST(std::string(equations(Algorithm::delta_5_1_5_6)) == "(5.1)-(5.6)");
  BOOST_TEST(std::string(equations(Algorithm::Delta_5_7_5_12)) == "(5.7)-(5.12)");
  BOOST_TEST(std::string(reference_form(Algorithm::delta_5_1_5_6)) == "(1.3)");
  BOOST_TEST(std::string(reference_form(Algorithm::Delta_5_7_5_12)) == "(1.4)");
}

BOOST_AUTO_TEST_CASE(torque_makes_the_body_accelerate_at_eps_x) {
  // (L1): U_X of (5.6)/(5.12) in Euler's equations with the same M gives ω̇_X = ε_X.
  const BodyState start = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  for (Algorithm a : kBoth) {
    const LawOutput out = evaluate_law(a, start.lambda, start.omega_x, p, 1.1, -0.3, kGains, kJ, kM);
    const Eigen::Vector3d omega_dot = angular_acceleration(kJ, start.omega_x, out.torque, kM);
    BOOST_TEST((omega_dot - out.eps_x).norm() < 1e-13 * (1 + out.eps_x.norm()));
    BOOST_TEST(out.torque.norm() > 0.1);  // 170° error: a real torque, not a trivially zero one
    BOOST_TEST(out.s_dot == 0.5 * 0.3 * 1.1, boost::test_tools::tolerance(1e-14));  // ṡ = −½ ω0 s
  }
}

BOOST_AUTO_TEST_CASE(on_the_program_the_law_follows_it) {
  // λ = λ°, ω_X = ω_Z°, s = 1, ω0 = 0: zero error, so ε_X = ε_Z° and (s, ω0) stay at rest.
  const ProgramSample p = kProgram.at(1.7);
  for (Algorithm a : kBoth) {
    const LawOutput out = evaluate_law(a, p.lambda, p.omega_z, p, 1.0, 0.0, kGains, kJ, kM);
    BOOST_TEST((out.eps_x - p.eps_z).norm() < 1e-14);
    BOOST_TEST(std::abs(out.s_dot) < 1e-15);
    BOOST_TEST(std::abs(out.omega0_dot) < 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(bad_law_inputs_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BodyState st = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  const Algorithm a = Algorithm::Delta_5_7_5_12;
  require_throw_naming(
      [&] { evaluate_law(a, Eigen::Quaterniond(0.9, 0, 0, 0), st.omega_x, p, 1, 0, kGains, kJ, kM); },
      {"lambda", "0.9"});
  require_throw_naming([&] { evaluate_law(a, st.lambda, {nan, 0, 0}, p, 1, 0, kGains, kJ, kM); },
                       {"omega_x", "nan"});
  ProgramSample bad = p;
  bad.lambda = Eigen::Quaterniond(1, 0, 1e-3, 0);
  require_throw_naming([&] { evaluate_law(a, st.lambda, st.omega_x, bad, 1, 0, kGains, kJ, kM); },
                       {"program lambda"});
  bad = p;
  bad.omega_z.y() = HUGE_VAL;
  require_throw_naming([&] { evaluate_law(a, st.lambda, st.omega_x, bad, 1, 0, kGains, kJ, kM); },
                       {"program omega_z", "inf"});
  bad = p;
  bad.eps_z.z() = nan;
  require_throw_naming([&] { evaluate_law(a, st.lambda, st.omega_x, bad, 1, 0, kGains, kJ, kM); },
                       {"program eps_z", "nan"});
  require_throw_naming([&] { evaluate_law(a, st.lambda, st.omega_x, p, 0.0, 0, kGains, kJ, kM); },
                       {"s", "0"});
  require_throw_naming([&] { evaluate_law(a, st.lambda, st.omega_x, p, 1, nan, kGains, kJ, kM); },
                       {"omega0", "nan"});
  require_throw_naming(
      [&] { evaluate_law(a, st.lambda, st.omega_x, p, 1, 0, kGains, kJ, {0, -HUGE_VAL, 0}); },
      {"M", "-inf"});
}

BOOST_AUTO_TEST_CASE(non_finite_kernel_output_is_an_error_not_a_torque) {
  // Finite but huge rates overflow inside the kernel (|ω|² ~ 1e400): reported, never returned.
  const BodyState st = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  for (Algorithm a : kBoth)
    require_throw_naming<std::runtime_error>(
        [&] { evaluate_law(a, st.lambda, {1e200, 0, 0}, p, 1, 0, kGains, kJ, kM); },
        {"returned non-finite", equations(a)});
}
