#define BOOST_TEST_MODULE runtime_first_order_deviation
// The first-order deviation of an imperfect loop from its reference form (first_order_deviation.hpp)
// against truths it does not compute itself:
//  - an inertia error on one principal axis, where the forced reference form is derived by hand
//    (below) and integrated here, for (5.1)-(5.6);
//  - the loops themselves: the continuous loop with a plant inertia J + δ ΔJ (a full ΔJ, a coning
//    program and a disturbance), the sampled loop at three rates (ε = dt) and with a gyro bias, where
//    (μ − μ_exact)/ε must tend to e(t) as ε → 0 with a residual of the next order;
//  - an actuator limit, whose first-order deviation is exactly zero above the transient's peak |U_X|.
// Each check is also run against a deliberately wrong prediction (the sensitivity's factor or sign
// changed, the forcing left out) and must reject it. The figures in comments are this suite's
// measurements (Release, x86-64); the tolerances leave a margin of about 10× where they bound an
// error, and of about 2× where they bound a ratio.
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/first_order_deviation.hpp"
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

using namespace etalon;

namespace {

namespace odeint = boost::numeric::odeint;

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

ExternalTorque no_torque() {
  return [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
}

// max_k |a_k − b_k| / max_k |b_k|.
double relative_gap(const std::vector<Eigen::Vector4d>& a, const std::vector<Eigen::Vector4d>& b) {
  BOOST_TEST_REQUIRE(a.size() == b.size());
  double gap = 0, size = 0;
  for (std::size_t k = 0; k < a.size(); ++k) gap = std::max(gap, (a[k] - b[k]).norm()), size = std::max(size, b[k].norm());
  return gap / size;
}

std::vector<Eigen::Vector4d> scaled(const std::vector<Eigen::Vector4d>& v, double c) {
  std::vector<Eigen::Vector4d> out;
  for (const Eigen::Vector4d& x : v) out.push_back(c * x);
  return out;
}

// (μ − μ_exact)/ε of a loop's samples.
std::vector<Eigen::Vector4d> loop_deviation(const std::vector<LoopSample>& samples, const LawTransient& exact, double eps) {
  std::vector<Eigen::Vector4d> out;
  for (const LoopSample& s : samples) out.push_back((s.mu - exact.mu(s.t)) / eps);
  return out;
}

LawTransient exact_of(const LoopSetup& setup, const ProgramMotion& program, const BodyState& start) {
  return LawTransient(setup.law, setup.gains,
                      transient_start(setup.law, setup.gains, start.lambda, start.omega_x, program.at(0),
                                      setup.law.initial_states()));
}

// The 179.99° tumble of examples/tumble-179.99deg-100hz.json: (5.7)-(5.12) at (1, 0.25), full J,
// a 1 rad/s tumble, the program at rest.
struct Tumble {
  Law law = Law::find("(5.7)-(5.12)");
  ScalarGains gains{1.0, 0.25};
  InertiaTensor J{[] {
    Eigen::Matrix3d m;
    m << 12, 0.8, -0.5, 0.8, 9, 0.3, -0.5, 0.3, 7;
    return m;
  }()};
  std::shared_ptr<const ProgramMotion> program =
      std::make_shared<RestProgram>(Eigen::Quaterniond(0.9800665778412416, 0.0, 0.14048043101898117, 0.14048043101898117));
  BodyState start{Eigen::Quaterniond(0.09205155642228603, 0.5810128359843414, -0.7941492948222822, 0.15256963300388346),
                  Eigen::Vector3d(0.259160527674408, 0.86386842558136, -0.43193421279068)};
  DesignScenario scenario() const { return {law, J, program, start, {}}; }
  LoopSetup setup() const { return {law, LawGains(gains), J}; }
};

}  // namespace

// One principal axis, (5.1)-(5.6), program at rest at the identity, λ = (cos φ/2, sin φ/2, 0, 0),
// ω_X = (w, 0, 0), J diagonal: the body stays on the axis and N = ν/s = (N0, N1, 0, 0). From
// 2Ṅ = (ω0 + δω_ξ)∘N (reconstruct_state), w = 2 (N0 Ṅ1 − N1 Ṅ0)/|N|², and ∂Ṅ/∂w = ½ (−N1, N0, 0, 0).
// The plant (1 + δ) J11 gets ẇ = ε_X/(1 + δ): ẇ − ε_X = −δ ε_X + O(δ²), with ε_X = ẇ on the exact
// transient,
//   ẇ = 2 [(N0 N̈1 − N1 N̈0)/|N|² − 2 (N0 Ṅ1 − N1 Ṅ0)(N·Ṅ)/|N|⁴],   N̈ = μ̈ = −p0 μ̇ − q0 μ,
// so e = ∂μ/∂δ obeys  ë + p0 ė + q0 e = −½ (−N1, N0, 0, 0) ẇ,  e(0) = ė(0) = 0 (μ does not depend on the
// plant). Integrated here along the closed-form μ_exact (ScalarTransient), beside the helper's e.
BOOST_AUTO_TEST_CASE(inertia_error_on_one_axis_is_the_hand_derived_forced_form) {
  const Law law = Law::find("(5.1)-(5.6)");
  const ScalarGains g(1.2, 0.8);
  const Eigen::Matrix3d J = Eigen::Vector3d(10, 14, 18).asDiagonal();
  const double phi0 = 1.5, w0 = 0.1, t_end = 30, step = 0.1;
  const BodyState start{Eigen::Quaterniond(std::cos(0.5 * phi0), std::sin(0.5 * phi0), 0, 0), Eigen::Vector3d(w0, 0, 0)};
  const auto program = std::make_shared<RestProgram>(kIdentity);
  const ScalarTransient mu(g, Eigen::Vector4d(std::cos(0.5 * phi0) - 1, std::sin(0.5 * phi0), 0, 0),
                           0.5 * w0 * Eigen::Vector4d(-std::sin(0.5 * phi0), std::cos(0.5 * phi0), 0, 0));
  // The hand-derived form, with the sensitivity G scaled by `g_factor` (1: the derivation; else a
  // wrong prediction, which the comparison must reject).
  const auto by_hand = [&](double g_factor) {
    std::vector<Eigen::Vector4d> e{Eigen::Vector4d::Zero()};
    std::array<double, 4> z{0, 0, 0, 0};  // e0, e1, ė0, ė1
    const auto rhs = [&](const std::array<double, 4>& x, std::array<double, 4>& dx, double t) {
      const Eigen::Vector4d m = mu.mu(t), md = mu.mu_dot(t), mdd = -g.p0() * md - g.q0() * m;
      const double N0 = 1 + m[0], N1 = m[1], n2 = N0 * N0 + N1 * N1;
      const double cross = N0 * md[1] - N1 * md[0], dot = N0 * md[0] + N1 * md[1];
      const double wd = 2 * ((N0 * mdd[1] - N1 * mdd[0]) / n2 - 2 * cross * dot / (n2 * n2));
      dx = {x[2], x[3], -g.p0() * x[2] - g.q0() * x[0] + g_factor * 0.5 * N1 * wd,
            -g.p0() * x[3] - g.q0() * x[1] - g_factor * 0.5 * N0 * wd};
    };
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<std::array<double, 4>>>(1e-13, 1e-13);
    for (int k = 1; k <= static_cast<int>(t_end / step + 0.5); ++k) {
      odeint::integrate_adaptive(stepper, rhs, z, (k - 1) * step, k * step, 1e-3);
      e.emplace_back(z[0], z[1], 0, 0);
    }
    return e;
  };
  const FirstOrderDeviation helper({law, InertiaTensor(J), program, start, {}}, LawGains(g),
                                   FirstOrderFactor::inertia(J), t_end, step);
  const auto truth = by_hand(1);
  const double gap = relative_gap(helper.deviation(), truth);
  const double wrong_half = relative_gap(scaled(helper.deviation(), 0.5), truth);
  const double wrong_sign = relative_gap(scaled(helper.deviation(), -1), truth);
  const double twice_g = relative_gap(helper.deviation(), by_hand(2));
  // The loop itself: the continuous loop with the plant's (1 + δ) J, (μ − μ_exact)/δ against e.
  LoopSetup setup{law, LawGains(g), InertiaTensor(J)};
  const LawTransient exact = exact_of(setup, *program, start);
  double residual[2];
  for (int i = 0; i < 2; ++i) {
    const double delta = i == 0 ? 1e-3 : 2e-3;
    setup.plant.inertia = InertiaTensor((1 + delta) * J);
    residual[i] = relative_gap(loop_deviation(simulate_closed_loop(setup, *program, no_torque(), start, t_end, step), exact, delta),
                               helper.deviation());
  }
  BOOST_TEST_MESSAGE("one axis, (5.1)-(5.6): D = " << helper.sensitivity() << " at t = " << helper.sensitivity_time()
                     << "; against the hand-derived form " << gap << " (x 1/2: " << wrong_half << ", sign: " << wrong_sign
                     << ", G doubled: " << twice_g << "); loop (mu - mu_exact)/delta against e at delta 1e-3: "
                     << residual[0] << ", 2e-3: " << residual[1] << " (ratio " << residual[1] / residual[0] << ")");
  // Measured: D = 0.18596 at t = 1.7 s; the helper against the hand-derived form 3.3e-10 (the two
  // integrations' tolerances); the wrong predictions 0.5 (half), 2 (sign), 0.5 (G doubled); the loop
  // 5.96e-4 at δ = 1e-3, 1.19e-3 at 2e-3 (ratio 1.9994: the next order).
  BOOST_TEST(gap < 5e-9);
  BOOST_TEST(wrong_half > 0.4);
  BOOST_TEST(wrong_sign > 1.5);
  BOOST_TEST(twice_g > 0.4);
  // (μ − μ_exact)/δ = e + O(δ): the residual doubles with δ.
  BOOST_TEST(residual[0] < 6e-3);
  BOOST_TEST(std::abs(residual[1] / residual[0] - 2) < 0.05);
  for (const Eigen::Vector4d& e : helper.deviation()) BOOST_TEST_REQUIRE(e.tail<2>().norm() < 1e-12);
}

// A full inertia error (ΔJ not proportional to J) on the demanding scenario: (5.7)-(5.12) on a
// coning program with a state- and time-dependent disturbance, the continuous loop.
BOOST_AUTO_TEST_CASE(full_inertia_error_on_a_moving_program_is_first_order) {
  const Law law = Law::find("(5.7)-(5.12)");
  const InertiaTensor J(test::scenario_inertia());
  const auto program = std::make_shared<ConingProgram>(test::scenario_program());
  const ExternalTorque M = test::scenario_disturbance(J);
  const BodyState start = test::scenario_start(*program);
  const ScalarGains g(1.0, 0.25);
  Eigen::Matrix3d dJ;
  dJ << 1.0, -0.4, 0.2, -0.4, -0.5, 0.3, 0.2, 0.3, 0.7;
  const double t_end = 40, step = 0.1;
  const FirstOrderDeviation e({law, J, program, start, M}, LawGains(g), FirstOrderFactor::inertia(dJ), t_end, step);
  const FirstOrderDeviation opposite({law, J, program, start, M}, LawGains(g), FirstOrderFactor::inertia(-dJ), t_end, step);
  LoopSetup setup{law, LawGains(g), J};
  const LawTransient exact = exact_of(setup, *program, start);
  double residual[2];
  for (int i = 0; i < 2; ++i) {
    const double delta = i == 0 ? 1e-3 : 2e-3;
    setup.plant.inertia = InertiaTensor(J.matrix() + delta * dJ);
    residual[i] = relative_gap(loop_deviation(simulate_closed_loop(setup, *program, M, start, t_end, step), exact, delta),
                               e.deviation());
  }
  setup.plant.inertia = InertiaTensor(J.matrix() + 1e-3 * dJ);
  const double wrong = relative_gap(loop_deviation(simulate_closed_loop(setup, *program, M, start, t_end, step), exact, 1e-3),
                                    opposite.deviation());
  BOOST_TEST_MESSAGE("full dJ, coning, disturbance: D = " << e.sensitivity() << " at t = " << e.sensitivity_time()
                     << " (" << e.evaluations() << " evaluations); loop residual at 1e-3 " << residual[0] << ", 2e-3 "
                     << residual[1] << "; against -dJ's prediction " << wrong);
  // Measured: D = 0.05267 at t = 4.5 s (2534 evaluations); residual 1.67e-4 at δ = 1e-3, 3.34e-4 at
  // 2e-3 (ratio 2.000); against −ΔJ's prediction 2.00003.
  BOOST_TEST(residual[0] < 2e-3);
  BOOST_TEST(std::abs(residual[1] / residual[0] - 2) < 0.05);
  BOOST_TEST(wrong > 1.5);
}

// The sampled controller's held torque, ε = dt: the tumble at 50, 100 and 200 Hz. max|μ − μ_exact|
// over the control steps against dt·D, and the whole (μ − μ_exact)/dt against e, whose residual is
// first order in dt. A prediction without the ½ of the held torque's mean is rejected.
BOOST_AUTO_TEST_CASE(held_torque_deviation_is_first_order_in_dt) {
  const Tumble c;
  const double t_end = 60, grid = 0.02;
  const FirstOrderDeviation e(c.scenario(), LawGains(c.gains), FirstOrderFactor::held_torque(), t_end, grid);
  const LoopSetup setup = c.setup();
  const LawTransient exact = exact_of(setup, *c.program, c.start);
  double ratio[3], residual[3], wrong = 0;
  int i = 0;
  for (const double hz : {50.0, 100.0, 200.0}) {
    const double dt = 1 / hz;
    std::vector<LoopSample> on_grid;
    double measured = 0;
    const auto stride = static_cast<std::size_t>(std::lround(grid / dt));
    std::size_t k = 0;
    fly_onboard(setup, *c.program, no_torque(), c.start, t_end, dt, RateSensor(), [&](const LoopSample& s) {
      measured = std::max(measured, (s.mu - exact.mu(s.t)).norm());
      if (k++ % stride == 0) on_grid.push_back(s);
    });
    ratio[i] = measured / (dt * e.sensitivity());
    const auto d = loop_deviation(on_grid, exact, dt);
    residual[i] = relative_gap(d, e.deviation());
    if (i == 1) wrong = relative_gap(d, scaled(e.deviation(), 2));
    BOOST_TEST_MESSAGE(hz << " Hz: max |mu - mu_exact| " << measured << ", dt D " << dt * e.sensitivity() << ", ratio "
                          << ratio[i] << "; (mu - mu_exact)/dt against e: " << residual[i]);
    ++i;
  }
  BOOST_TEST_MESSAGE("D = " << e.sensitivity() << " at t = " << e.sensitivity_time() << ", " << e.evaluations()
                            << " evaluations; without the 1/2: " << wrong);
  // Measured: D = 0.10489 at t = 3.06 s (992 evaluations); ratios 1.0030, 1.0015, 1.0007 at 50, 100,
  // 200 Hz; residuals 3.96e-3, 1.98e-3, 9.9e-4 (each halving of dt halves it); without the ½: 0.4993.
  for (int j = 0; j < 3; ++j) BOOST_TEST(std::abs(ratio[j] - 1) < 0.01);
  BOOST_TEST(ratio[0] > ratio[1]);
  BOOST_TEST(ratio[1] > ratio[2]);
  BOOST_TEST(residual[2] < 1e-2);
  BOOST_TEST(residual[0] / residual[2] > 3);  // first order: 4 from 50 to 200 Hz
  BOOST_TEST(wrong > 0.4);
}

// A constant gyro bias: the sampled loop at 100 Hz with and without it, (μ_b − μ_0)/|b| against e
// (the held torque's part cancels in the difference to first order).
BOOST_AUTO_TEST_CASE(gyro_bias_deviation_is_first_order_in_the_bias) {
  const Tumble c;
  const double t_end = 60, dt = 0.01;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 3).normalized();
  const FirstOrderDeviation e(c.scenario(), LawGains(c.gains), FirstOrderFactor::gyro_bias(axis), t_end, dt);
  const FirstOrderDeviation opposite(c.scenario(), LawGains(c.gains), FirstOrderFactor::gyro_bias(-axis), t_end, dt);
  const LoopSetup setup = c.setup();
  const auto fly = [&](double b) {
    std::vector<Eigen::Vector4d> mu;
    GyroErrors errors;
    errors.bias = b * axis;
    auto gyro = std::make_shared<GyroSensor>(errors, 1);
    fly_onboard(setup, *c.program, no_torque(), c.start, t_end, dt,
                b > 0 ? RateSensor([gyro](double t, const Eigen::Vector3d& w) { return (*gyro)(t, w); }) : RateSensor(),
                [&](const LoopSample& s) { mu.push_back(s.mu); });
    return mu;
  };
  const auto base = fly(0);
  double residual[2], wrong = 0;
  for (int i = 0; i < 2; ++i) {
    const double b = i == 0 ? 1e-5 : 2e-5;
    const auto mu = fly(b);
    std::vector<Eigen::Vector4d> d;
    for (std::size_t k = 0; k < mu.size(); ++k) d.push_back((mu[k] - base[k]) / b);
    residual[i] = relative_gap(d, e.deviation());
    if (i == 0) wrong = relative_gap(d, opposite.deviation());
  }
  BOOST_TEST_MESSAGE("gyro bias along (1, -2, 3)/sqrt 14: D = " << e.sensitivity() << " at t = " << e.sensitivity_time()
                     << "; (mu_b - mu_0)/|b| against e at 1e-5: " << residual[0] << ", 2e-5: " << residual[1]
                     << "; against the opposite bias' prediction " << wrong);
  // Measured: D = 29.41 at t = 60 s (the drift's); residual 2.4e-4 at |b| = 1e-5, 3.4e-4 at 2e-5 (the
  // held torque's mixed term dt·|b| and the next order); against the opposite bias' prediction 2.0000.
  BOOST_TEST(residual[0] < 3e-3);
  BOOST_TEST(residual[1] < 3e-3);
  BOOST_TEST(wrong > 1.5);
}

