#define BOOST_TEST_MODULE runtime_onboard
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_singular_support.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const ScalarGains kGains(1.2, 0.8);
const double kTEnd = 15.0;
// A singular law starts from a larger variable (Θ(0) = tan 75° e for the Gibbs-vector laws), so its
// transient needs longer to reach the O(dt) floor the convergence test measures.
double t_end(const Law& law) { return law.singular_at_180() ? 2 * kTEnd : kTEnd; }

struct Gap {
  double mu = 0;      // max |μ_onboard − μ_continuous| at common times
  double state = 0;   // max |λ_onboard − λ_continuous| + |ω_onboard − ω_continuous|
  double final_angle = 0;
};

// The onboard loop at step dt against the continuous law, on the continuous run's 0.1 s grid.
Gap gap(const Law& law, double dt) {
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program, test::scenario_angle_deg(law));
  const ExternalTorque M = test::scenario_disturbance(J);
  const LoopSetup setup{law, test::gains_for(law, kGains), J};
  const double grid = 0.1;
  const std::vector<LoopSample> cont = simulate_closed_loop(setup, program, M, start, t_end(law), grid);
  const std::vector<LoopSample> onboard =
      simulate_onboard(setup, program, M, start, t_end(law), dt, {1e-11, 1e-11});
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

BOOST_AUTO_TEST_CASE(onboard_loop_tracks_a_moving_program_first_order_in_dt_by_its_held_torque) {
  // 50 Hz and 100 Hz on the coning program. The torque is held over each step (zero-order hold),
  // so against the continuous law the loop is first order whatever the attitude propagation: the
  // gap should halve with dt (ratio → 2). The propagation itself is second order (coning
  // increment, RK4 of s, ω0 on the interpolated rate): its offset at rest is measured in
  // tests/test_runtime_onboard_flight.cpp.
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const Gap coarse = gap(law, 0.02);
      const Gap fine = gap(law, 0.01);
      const double ratio_mu = coarse.mu / fine.mu;
      const double ratio_state = coarse.state / fine.state;
      BOOST_TEST_MESSAGE(test::label(law) << ": dt 0.02: |dmu| " << coarse.mu << ", |dx| " << coarse.state
                                      << "; dt 0.01: |dmu| " << fine.mu << ", |dx| " << fine.state
                                      << "; ratios " << ratio_mu << ", " << ratio_state
                                      << "; final angle " << coarse.final_angle << ", " << fine.final_angle);
      // Converged from 170° (150°) onto the moving program, to the O(dt) floor the ratio below
      // measures: at 50 Hz 0.0026 to 0.0033 rad for every law (0.0099 with the held-rate
      // propagation this controller had before).
      BOOST_TEST(coarse.final_angle < 5e-3);
      BOOST_TEST(fine.final_angle < 2.5e-3);
      // What is left after convergence on a moving program is the held torque's O(dt) lag.
      BOOST_TEST(coarse.final_angle / fine.final_angle > 1.8);
      BOOST_TEST(coarse.final_angle / fine.final_angle < 2.2);
      BOOST_TEST(coarse.mu < 0.05);
      BOOST_TEST(ratio_mu > 1.8);
      BOOST_TEST(ratio_mu < 2.2);
      BOOST_TEST(ratio_state > 1.8);
      BOOST_TEST(ratio_state < 2.2);
    }
  }
}

