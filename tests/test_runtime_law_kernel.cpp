#define BOOST_TEST_MODULE runtime_law_kernel
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cstdio>
#include <limits>
#include <set>
#include <utility>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const ScalarGains kGains(1.2, 0.8);
const InertiaTensor kJ(test::scenario_inertia());
const ConingProgram kProgram = test::scenario_program();
const Eigen::Vector3d kM(0.03, -0.07, 0.02);

// The first equation number of "(5.7)-(5.12)" as (5, 7), for the catalogue's order.
std::pair<int, int> first_equation(const Law& law) {
  int chapter = -1, number = -1;
  BOOST_TEST(std::sscanf(law.equations(), "(%d.%d", &chapter, &number) == 2,
             "equations \"" << law.equations() << "\" of " << law.id() << " do not start with (a.b");
  return {chapter, number};
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_law_is_found_by_its_id_and_its_equations) {
  std::set<std::string> ids, equations;
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      BOOST_TEST(ids.insert(law.id()).second);              // ids and equations are unique keys
      BOOST_TEST(equations.insert(law.equations()).second);
      BOOST_TEST((Law::find(law.id()) == law));
      BOOST_TEST((Law::find(law.equations()) == law));
      BOOST_TEST((law.state_count() == 0 || law.state_count() == 2));
      const LawStates start = law.initial_states();
      if (law.state_count() == 2)
        BOOST_TEST((start == LawStates(1.0, 0.0)));  // sec. 5: s(0) = 1, ω0(0) = 0
      else
        BOOST_TEST((start == LawStates::Zero()));
      // 4 components for the quaternion forms (1.3), (1.4); 3 for the vector forms (1.1), (1.2).
      const std::string form = law.reference_form();
      BOOST_TEST(law.error_dimension() == (form == "(1.3)" || form == "(1.4)" ? 4 : 3));
      // The catalogue's gain count is what LawGains packs for the law's structure.
      BOOST_TEST(law.entry().gain_count == test::gains_for(law, kGains).size());
    }
  }
}

BOOST_AUTO_TEST_CASE(catalogue_is_ordered_by_equation_numbers) {
  const std::vector<Law> laws = test::every_law();
  for (std::size_t i = 1; i < laws.size(); ++i)
    BOOST_TEST((first_equation(laws[i - 1]) < first_equation(laws[i])),
               laws[i - 1].equations() << " should come before " << laws[i].equations());
}

BOOST_AUTO_TEST_CASE(unknown_law_is_named_with_the_catalogues_ids) {
  std::vector<std::string> fragments{"unknown law '(9.9)'"};
  for (const Law& law : test::every_law()) fragments.push_back(law.id());
  try {
    Law::find("(9.9)");
    BOOST_ERROR("expected std::invalid_argument for an unknown law");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& f : fragments)
      BOOST_TEST(what.find(f) != std::string::npos, "\"" << what << "\" should contain \"" << f << "\"");
  }
}

BOOST_AUTO_TEST_CASE(the_papers_two_algorithms_keep_their_printed_numbers) {
  // Specific laws on purpose: the paper prints these equation numbers and reference forms, and the
  // command line, docs and cross-check keys refer to them; nothing in the catalogue can check that.
  const Law delta = Law::find("law_5_1_5_6");
  BOOST_TEST(std::string(delta.equations()) == "(5.1)-(5.6)");
  BOOST_TEST(std::string(delta.reference_form()) == "(1.3)");
  BOOST_TEST(delta.error_variable() == ErrorVariable::N);
  BOOST_TEST(delta.state_count() == 2);
  BOOST_TEST(delta.gain_structure() == GainStructure::scalar);
  const Law Delta = Law::find("(5.7)-(5.12)");
  BOOST_TEST(std::string(Delta.id()) == "law_5_7_5_12");
  BOOST_TEST(std::string(Delta.reference_form()) == "(1.4)");
  BOOST_TEST(Delta.error_variable() == ErrorVariable::N_star);
  BOOST_TEST(Delta.state_count() == 2);
  BOOST_TEST(Delta.gain_structure() == GainStructure::scalar);
}

BOOST_AUTO_TEST_CASE(torque_makes_the_body_accelerate_at_eps_x) {
  // (L1): U_X of the law (e.g. (5.6)/(5.12)) in Euler's equations with the same M gives ω̇_X = ε_X.
  const BodyState start = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawOutput out = law.evaluate(start.lambda, start.omega_x, p, LawStates(1.1, -0.3),
                                         test::gains_for(law, kGains), kJ, kM);
      const Eigen::Vector3d omega_dot = angular_acceleration(kJ, start.omega_x, out.torque, kM);
      BOOST_TEST((omega_dot - out.eps_x).norm() < 1e-13 * (1 + out.eps_x.norm()));
      BOOST_TEST(out.torque.norm() > 0.1);  // 170° error: a real torque, not a trivially zero one
      if (law.state_count() == 2)
        BOOST_TEST(out.state_rate[0] == 0.5 * 0.3 * 1.1, boost::test_tools::tolerance(1e-14));  // ṡ = −½ ω0 s
      else
        BOOST_TEST((out.state_rate == Eigen::Vector2d::Zero()));  // no states, no state rates
    }
  }
}

