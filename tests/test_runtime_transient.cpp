#define BOOST_TEST_MODULE runtime_transient
#include "runtime/design/exact_transient.hpp"
#include "runtime/flight/coning_program.hpp"
#include "runtime/flight/error_quaternion.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/simulation/odeint.hpp"
#include "tests/test_runtime_support.hpp"

#include <array>
#include <cmath>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const Eigen::Vector4d kMu0(-0.9, 0.3, -0.25, 0.2);
const Eigen::Vector4d kMuDot0(0.15, -0.4, 0.6, 0.05);

// One gain set per regime: p² = 1 < 4, p² = 4 = 4q, p² = 9 > 4.
const std::array<ScalarGains, 3> kGains{ScalarGains(1.0, 1.0), ScalarGains(2.0, 1.0),
                                        ScalarGains(3.0, 1.0)};

// Independent reference: μ̈ = −p μ̇ − q μ as an 8-dimensional first-order system, Fehlberg 7(8).
std::vector<Eigen::Vector4d> numerical_mu(const ScalarGains& g, const Eigen::Vector4d& mu0,
                                          const Eigen::Vector4d& mu_dot0,
                                          const std::vector<double>& times) {
  using State = std::array<double, 8>;
  namespace odeint = boost::numeric::odeint;
  State x{};
  for (int i = 0; i < 4; ++i) {
    x[i] = mu0[i];
    x[4 + i] = mu_dot0[i];
  }
  std::vector<Eigen::Vector4d> out;
  auto rhs = [&](const State& y, State& dy, double) {
    for (int i = 0; i < 4; ++i) {
      dy[i] = y[4 + i];
      dy[4 + i] = -g.p0() * y[4 + i] - g.q0() * y[i];
    }
  };
  odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>> stepper{
      odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
          1e-14, 1e-14)};
  odeint::integrate_times(boost::ref(stepper), rhs, x, times.begin(), times.end(), 1e-3,
                          [&](const State& y, double) { out.emplace_back(y[0], y[1], y[2], y[3]); });
  return out;
}

double max_deviation_from_numerical(const ScalarGains& g, const Eigen::Vector4d& mu0,
                                    const Eigen::Vector4d& mu_dot0) {
  std::vector<double> times;
  for (double t = 0; t <= 20.0 + 1e-12; t += 0.25) times.push_back(t);
  const std::vector<Eigen::Vector4d> ref = numerical_mu(g, mu0, mu_dot0, times);
  const ScalarTransient exact(g, mu0, mu_dot0);
  double worst = 0;
  for (std::size_t i = 0; i < times.size(); ++i)
    worst = std::max(worst, (exact.mu(times[i]) - ref[i]).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(transient_matches_initial_values_in_every_regime) {
  for (const ScalarGains& g : kGains) {
    const ScalarTransient tr(g, kMu0, kMuDot0);
    BOOST_TEST(tr.regime() == g.regime());
    BOOST_TEST((tr.mu(0.0) - kMu0).norm() < 1e-15);
    BOOST_TEST((tr.mu_dot(0.0) - kMuDot0).norm() < 1e-15);
  }
  BOOST_TEST(kGains[0].regime() == Regime::underdamped);
  BOOST_TEST(kGains[1].regime() == Regime::critical);
  BOOST_TEST(kGains[2].regime() == Regime::overdamped);
}

BOOST_AUTO_TEST_CASE(transient_satisfies_the_ode_by_finite_differences) {
  // Central differences: first derivative O(h²) with h = 1e-5; second derivative of μ with
  // h = 1e-4 (truncation 1e-9, rounding 1e-16/h² = 1e-8).
  for (const ScalarGains& g : kGains) {
    const ScalarTransient tr(g, kMu0, kMuDot0);
    double worst_rate = 0, worst_residual = 0;
    for (double t = 0.1; t <= 15.0; t += 0.3) {
      const double h1 = 1e-5, h2 = 1e-4;
      const Eigen::Vector4d rate_fd = (tr.mu(t + h1) - tr.mu(t - h1)) / (2 * h1);
      const Eigen::Vector4d accel_fd = (tr.mu(t + h2) - 2 * tr.mu(t) + tr.mu(t - h2)) / (h2 * h2);
      worst_rate = std::max(worst_rate, (rate_fd - tr.mu_dot(t)).cwiseAbs().maxCoeff());
      const Eigen::Vector4d residual = accel_fd + g.p0() * tr.mu_dot(t) + g.q0() * tr.mu(t);
      worst_residual = std::max(worst_residual, residual.cwiseAbs().maxCoeff());
    }
    BOOST_TEST_MESSAGE(to_string(g.regime()) << ": |mu_dot - fd| " << worst_rate
                                             << ", |mu'' + p mu' + q mu| " << worst_residual);
    BOOST_TEST(worst_rate < 1e-9);
    BOOST_TEST(worst_residual < 2e-7);
  }
}

BOOST_AUTO_TEST_CASE(transient_matches_an_independent_numerical_solution) {
  for (const ScalarGains& g : kGains) {
    const double worst = max_deviation_from_numerical(g, kMu0, kMuDot0);
    BOOST_TEST_MESSAGE(to_string(g.regime()) << ": max |mu_exact - mu_odeint| = " << worst);
    BOOST_TEST(worst < 1e-11);
  }
}

BOOST_AUTO_TEST_CASE(transient_stays_accurate_next_to_the_critical_case) {
  // Just outside the critical band, l or l* ≈ 1e-6: the two basis solutions nearly coincide and
  // (3.6)'s constants grow like 1/l*; the result must still match the ODE.
  for (const ScalarGains& g : {ScalarGains(2.0, 1.0 + 1.1e-12), ScalarGains(2.0, 1.0 - 1.1e-12)}) {
    BOOST_TEST(g.regime() != Regime::critical);
    const double worst = max_deviation_from_numerical(g, kMu0, kMuDot0);
    BOOST_TEST_MESSAGE(to_string(g.regime()) << " near critical: max deviation " << worst);
    BOOST_TEST(worst < 1e-11);
  }
}

BOOST_AUTO_TEST_CASE(overdamped_transient_decays_without_overflow) {
  const ScalarTransient tr(ScalarGains(100.0, 1.0), kMu0, kMuDot0);  // l* ≈ k: e^{±l* t} overflow
  const Eigen::Vector4d late = tr.mu(1e4);
  BOOST_TEST(late.allFinite());
  BOOST_TEST(late.norm() < 1e-40);  // slow root −q/p ≈ −0.01: e^{−100} ≈ 4e-44
  BOOST_TEST(tr.mu_dot(1e4).allFinite());
}

namespace {

const Eigen::Quaterniond kLambda0(Eigen::AngleAxisd(2.4, Eigen::Vector3d(0.3, -1.0, 0.5).normalized()));
const ConingProgram kProgram(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())),
                             ConingAngle{0.3, 0.2, 1.3}, ConingAngle{0.05, 0.4, 0.9});
const Eigen::Vector3d kOmega0(0.2, -0.35, 0.5);

}  // namespace