BOOST_AUTO_TEST_CASE(controller_starts_at_s_1_omega0_0_and_integrates_the_attitude) {
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      OnboardController c(law, test::gains_for(law, kGains), InertiaTensor(test::scenario_inertia()),
                          start.lambda);
      BOOST_TEST((c.law() == law));
      if (law.state_count() == 2) {
        BOOST_TEST(c.s() == 1.0);  // sec. 5
        BOOST_TEST(c.omega0() == 0.0);
      } else {
        BOOST_TEST((c.states() == LawStates::Zero()));
      }
      BOOST_TEST((c.lambda().coeffs() - start.lambda.coeffs()).norm() == 0.0);
      // With a constant rate, 100 samples dt apart (99 intervals: the first sample starts the run)
      // give exactly λ∘exp(99 ω dt / 2), whatever the torques: the coning term vanishes.
      const Eigen::Vector3d omega(0.3, -0.2, 0.1);
      const double dt = 0.01;
      for (int k = 0; k < 100; ++k)
        c.update(dt, omega, program.at(k * dt), Eigen::Vector3d::Zero());
      const Eigen::Quaterniond expected = start.lambda * rotation_increment(omega, 99 * dt);
      BOOST_TEST((c.lambda().coeffs() - expected.coeffs()).norm() < 1e-14);
      if (law.state_count() == 2) {  // the states moved: (5.3)/(5.9) were integrated
        BOOST_TEST(c.s() != 1.0);
        BOOST_TEST(c.omega0() != 0.0);
      } else {
        BOOST_TEST((c.states() == LawStates::Zero()));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_controller_inputs_are_named) {
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  const InertiaTensor J(test::scenario_inertia());
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = test::gains_for(law, kGains);
      require_throw_naming(
          [&] { OnboardController(law, gains, J, Eigen::Quaterniond(0, 0, 0, 0)); },
          {"lambda0", "(0, 0, 0, 0)"});
      const LawGains other = law.gain_structure() == GainStructure::scalar
                                 ? LawGains::quaternion({1.2, 0, 0, 0}, {0.8, 0, 0, 0})
                                 : LawGains(kGains);
      require_throw_naming([&] { OnboardController(law, other, J, start.lambda); },
                           {law.id(), "gains"});
      OnboardController c(law, gains, J, start.lambda);
      const ProgramSample p0 = program.at(0.0), p1 = program.at(0.01);
      require_throw_naming([&] { c.update(0.0, start.omega_x, p0, Eigen::Vector3d::Zero()); },
                           {"dt", "0"});
      require_throw_naming(
          [&] { c.update(0.01, {std::nan(""), 0, 0}, p0, Eigen::Vector3d::Zero()); },
          {"omega_x", "nan"});
      c.update(0.01, start.omega_x, p0, Eigen::Vector3d::Zero());  // the run's first sample
      ProgramSample flipped = p1;
      flipped.lambda.coeffs() = -p1.lambda.coeffs();
      require_throw_naming([&] { c.update(0.01, start.omega_x, flipped, Eigen::Vector3d::Zero()); },
                           {"continuous", "dot product"});
      // A rejected step leaves the state untouched (the first sample advanced nothing).
      BOOST_TEST((c.states() == law.initial_states()));
      BOOST_TEST((c.lambda().coeffs() - start.lambda.coeffs()).norm() == 0.0);
      require_throw_naming(
          [&] { simulate_onboard({law, gains, J}, program, test::scenario_disturbance(J), start, 1.0,
                                 -0.01); },
          {"dt", "-0.01"});
    }
  }
}

namespace {

// Bit-for-bit equality of the controller's λ and states with a snapshot.
void require_unchanged(const OnboardController& c, const Eigen::Quaterniond& lambda,
                       const LawStates& states) {
  for (int i = 0; i < 4; ++i) BOOST_TEST(c.lambda().coeffs()[i] == lambda.coeffs()[i]);
  BOOST_TEST(c.s() == states[0]);
  BOOST_TEST(c.omega0() == states[1]);
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_refused_step_changes_nothing_and_the_controller_goes_on) {
  // Inputs the controller refuses as the caller's (std::invalid_argument naming the value): a dt
  // above the bound for a fast measured rate (1 s, 1e6 s at ~270 rad/s: the bound is ~1.8 ms), a
  // rate beyond max_rate. The controller is left exactly as it was and then takes the same step a
  // twin that never saw the failed calls takes. Laws with the controller states s, omega0.
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program);
  const InertiaTensor J(test::scenario_inertia());
  const double dt = 0.01;
  const auto regular = test::laws_with([](const Law& l) { return l.state_count() == 2; },
                                       "with the controller states s, omega0");
  for (const Law& law : regular) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      OnboardController c(law, test::gains_for(law, kGains), J, start.lambda);
      // A few ordinary steps first, so that s, ω0 and λ are not their start values.
      for (int k = 0; k < 20; ++k)
        c.update(dt, start.omega_x, program.at(k * dt), Eigen::Vector3d::Zero());
      const ProgramSample p_t = program.at(20 * dt);
      BOOST_TEST(c.s() != 1.0);
      BOOST_TEST(c.omega0() != 0.0);
      const Eigen::Quaterniond lambda_before = c.lambda();
      const LawStates states_before = c.states();

      const Eigen::Vector3d fast = 1000 * start.omega_x;  // |ω| ≈ 270 rad/s: finite, accepted
      for (double long_dt : {1.0, 1e6}) {
        require_throw_naming([&] { c.update(long_dt, fast, p_t, Eigen::Vector3d::Zero()); },
                             {"dt = " + format_number(long_dt), "bound", "|omega_x| = "});
        require_unchanged(c, lambda_before, states_before);
      }
      require_throw_naming([&] { c.update(dt, {1e200, 0, 0}, p_t, Eigen::Vector3d::Zero()); },
                           {"omega_x", "1e+200"});
      require_unchanged(c, lambda_before, states_before);