BOOST_AUTO_TEST_CASE(on_the_program_the_law_follows_it) {
  // λ = λ°, ω_X = ω_Z°, states at their start: zero error, so ε_X = ε_Z° and the states stay at rest.
  const ProgramSample p = kProgram.at(1.7);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawOutput out = law.evaluate(p.lambda, p.omega_z, p, law.initial_states(),
                                         test::gains_for(law, kGains), kJ, kM);
      BOOST_TEST((out.eps_x - p.eps_z).norm() < 1e-14);
      BOOST_TEST(std::abs(out.state_rate[0]) < 1e-15);
      BOOST_TEST(std::abs(out.state_rate[1]) < 1e-14);
      // ... and the law's error variable and its rate vanish there.
      const ErrorState e = law.error(p.lambda, p.omega_z, p, law.initial_states(),
                                     test::gains_for(law, kGains));
      BOOST_TEST(e.x.norm() < 1e-15);
      BOOST_TEST(e.x_dot.norm() < 1e-15);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_law_inputs_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BodyState st = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains g = test::gains_for(law, kGains);
      const LawStates z = law.initial_states();
      require_throw_naming(
          [&] { law.evaluate(Eigen::Quaterniond(0.9, 0, 0, 0), st.omega_x, p, z, g, kJ, kM); },
          {"lambda", "0.9"});
      require_throw_naming([&] { law.evaluate(st.lambda, {nan, 0, 0}, p, z, g, kJ, kM); },
                           {"omega_x", "nan"});
      ProgramSample bad = p;
      bad.lambda = Eigen::Quaterniond(1, 0, 1e-3, 0);
      require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, bad, z, g, kJ, kM); },
                           {"program lambda"});
      bad = p;
      bad.omega_z.y() = HUGE_VAL;
      require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, bad, z, g, kJ, kM); },
                           {"program omega_z", "inf"});
      bad = p;
      bad.eps_z.z() = nan;
      require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, bad, z, g, kJ, kM); },
                           {"program eps_z", "nan"});
      require_throw_naming(
          [&] { law.evaluate(st.lambda, st.omega_x, p, z, g, kJ, {0, -HUGE_VAL, 0}); },
          {"M", "-inf"});
      // The error kernel makes the same checks.
      require_throw_naming([&] { law.error(st.lambda, {0, nan, 0}, p, z, g); }, {"omega_x", "nan"});
      if (law.state_count() == 2) {
        require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, p, LawStates(0.0, 0), g, kJ, kM); },
                             {"s", "0"});
        require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, p, LawStates(1, nan), g, kJ, kM); },
                             {"omega0", "nan"});
        require_throw_naming([&] { law.error(st.lambda, st.omega_x, p, LawStates(-2.0, 0), g); },
                             {"s", "-2"});
      } else {
        // Unused state entries are not inputs (they stay 0).
        BOOST_CHECK_NO_THROW(law.evaluate(st.lambda, st.omega_x, p, LawStates::Zero(), g, kJ, kM));
      }
      // Gains of another structure than the law's are refused, naming the law.
      const LawGains other = law.gain_structure() == GainStructure::scalar
                                 ? LawGains::quaternion({1.2, 0, 0, 0}, {0.8, 0, 0, 0})
                                 : LawGains(kGains);
      require_throw_naming([&] { law.evaluate(st.lambda, st.omega_x, p, z, other, kJ, kM); },
                           {law.id(), to_string(law.gain_structure()), "gains"});
      require_throw_naming([&] { law.error(st.lambda, st.omega_x, p, z, other); },
                           {law.id(), to_string(law.gain_structure()), "gains"});
    }
  }
}

BOOST_AUTO_TEST_CASE(non_finite_kernel_output_is_an_error_not_a_torque) {
  // Finite but huge rates overflow inside the kernel (|ω|² ~ 1e400): reported, never returned.
  const BodyState st = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.0);
  for (const Law& law : test::every_law())
    require_throw_naming<std::runtime_error>(
        [&] {
          law.evaluate(st.lambda, {1e200, 0, 0}, p, law.initial_states(),
                       test::gains_for(law, kGains), kJ, kM);
        },
        {"returned non-finite", law.equations()});
}

