#define BOOST_TEST_MODULE runtime_onboard_plant
// The sampled loop's plant step (plant_step.hpp) against an independent tight integration, and
// fly_onboard (onboard_loop.hpp): its samples are simulate_onboard's, its gyro is what the
// controller sees, a non-finite gyro output is the caller's error.
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

namespace odeint = boost::numeric::odeint;

// The reference: (5.1) and Euler's equations under the same held torque, Odeint's controlled
// fehlberg78 at 1e-13 with its own step control from dt/16.
PlantState reference_step(const InertiaTensor& J, const ExternalTorque& M, const Eigen::Vector3d& U,
                          PlantState x, double t0, double t1) {
  const auto body = [&](const PlantState& y, PlantState& dy, double t) {
    const Eigen::Quaterniond lambda(y[0], y[1], y[2], y[3]);
    const Eigen::Vector3d omega(y[4], y[5], y[6]);
    const Eigen::Vector4d l = attitude_rate(lambda, omega);
    const Eigen::Vector3d w = angular_acceleration(J, omega, U, M(t, lambda.normalized(), omega));
    for (int i = 0; i < 4; ++i) dy[i] = l[i];
    for (int i = 0; i < 3; ++i) dy[4 + i] = w[i];
  };
  auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<PlantState>>(1e-13, 1e-13);
  odeint::integrate_adaptive(stepper, body, x, t0, t1, (t1 - t0) / 16);
  return x;
}

double state_gap(const PlantState& a, const PlantState& b) {
  double gap = 0;
  for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, std::abs(a[i] - b[i]));
  return gap;
}

Eigen::Matrix3d diagonal(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

}  // namespace

BOOST_AUTO_TEST_CASE(one_held_torque_interval_is_within_5e_14_of_a_tight_integration) {
  // Tumbling bodies at 100 Hz: rates up to 4 rad/s about skew axes, three inertias (the scenario's
  // non-diagonal J, a near-symmetric and a strongly asymmetric one), the scenario's t-, λ- and
  // ω-dependent M, a torque that changes at every interval. 400 intervals each, every one started
  // from the reference state and compared at its end, at the loop's default tolerances.
  const double dt = 0.01;
  const std::vector<Eigen::Matrix3d> inertias{test::scenario_inertia(), diagonal(10, 10.5, 4),
                                              diagonal(20, 12, 9)};
  const std::vector<Eigen::Vector3d> rates{{0.1, -0.05, 0.02}, {1.0, 0.5, -0.8}, {-2.5, 2.0, 1.5}};
  double worst = 0;
  int intervals = 0, bisected = 0;
  for (const Eigen::Matrix3d& Jm : inertias) {
    const InertiaTensor J(Jm);
    const ExternalTorque M = test::scenario_disturbance(J);
    for (const Eigen::Vector3d& w0 : rates) {
      const Eigen::Quaterniond l0(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()));
      PlantState x{l0.w(), l0.x(), l0.y(), l0.z(), w0[0], w0[1], w0[2]};
      for (int k = 0; k < 400; ++k) {
        const double t0 = k * dt, t1 = (k + 1) * dt;
        const Eigen::Vector3d U = 2.0 * Eigen::Vector3d(std::sin(0.7 * k), std::cos(1.3 * k), std::sin(2.9 * k));
        const PlantState expected = reference_step(J, M, U, x, t0, t1);
        PlantState got = x;
        const int steps = propagate_plant(J, M, U, got, t0, t1, {});
        BOOST_TEST(steps >= 1);
        bisected += steps > 1;
        worst = std::max(worst, state_gap(got, expected));
        ++intervals;
        x = expected;
      }
      const double omega = std::sqrt(x[4] * x[4] + x[5] * x[5] + x[6] * x[6]);
      BOOST_TEST_MESSAGE("|omega(0)| " << w0.norm() << " -> " << omega << " rad/s");
    }
  }
  BOOST_TEST_MESSAGE("plant step vs fehlberg78 at 1e-13: worst " << worst << " over " << intervals
                                                                 << " intervals, " << bisected << " bisected");
  BOOST_TEST(intervals == 3 * 3 * 400);
  BOOST_TEST(worst <= 5e-14);  // measured 9.1e-15
}