// An actuator limit: the first-order deviation vanishes identically while the limit is above the
// exact transient's peak |U_X| (transient_peaks), and not just below it.
BOOST_AUTO_TEST_CASE(torque_limit_deviation_vanishes_above_the_peak) {
  const Law law = Law::find("(5.7)-(5.12)");
  Eigen::Matrix3d Jm;
  Jm << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  const InertiaTensor J(Jm);
  const auto program = std::make_shared<RestProgram>(kIdentity);
  const BodyState start{Eigen::Quaterniond(0.08715574274765814, 0.4066947824651193, 0.8133895649302386, -0.4066947824651193),
                        Eigen::Vector3d::Zero()};
  const ScalarGains g(1.0, 0.25);
  const DesignScenario s{law, J, program, start, {}};
  const double peak = transient_peaks(g, s).torque.value;
  const auto limited = [&](double U_max) {
    return FirstOrderDeviation(s, LawGains(g), FirstOrderFactor::torque([U_max](const Eigen::Vector3d& U) -> Eigen::Vector3d {
                                 const double n = U.norm();
                                 return n > U_max ? Eigen::Vector3d((U_max / n - 1) * U) : Eigen::Vector3d::Zero();
                               }),
                               60, 0.01)
        .sensitivity();
  };
  const double above = limited(peak * (1 + 1e-9)), below = limited(peak * 0.99);
  BOOST_TEST_MESSAGE("saturated-slew start: peak |U_X| " << peak << " N m; first-order deviation at 1.000000001 peak "
                                                         << above << ", at 0.99 peak " << below);
  // Measured: peak 4.13956 N m (at t = 0); 0 above it, 9.23e-6 at 0.99 of it.
  BOOST_TEST(std::abs(peak - 4.13956) < 1e-4);
  BOOST_TEST(above == 0.0);
  BOOST_TEST(below > 1e-6);
}

// Several factors at once: their deviations add to first order, and the maximum is the sum's, not
// the sum of the maxima. Grids of different lengths are refused.
BOOST_AUTO_TEST_CASE(first_order_max_is_the_maximum_of_the_sum) {
  const std::vector<Eigen::Vector4d> a{Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(0, 2, 0, 0)};
  const std::vector<Eigen::Vector4d> b{Eigen::Vector4d(-1, 0, 0, 0), Eigen::Vector4d(0, 1, 0, 0)};
  BOOST_TEST(first_order_max({{1, &a}}) == 2.0);
  BOOST_TEST(first_order_max({{1, &a}, {1, &b}}) == 3.0);   // (0, 3) at t_1; at t_0 they cancel
  BOOST_TEST(first_order_max({{1, &a}, {-2, &b}}) == 3.0);  // (3, 0) at t_0
  BOOST_TEST(first_order_max({{0.5, &a}, {0.5, &b}}) == 1.5);
  const std::vector<Eigen::Vector4d> shorter{Eigen::Vector4d::Zero()};
  BOOST_CHECK_THROW(first_order_max({{1, &a}, {1, &shorter}}), std::invalid_argument);
  BOOST_CHECK_THROW(first_order_max({}), std::invalid_argument);
}