      OnboardController twin(law, test::gains_for(law, kGains), J, start.lambda);
      for (int k = 0; k < 20; ++k)
        twin.update(dt, start.omega_x, program.at(k * dt), Eigen::Vector3d::Zero());
      Eigen::Vector3d torque = Eigen::Vector3d::Zero();
      BOOST_CHECK_NO_THROW(torque = c.update(dt, start.omega_x, p_t, Eigen::Vector3d::Zero()));
      const Eigen::Vector3d twin_torque = twin.update(dt, start.omega_x, p_t, Eigen::Vector3d::Zero());
      BOOST_TEST(torque.norm() > 0.1);
      BOOST_TEST((c.lambda().coeffs() != lambda_before.coeffs()));
      BOOST_TEST(c.s() != states_before[0]);
      for (int i = 0; i < 3; ++i) BOOST_TEST(torque[i] == twin_torque[i]);
      require_unchanged(c, twin.lambda(), twin.states());
    }
  }
}

// Singular laws fail safe; regular laws go through φ = 180° and beyond (law.hpp). Every law of the
// catalogue, by its property; the probe law (ν*_v) runs the singular checks in
// test_probe_law_runtime.cpp while the catalogue has no singular law.
BOOST_AUTO_TEST_CASE(singular_laws_refuse_near_180_and_regular_laws_do_not) {
  const ConingProgram program = test::scenario_program();
  const InertiaTensor J(test::scenario_inertia());
  const ProgramSample p0 = program.at(0.0);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = test::gains_for(law, kGains);
      BOOST_TEST(law.singular_at_180() == !test::has_regular_error(law));
      BOOST_TEST(law.singularity_margin() == Law::default_singularity_margin);
      if (law.singular_at_180()) {
        test::check_singular_law_refuses_near_180(law, gains);
        test::check_onboard_refuses_near_180(law, gains);
        continue;
      }
      // Regular: finite torques at 179.99°, exactly 180° and 200° (ν0 < 0), whatever the margin.
      const Law strict = law.with_singularity_margin(0.999);
      for (double phi : {179.99, 180.0, 200.0}) {
        const BodyState st = test::start_at(program, phi);
        for (const Law& l : {law, strict}) {
          const LawOutput out = l.evaluate(st.lambda, st.omega_x, p0, law.initial_states(), gains, J,
                                           Eigen::Vector3d::Zero());
          BOOST_TEST(out.torque.allFinite());
          BOOST_TEST(out.torque.norm() > 0.1);
          BOOST_TEST(l.error(st.lambda, st.omega_x, p0, law.initial_states(), gains).x.allFinite());
        }
      }
      // ... and the onboard controller runs there.
      OnboardController c(strict, gains, J, test::start_at(program, 180.0).lambda);
      BOOST_CHECK_NO_THROW(c.update(0.01, Eigen::Vector3d(0.01, 0, 0), p0, Eigen::Vector3d::Zero()));
    }
  }
}

BOOST_AUTO_TEST_CASE(the_singularity_margin_is_checked) {
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      for (double bad : {-1e-3, 1.0, 2.5, std::nan(""), HUGE_VAL})
        require_throw_naming([&] { (void)law.with_singularity_margin(bad); },
                             {"singularity margin", law.id(), format_number(bad)});
      BOOST_TEST(law.with_singularity_margin(0.0).singularity_margin() == 0.0);
      BOOST_TEST(law.with_singularity_margin(0.5).singularity_margin() == 0.5);
      BOOST_TEST(law.singularity_margin() == 1e-3);  // the value it was called on is unchanged
    }
  }
}

BOOST_AUTO_TEST_CASE(laws_converge_from_their_limits_in_the_continuous_loop) {
  // Singular laws from 150°; regular laws from 179.99° and from 200° (ν0 < 0). The loop starts on
  // λ°(0)'s hemisphere (its λ(0) has ν0 ≥ 0: from 200° that is −λ(0), 160° the short way round),
  // so N (N*) → +1 ends at ν0 = +1 on the loop's quaternion.
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = test::gains_for(law, kGains);
      const std::vector<double> starts =
          law.singular_at_180() ? std::vector<double>{150.0} : std::vector<double>{179.99, 200.0};
      for (double phi : starts) {
        const test::Convergence r = test::converge_from(law, gains, phi, 60.0);
        BOOST_TEST_MESSAGE(test::label(law) << " from " << phi << " deg: nu0 " << r.initial_nu0
                                            << " -> " << r.final_nu0 << ", |mu| " << r.initial_mu
                                            << " -> " << r.final_mu);
        BOOST_TEST(r.final_mu < 1e-6 * r.initial_mu, "from " << phi << " deg");
        BOOST_TEST(std::abs(r.final_nu0 - 1.0) < 1e-9, "from " << phi << " deg: final nu0 " << r.final_nu0);
        BOOST_TEST(r.first_sample_nu0 >= 0.0);
        BOOST_TEST(std::abs(r.first_sample_nu0) == std::abs(r.initial_nu0), boost::test_tools::tolerance(1e-12));
        if (phi > 180) BOOST_TEST(r.initial_nu0 < -0.1);
      }
    }
  }
}