BOOST_AUTO_TEST_CASE(a_quaternion_within_the_unit_tolerance_enters_the_kernel_normalized) {
  // λ, λ° or both off unit by 5e-10 (within unit_quaternion_tolerance): the same torque as at the
  // unit quaternions to rounding, while the kernel itself, given them as they are, is off by
  // 1e-10 to 5e-9 — so the test fails if Law::evaluate skipped the normalization. At the 170°
  // scenario start on the coning program. A law whose torque does not depend on the norms (a
  // ratio such as Θ = ν_v/ν0 with the program at rest in it) is reported, not failed; most are not.
  const BodyState st = test::scenario_start(kProgram);
  const ProgramSample p = kProgram.at(0.4);
  const LawStates z(1.1, -0.3);
  std::size_t sensitive = 0, laws = 0;
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains g = test::gains_for(law, kGains);
      const Eigen::Vector3d unit = law.evaluate(st.lambda, st.omega_x, p, z, g, kJ, kM).torque;
      double worst_normalized = 0, largest_raw = 0;
      for (const auto& [body, program] : {std::pair{1 + 5e-10, 1.0}, std::pair{1.0, 1 - 5e-10}, std::pair{1 + 5e-10, 1 + 5e-10}}) {
        ProgramSample scaled_p = p;
        scaled_p.lambda.coeffs() *= program;
        Eigen::Quaterniond scaled_lambda = st.lambda;
        scaled_lambda.coeffs() *= body;
        BOOST_TEST_REQUIRE(std::abs(scaled_lambda.norm() - 1) <= unit_quaternion_tolerance);
        const Eigen::Vector3d normalized = law.evaluate(scaled_lambda, st.omega_x, scaled_p, z, g, kJ, kM).torque;
        // The generated kernel on the scaled quaternions as they are.
        generated::LawInputs in{};
        for (int i = 0; i < 4; ++i) {
          in.lambda[i] = i == 0 ? scaled_lambda.w() : scaled_lambda.vec()[i - 1];
          in.lambda_p[i] = i == 0 ? scaled_p.lambda.w() : scaled_p.lambda.vec()[i - 1];
        }
        for (int i = 0; i < 3; ++i)
          in.omega_x[i] = st.omega_x[i], in.omega_z[i] = p.omega_z[i], in.eps_z[i] = p.eps_z[i], in.M[i] = kM[i];
        const std::array<double, 6> J = kJ.packed();
        for (int i = 0; i < 6; ++i) in.J[i] = J[i];
        generated::LawOutputs out{};
        law.entry().kernel(in, g.packed(), z.data(), &out);
        const Eigen::Vector3d raw(out.torque[0], out.torque[1], out.torque[2]);
        worst_normalized = std::max(worst_normalized, (normalized - unit).norm() / unit.norm());
        largest_raw = std::max(largest_raw, (raw - unit).norm() / unit.norm());
      }
      BOOST_TEST_MESSAGE(test::label(law) << ": |U(off-unit) - U(unit)| / |U| = " << worst_normalized
                                          << " through Law::evaluate, " << largest_raw << " through the raw kernel");
      // Measured up to 1.25e-15 (rounding of the scaled input); asserted at 3e-15.
      BOOST_TEST(worst_normalized < 3e-15);
      BOOST_TEST(largest_raw < 1e-8);  // the raw difference is the norm's first-order effect, no more
      sensitive += largest_raw > 5e-11;
      ++laws;
    }
  }
  BOOST_TEST_MESSAGE(sensitive << " of " << laws << " laws' torques depend on the quaternions' norms");
  BOOST_TEST(sensitive * 4 >= laws * 3);
}

BOOST_AUTO_TEST_CASE(the_torque_turns_the_body_towards_the_program_not_away) {
  // λ = λ°∘exp(u φ/2), φ = 1e-3 rad, body and program at rest, states at their start: every law's
  // reference form linearizes to ẍ = −q0 x with x ≈ (φ/2) u, so ε_X ≈ −q0 φ u (body axes). The
  // roles of λ and λ° matter: swapped, the error and ε_X change sign (deviation 2). Measured
  // relative deviation from −q0 φ u: 1.7e-7 (≈ φ²/6); asserted at 5e-7.
  const Eigen::Vector3d u = Eigen::Vector3d(1, -2, 0.5).normalized();
  const double phi = 1e-3;
  const ProgramSample p{kProgram.at(0.0).lambda, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const Eigen::Quaterniond lambda = p.lambda * Eigen::Quaterniond(Eigen::AngleAxisd(phi, u));
  const Eigen::Vector3d expected = -kGains.q0() * phi * u;
  double worst = 0;
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawOutput out = law.evaluate(lambda, Eigen::Vector3d::Zero(), p, law.initial_states(),
                                         test::gains_for(law, kGains), kJ, kM);
      const double deviation = (out.eps_x - expected).norm() / expected.norm();
      worst = std::max(worst, deviation);
      BOOST_TEST(deviation < 5e-7);
    }
  }
  BOOST_TEST_MESSAGE("eps_X vs -q0 phi u at phi = 1e-3: worst relative deviation " << worst);
}