BOOST_AUTO_TEST_CASE(the_carried_first_stage_is_the_evaluated_one) {
  // Consecutive intervals under a torque that changes at every one: ẋ carried from each
  // interval's end (shifted by J⁻¹ ΔU) gives the same states as evaluating it afresh, and both stay
  // near the tight integration of the whole run, at the loop's and at the campaigns' tolerances
  // (which bisect some intervals: the carry across a bisection is exercised too). Bounds per
  // tolerance, under 10x the measured figures: carried vs fresh 8.9e-16 and 2.8e-17, against the
  // tight run 5.1e-13 and 3.4e-14.
  const double dt = 0.01;
  const InertiaTensor J(test::scenario_inertia());
  const ExternalTorque M = test::scenario_disturbance(J);
  for (const IntegrationTolerances tol : {IntegrationTolerances{}, IntegrationTolerances{1e-14, 1e-14}}) {
    PlantState fresh{1, 0, 0, 0, 2.0, -1.5, 1.0}, carried = fresh, reference = fresh;
    PlantRate rate;
    int pieces = 0;
    double gap = 0, drift = 0;
    for (int k = 0; k < 300; ++k) {
      const double t0 = k * dt, t1 = (k + 1) * dt;
      const Eigen::Vector3d U = 3.0 * Eigen::Vector3d(std::sin(0.9 * k), std::cos(1.7 * k), std::sin(0.4 * k));
      reference = reference_step(J, M, U, reference, t0, t1);
      propagate_plant(J, M, U, fresh, t0, t1, tol);
      pieces += propagate_plant(J, M, U, carried, t0, t1, tol, &rate);
      BOOST_TEST(rate.known);
      BOOST_TEST(rate.t == t1);
      gap = std::max(gap, state_gap(fresh, carried));
      drift = std::max(drift, state_gap(carried, reference));
    }
    BOOST_TEST_MESSAGE("carried vs fresh first stage: " << gap << ", vs the tight run " << drift << ", " << pieces << " pieces");
    const bool tight = tol.abs_tol < 1e-13;
    BOOST_TEST(gap <= (tight ? 2e-16 : 5e-15));
    BOOST_TEST(drift <= (tight ? 3e-13 : 5e-12));
    if (tol.abs_tol < 1e-13) BOOST_TEST(pieces > 300);
  }
}

BOOST_AUTO_TEST_CASE(a_missed_tolerance_is_met_by_bisecting) {
  // 8 rad/s over 0.05 s with a loose abs tolerance is one step; at 1e-14 the interval is split,
  // and the result is still the tight integration's.
  const InertiaTensor J(test::scenario_inertia());
  const ExternalTorque M = test::scenario_disturbance(J);
  const Eigen::Vector3d U(1, -2, 0.5);
  const PlantState x0{1, 0, 0, 0, 5.0, -4.0, 4.5};
  const PlantState expected = reference_step(J, M, U, x0, 0.0, 0.05);
  PlantState loose = x0, tight = x0;
  BOOST_TEST(propagate_plant(J, M, U, loose, 0.0, 0.05, {1e-6, 1e-6}) == 1);
  BOOST_TEST(propagate_plant(J, M, U, tight, 0.0, 0.05, {1e-14, 1e-14}) > 1);
  BOOST_TEST(state_gap(tight, expected) <= 1e-12);
  BOOST_TEST(state_gap(tight, expected) < state_gap(loose, expected));
}

namespace {

const ScalarGains kGains(1.0, 0.25);

// Every field, bit for bit.
void require_same(const LoopSample& a, const LoopSample& b) {
  BOOST_TEST(a.t == b.t);
  BOOST_TEST((a.lambda.coeffs() == b.lambda.coeffs()));
  BOOST_TEST((a.omega_x == b.omega_x));
  BOOST_TEST(a.s == b.s);
  BOOST_TEST(a.omega0 == b.omega0);
  BOOST_TEST((a.torque == b.torque));
  BOOST_TEST((a.mu == b.mu));
  BOOST_TEST(a.norm_drift == b.norm_drift);
}

}  // namespace