BOOST_AUTO_TEST_CASE(transient_start_is_the_derivative_of_the_error_quaternion) {
  // The body turns at the held rate ω_X(0) (exact exponential), s(t) = s0 e^{−ω0 t/2} solves
  // ṡ = −½ ω0 s, the program moves: μ̇(0) of (3.7) must equal dN/dt or dN*/dt at 0 numerically.
  const double s0 = 1.3, omega00 = 0.2, h = 1e-5;
  for (Algorithm a : {Algorithm::delta_5_1_5_6, Algorithm::Delta_5_7_5_12}) {
    auto N = [&](double t) {
      const Eigen::Quaterniond lambda = kLambda0 * rotation_increment(kOmega0, t);
      return error_quaternion(a, lambda, kProgram.at(t).lambda, s0 * std::exp(-0.5 * omega00 * t));
    };
    const TransientStart start = transient_start(a, kLambda0, kOmega0, kProgram.at(0.0), s0, omega00);
    BOOST_TEST((start.mu - (N(0.0) - Eigen::Vector4d(1, 0, 0, 0))).norm() < 1e-15);
    const Eigen::Vector4d fd = (N(h) - N(-h)) / (2 * h);
    BOOST_TEST_MESSAGE(equations(a) << ": |mu_dot(0) - fd| = " << (start.mu_dot - fd).norm());
    BOOST_TEST((start.mu_dot - fd).norm() < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(error_quaternions_are_related_by_the_body_frame_change) {
  // N* = λ̄∘N∘λ (MATH.md sec. 3: ν* = λ̄∘ν∘λ), and both have tensor 1/s.
  const Eigen::Quaterniond lp = kProgram.at(0.7).lambda;
  const double s = 0.8;
  const Eigen::Vector4d N = error_quaternion(Algorithm::delta_5_1_5_6, kLambda0, lp, s);
  const Eigen::Vector4d Ns = error_quaternion(Algorithm::Delta_5_7_5_12, kLambda0, lp, s);
  BOOST_TEST((to_vector4(kLambda0.conjugate() * from_vector4(N) * kLambda0) - Ns).norm() < 1e-15);
  BOOST_TEST(std::abs(N.norm() - 1 / s) < 1e-15);
  BOOST_TEST(std::abs(Ns.norm() - 1 / s) < 1e-15);
  // The error is zero where the body is on the program.
  const Eigen::Vector4d on_program = error_quaternion(Algorithm::Delta_5_7_5_12, lp, lp, 1.0);
  BOOST_TEST((on_program - Eigen::Vector4d(1, 0, 0, 0)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(bad_transient_inputs_are_named) {
  const Eigen::Vector4d bad(0, std::nan(""), 0, 0);
  require_throw_naming([&] { ScalarTransient(kGains[0], bad, kMuDot0); }, {"mu0", "nan"});
  require_throw_naming([&] { ScalarTransient(kGains[0], kMu0, bad); }, {"mu_dot0", "nan"});
  require_throw_naming([&] { ScalarTransient(kGains[0], kMu0, kMuDot0).mu(HUGE_VAL); }, {"t", "inf"});
  const ProgramSample p0 = kProgram.at(0.0);
  require_throw_naming(
      [&] { transient_start(Algorithm::delta_5_1_5_6, Eigen::Quaterniond(1, 0, 0.1, 0), kOmega0, p0); },
      {"lambda", "(1, 0, 0.1, 0)"});
  require_throw_naming(
      [&] { transient_start(Algorithm::Delta_5_7_5_12, kLambda0, {0, 0, std::nan("")}, p0); },
      {"omega_x0", "nan"});
  require_throw_naming(
      [&] { transient_start(Algorithm::Delta_5_7_5_12, kLambda0, kOmega0, p0, -1.0); },
      {"s", "-1"});
  ProgramSample bad_program = p0;
  bad_program.lambda = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.0);
  require_throw_naming(
      [&] { transient_start(Algorithm::delta_5_1_5_6, kLambda0, kOmega0, bad_program); },
      {"program lambda", "0.866"});
}