BOOST_AUTO_TEST_CASE(fly_onboard_observes_the_samples_simulate_onboard_returns) {
  const InertiaTensor J(test::scenario_inertia());
  const ConingProgram program = test::scenario_program();
  const BodyState start = test::scenario_start(program, 120.0);
  const ExternalTorque M = test::scenario_disturbance(J);
  const RateSensor exact = [](double, const Eigen::Vector3d& omega) { return omega; };
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LoopSetup setup{law, test::gains_for(law, kGains), J};
      const std::vector<LoopSample> stored = simulate_onboard(setup, program, M, start, 5.0, 0.01);
      for (const RateSensor& gyro : {RateSensor(), exact}) {
        std::vector<LoopSample> seen;
        fly_onboard(setup, program, M, start, 5.0, 0.01, gyro,
                    [&](const LoopSample& s) { seen.push_back(s); });
        BOOST_TEST(seen.size() == stored.size());
        BOOST_TEST(stored.size() == 501u);
        for (std::size_t i = 0; i < std::min(seen.size(), stored.size()); ++i) require_same(seen[i], stored[i]);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(a_gyro_bias_is_what_the_controller_sees) {
  // At rest on a rest program with no disturbance: the exact rate leaves the body where it is; a
  // gyro biased by b makes the controller null the measured rate, so the body turns at −b (its
  // own attitude, integrated from the biased rate, stays on λ°) and walks off by about |b| t.
  const InertiaTensor J(test::scenario_inertia());
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0, 1, 1).normalized()));
  const RestProgram rest(target);
  const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d::Zero();
  };
  const BodyState start{target, Eigen::Vector3d::Zero()};
  const Eigen::Vector3d b(2e-3, -1e-3, 1.5e-3);
  const double t_end = 100.0;
  const RateSensor biased = [&](double, const Eigen::Vector3d& omega) { return Eigen::Vector3d(omega + b); };
  const auto law = Law::find("(5.7)-(5.12)");
  const LoopSetup setup{law, kGains, J};
  for (const RateSensor& gyro : {RateSensor(), biased}) {
    LoopSample last{};
    double seen_t = -1;
    fly_onboard(setup, rest, none, start, t_end, 0.01, gyro, [&](const LoopSample& s) {
      BOOST_TEST(s.t > seen_t);  // in time order
      seen_t = s.t;
      last = s;
    });
    BOOST_TEST(last.t == t_end, boost::test_tools::tolerance(1e-12));
    const Eigen::Quaterniond offset = target.conjugate() * last.lambda;
    const double angle = test::error_angle(last.lambda, target);
    if (!gyro) {
      BOOST_TEST(2 * offset.vec().norm() < 1e-12);  // the angle, without acos' 1e-8 floor at 0
      BOOST_TEST(last.omega_x.norm() < 1e-12);
      continue;
    }
    // The true rate (omega_x is the body's, not the gyro's) has settled on −b, and the walk is
    // |b| t less the lag of the transient (seconds at p0 = 1, q0 = 0.25), about −b.
    BOOST_TEST_MESSAGE("bias " << b.norm() << " rad/s: angle " << angle << " rad after " << t_end
                               << " s, omega_x + b " << (last.omega_x + b).norm());
    BOOST_TEST((last.omega_x + b).norm() < 2e-12 * b.norm());  // measured 6.2e-16 = 2.3e-13 |b|
    BOOST_TEST(angle > 0.85 * b.norm() * t_end);
    BOOST_TEST(angle < 1.01 * b.norm() * t_end);
    const Eigen::Vector3d axis = (offset.w() < 0 ? -1.0 : 1.0) * offset.vec().normalized();
    BOOST_TEST(axis.dot(-b.normalized()) > 0.999);
  }
}

BOOST_AUTO_TEST_CASE(a_non_finite_gyro_output_is_the_callers_error) {
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const ExternalTorque none = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d::Zero();
  };
  const BodyState start{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.01, 0, 0)};
  const LoopSetup setup{Law::find("(5.7)-(5.12)"), kGains, J};
  const double dt = 0.01;
  const double t_bad = static_cast<double>(50) * dt;  // the loop's t_k for k = 50
  const RateSensor failing = [&](double t, const Eigen::Vector3d& omega) {
    return t >= t_bad ? Eigen::Vector3d(omega[0], std::nan(""), 0) : omega;
  };
  std::size_t observed = 0;
  require_throw_naming<std::invalid_argument>(
      [&] { fly_onboard(setup, rest, none, start, 1.0, dt, failing, [&](const LoopSample&) { ++observed; }); },
      {"gyro rate", "nan", "t = " + format_number(t_bad) + " s"});
  BOOST_TEST(observed == 50u);  // the samples before it were handed on
}
