#define BOOST_TEST_MODULE runtime_transient
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "tests/test_runtime_support.hpp"

#include <utility>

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
const std::array<Regime, 3> kRegimes{Regime::underdamped, Regime::critical, Regime::overdamped};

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
  for (std::size_t i = 0; i < kGains.size(); ++i) {
    const ScalarTransient tr(kGains[i], kMu0, kMuDot0);
    BOOST_TEST(tr.regime() == kRegimes[i]);  // p² against 4q, as the gains were chosen
    BOOST_TEST((tr.mu(0.0) - kMu0).norm() < 1e-15);
    BOOST_TEST((tr.mu_dot(0.0) - kMuDot0).norm() < 1e-15);
  }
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

namespace {

// The law's states at t along ṡ = −½ ω0 s with ω0 held (5.3)/(5.9), s(0) = s0, ω0(0) = omega00;
// zeros for a law without states.
LawStates states_at(const Law& law, double s0, double omega00, double t) {
  if (law.state_count() != 2) return LawStates::Zero();
  return {s0 * std::exp(-0.5 * omega00 * t), omega00};
}

}  // namespace

BOOST_AUTO_TEST_CASE(transient_start_is_the_derivative_of_the_error_variable) {
  // The body turns at the held rate ω_X(0) (exact exponential), the states follow (5.3)/(5.9),
  // the program moves: ẋ(0) of (3.7) (the law's error kernel) must equal dx/dt at 0 numerically,
  // x(t) the law's variable (μ = N − 1, N* − 1, ...) along that motion.
  const double s0 = 1.3, omega00 = 0.2, h = 1e-5;
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = test::gains_for(law, kGains[0]);
      auto x = [&](double t) {
        const Eigen::Quaterniond lambda = kLambda0 * rotation_increment(kOmega0, t);
        return law.error(lambda, kOmega0, kProgram.at(t), states_at(law, s0, omega00, t), gains).x;
      };
      const TransientStart start = transient_start(law, gains, kLambda0, kOmega0, kProgram.at(0.0),
                                                   states_at(law, s0, omega00, 0.0));
      BOOST_TEST(start.mu.norm() > 0.1);  // a real error, not the trivial zero
      const Eigen::Vector4d fd = (x(h) - x(-h)) / (2 * h);
      BOOST_TEST_MESSAGE(test::label(law) << ": |mu_dot(0) - fd| = " << (start.mu_dot - fd).norm());
      BOOST_TEST((start.mu_dot - fd).norm() < 1e-9);
      // Components beyond the law's error dimension are zero.
      for (int i = law.error_dimension(); i < 4; ++i) {
        BOOST_TEST(start.mu[i] == 0.0);
        BOOST_TEST(start.mu_dot[i] == 0.0);
      }
      // Without the states' default: the law's start (s = 1, ω0 = 0) is the same as passing it.
      const TransientStart by_default = transient_start(law, gains, kLambda0, kOmega0, kProgram.at(0.0));
      const TransientStart explicit_start =
          transient_start(law, gains, kLambda0, kOmega0, kProgram.at(0.0), law.initial_states());
      BOOST_TEST((by_default.mu == explicit_start.mu));
      BOOST_TEST((by_default.mu_dot == explicit_start.mu_dot));
    }
  }
}

BOOST_AUTO_TEST_CASE(error_quaternions_are_the_printed_ones_and_related_by_the_body_frame_change) {
  // Written out here independently of the generated error kernels:
  // N = λ∘λ̄° / s (inertial axes, (1.3)), N* = λ̄°∘λ / s (body axes, (1.4)); so N* = λ̄∘N∘λ
  // (docs/math.md sec. 3: ν* = λ̄∘ν∘λ), both have tensor 1/s, and μ = N − 1 or N* − 1.
  const Eigen::Quaterniond lp = kProgram.at(0.7).lambda;
  const ProgramSample p = kProgram.at(0.7);
  const double s = 0.8;
  const LawStates states(s, 0.0);
  const auto delta = test::laws_with([](const Law& l) { return l.error_variable() == ErrorVariable::N; },
                                     "with error variable N");
  const auto Delta = test::laws_with(
      [](const Law& l) { return l.error_variable() == ErrorVariable::N_star; }, "with error variable N*");
  const Eigen::Vector4d one(1, 0, 0, 0);
  const Eigen::Vector4d N_ref = to_vector4(kLambda0 * lp.conjugate()) / s;
  const Eigen::Vector4d Ns_ref = to_vector4(lp.conjugate() * kLambda0) / s;
  BOOST_TEST((to_vector4(kLambda0.conjugate() * from_vector4(N_ref) * kLambda0) - Ns_ref).norm() < 1e-15);
  for (const Law& a : delta) {
    const Eigen::Vector4d N = one + a.error(kLambda0, kOmega0, p, states, test::gains_for(a, kGains[0])).x;
    BOOST_TEST_CONTEXT(test::label(a)) {
      BOOST_TEST((N - N_ref).norm() < 1e-15);
      BOOST_TEST(std::abs(N.norm() - 1 / s) < 1e-15);
      for (const Law& b : Delta) {
        const Eigen::Vector4d Ns =
            one + b.error(kLambda0, kOmega0, p, states, test::gains_for(b, kGains[0])).x;
        BOOST_TEST_CONTEXT(test::label(b)) {
          BOOST_TEST((Ns - Ns_ref).norm() < 1e-15);
          BOOST_TEST((to_vector4(kLambda0.conjugate() * from_vector4(N) * kLambda0) - Ns).norm() < 1e-15);
          BOOST_TEST(std::abs(Ns.norm() - 1 / s) < 1e-15);
        }
      }
    }
  }
  // The error is zero where the body is on the program, for every law.
  for (const Law& law : test::every_law()) {
    const Eigen::Vector4d on_program =
        law.error(lp, p.omega_z, p, law.initial_states(), test::gains_for(law, kGains[0])).x;
    BOOST_TEST(on_program.norm() < 1e-15, test::label(law) << ": |x| on the program " << on_program.norm());
  }
}

BOOST_AUTO_TEST_CASE(law_transient_is_the_exact_scalar_transient_of_every_law) {
  // With gains equivalent to scalar p0, q0 (test::gains_for) every law's variable obeys
  // x'' + p0 x' + q0 x = 0; LawTransient must give ScalarTransient's solution: exactly for scalar
  // and quaternion gains, to 1e-12 relative (the matrix exponential) for matrix gains, whose form
  // has three components (the fourth is 0).
  for (const Law& law : test::every_law())
    for (const ScalarGains& g : kGains) {
      BOOST_TEST_CONTEXT(test::label(law) << " " << to_string(g.regime())) {
        const LawGains gains = test::gains_for(law, g);
        if (law.gain_structure() == GainStructure::matrix) {
          const Eigen::Vector4d mu0(kMu0[0], kMu0[1], kMu0[2], 0), mu_dot0(kMuDot0[0], kMuDot0[1], kMuDot0[2], 0);
          const LawTransient tr(law, gains, {mu0, mu_dot0});
          const ScalarTransient ref(g, mu0, mu_dot0);
          for (double t : {0.0, 0.4, 2.0, 9.0}) {
            BOOST_TEST((tr.mu(t) - ref.mu(t)).norm() < 1e-12 * mu0.norm());
            BOOST_TEST((tr.mu_dot(t) - ref.mu_dot(t)).norm() < 1e-12 * mu0.norm());
            BOOST_TEST(tr.mu(t)[3] == 0.0);
          }
          continue;
        }
        const TransientStart start{kMu0, kMuDot0};
        const LawTransient tr(law, gains, start);
        const ScalarTransient ref(g, kMu0, kMuDot0);
        for (double t : {0.0, 0.4, 2.0, 9.0}) {
          BOOST_TEST((tr.mu(t) - ref.mu(t)).norm() < 1e-14);
          BOOST_TEST((tr.mu_dot(t) - ref.mu_dot(t)).norm() < 1e-14);
        }
      }
    }
}

namespace {

// A law entry of the catalogue's shape with quaternion gains and the given error variable. Only
// LawTransient's view of it is used (structure and variable), never its kernels: no law of the
// catalogue may have quaternion gains, and LawTransient's (1.3)/(1.4) handling must be checked.
generated::LawEntry quaternion_gain_entry(ErrorVariable variable) {
  generated::LawEntry e = Law::catalogue().front().entry();
  e.error_variable = variable;
  e.gains = GainStructure::quaternion;
  e.gain_count = generated::QuaternionGainInputs::size;
  return e;
}

// μ̈ + p∘μ̇ + q∘μ = 0 (1.3, left) or μ̈* + μ̇*∘p + μ*∘q = 0 (1.4, right), Fehlberg 7(8) on the
// quaternion product of Eigen, at the given times.
std::vector<Eigen::Vector4d> numerical_quaternion_mu(bool right, const Eigen::Vector4d& p,
                                                     const Eigen::Vector4d& q,
                                                     const std::vector<double>& times) {
  using State = std::array<double, 8>;
  namespace odeint = boost::numeric::odeint;
  auto prod = [&](const Eigen::Vector4d& gain, const Eigen::Vector4d& x) {
    return right ? to_vector4(from_vector4(x) * from_vector4(gain))
                 : to_vector4(from_vector4(gain) * from_vector4(x));
  };
  State y{};
  for (int i = 0; i < 4; ++i) y[i] = kMu0[i], y[4 + i] = kMuDot0[i];
  auto rhs = [&](const State& x, State& dx, double) {
    const Eigen::Vector4d mu(x[0], x[1], x[2], x[3]), mu_dot(x[4], x[5], x[6], x[7]);
    const Eigen::Vector4d acc = -prod(p, mu_dot) - prod(q, mu);
    for (int i = 0; i < 4; ++i) dx[i] = mu_dot[i], dx[4 + i] = acc[i];
  };
  std::vector<Eigen::Vector4d> out;
  odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>> stepper{
      odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
          1e-14, 1e-14)};
  odeint::integrate_times(boost::ref(stepper), rhs, y, times.begin(), times.end(), 1e-3,
                          [&](const State& x, double) { out.emplace_back(x[0], x[1], x[2], x[3]); });
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(law_transient_with_quaternion_gains_solves_its_own_form) {
  // Quaternion gains that do not commute with μ: (1.3) multiplies from the left, (1.4) from the
  // right, and the two solutions differ; LawTransient must solve the form of the law's variable.
  const Eigen::Vector4d p(1.4, 0.3, -0.2, 0.5), q(1.1, -0.4, 0.6, 0.2);
  const std::vector<double> times{0.0, 0.5, 1.7, 4.0, 9.0};
  Eigen::Vector4d left_minus_right = Eigen::Vector4d::Zero();
  for (const auto& [variable, right] : {std::pair{ErrorVariable::N, false}, std::pair{ErrorVariable::N_star, true}}) {
    const generated::LawEntry entry = quaternion_gain_entry(variable);
    const Law law(entry);
    const LawTransient tr(law, LawGains::quaternion(p, q), {kMu0, kMuDot0});
    const std::vector<Eigen::Vector4d> ref = numerical_quaternion_mu(right, p, q, times);
    const std::vector<Eigen::Vector4d> other = numerical_quaternion_mu(!right, p, q, times);
    double worst = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      worst = std::max(worst, (tr.mu(times[i]) - ref[i]).cwiseAbs().maxCoeff());
      left_minus_right = left_minus_right.cwiseMax((ref[i] - other[i]).cwiseAbs());
    }
    BOOST_TEST_MESSAGE((right ? "(1.4), right products" : "(1.3), left products")
                       << ": max |mu - mu_odeint| = " << worst);
    BOOST_TEST(worst < 1e-11);
  }
  BOOST_TEST(left_minus_right.maxCoeff() > 1e-2);  // the two forms really differ here
}

namespace {

// A law entry of the catalogue's shape with matrix gains and the vector error variable `variable`
// (ν_v: form (1.1); ν*_v: form (1.2)). Only its shape is used (LawTransient, the reference form
// and the stability checks, which refuse before any kernel call), never its kernels: the matrix-gain
// laws are being added to the catalogue, and these paths must be checked before they land.
generated::LawEntry matrix_gain_entry(ErrorVariable variable) {
  generated::LawEntry e = Law::catalogue().front().entry();
  e.error_variable = variable;
  e.reference_form = variable == ErrorVariable::nu_v ? "(1.1)" : "(1.2)";
  e.gains = GainStructure::matrix;
  e.gain_count = generated::MatrixGainInputs::size;
  e.state_count = 0;
  e.error_dimension = 3;
  return e;
}

const generated::LawEntry kInertialMatrixEntry = matrix_gain_entry(ErrorVariable::nu_v);
const generated::LawEntry kBodyMatrixEntry = matrix_gain_entry(ErrorVariable::nu_star_v);

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return k;
}

// ÿ = −(P0 + σK(p_v)) ẏ − (Q0 + σK(q_v)) y as six first-order equations, Fehlberg 7(8), written
// out from the gains (not from reference_form_system).
std::vector<Eigen::Matrix<double, 6, 1>> numerical_matrix_form(
    double sigma, const Eigen::Vector3d& p0, const Eigen::Vector3d& p_v, const Eigen::Vector3d& q0,
    const Eigen::Vector3d& q_v, const Eigen::Vector3d& y0, const Eigen::Vector3d& y_dot0,
    const std::vector<double>& times) {
  using State = std::array<double, 6>;
  namespace odeint = boost::numeric::odeint;
  State x{y0[0], y0[1], y0[2], y_dot0[0], y_dot0[1], y_dot0[2]};
  auto rhs = [&](const State& s, State& ds, double) {
    const Eigen::Vector3d y(s[0], s[1], s[2]), yd(s[3], s[4], s[5]);
    const Eigen::Vector3d acc = -(p0.cwiseProduct(yd) + sigma * p_v.cross(yd)) -
                                (q0.cwiseProduct(y) + sigma * q_v.cross(y));
    for (int i = 0; i < 3; ++i) ds[i] = yd[i], ds[3 + i] = acc[i];
  };
  std::vector<Eigen::Matrix<double, 6, 1>> out;
  odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>> stepper{
      odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
          1e-14, 1e-14)};
  odeint::integrate_times(boost::ref(stepper), rhs, x, times.begin(), times.end(), 1e-3,
                          [&](const State& s, double) {
                            Eigen::Matrix<double, 6, 1> v;
                            for (int i = 0; i < 6; ++i) v[i] = s[i];
                            out.push_back(v);
                          });
  return out;
}

// Unequal diagonals, non-zero skew parts, stable (largest real part −0.36 for both forms).
const Eigen::Vector3d kP0(1.0, 1.2, 0.9), kPv(0.05, -0.03, 0.04), kQ0(0.5, 0.3, 0.4), kQv(0.02, 0.03, -0.02);
// Larger skew parts, still stable, so that the forms (1.1) (+K) and (1.2) (−K) visibly differ.
const Eigen::Vector3d kPvBig(0.4, -0.3, 0.25), kQvBig(0.15, 0.2, -0.1);

}  // namespace

BOOST_AUTO_TEST_CASE(matrix_transient_with_diagonal_gains_is_the_scalar_transient_per_axis) {
  // P0 = diag(1, 2, 3), Q0 = E, no skew parts: the axes decouple into the three regimes of kGains
  // (underdamped, critical, overdamped), each the closed form (3.2)/(3.4)/(3.6) of ScalarTransient.
  const Eigen::Vector3d y0 = kMu0.head<3>(), y_dot0 = kMuDot0.head<3>();
  for (const generated::LawEntry* entry : {&kInertialMatrixEntry, &kBodyMatrixEntry}) {
    const Law law(*entry);
    const LawGains gains = LawGains::matrix({1.0, 2.0, 3.0}, Eigen::Vector3d::Zero(), {1.0, 1.0, 1.0},
                                            Eigen::Vector3d::Zero());
    const LawTransient tr(law, gains, {Eigen::Vector4d(y0[0], y0[1], y0[2], 0), Eigen::Vector4d(y_dot0[0], y_dot0[1], y_dot0[2], 0)});
    double worst = 0;
    for (double t : {0.0, 0.3, 1.0, 2.5, 7.0, 15.0, 40.0}) {
      for (int axis = 0; axis < 3; ++axis) {
        BOOST_TEST((kGains[axis].regime() == kRegimes[axis]));
        const ScalarTransient ref(kGains[axis], Eigen::Vector4d(y0[axis], 0, 0, 0),
                                  Eigen::Vector4d(y_dot0[axis], 0, 0, 0));
        const double scale = std::abs(y0[axis]) + std::abs(y_dot0[axis]);
        worst = std::max({worst, std::abs(tr.mu(t)[axis] - ref.mu(t)[0]) / scale,
                          std::abs(tr.mu_dot(t)[axis] - ref.mu_dot(t)[0]) / scale});
      }
      BOOST_TEST(tr.mu(t)[3] == 0.0);
    }
    BOOST_TEST_MESSAGE(law.reference_form() << " diagonal gains: max relative |e^At x0 - (3.2)/(3.4)/(3.6)| = " << worst);
    BOOST_TEST(worst < 1e-12);
    // At t = 0 it is the start itself.
    BOOST_TEST((tr.mu(0.0).head<3>() - y0).norm() < 1e-15);
    BOOST_TEST((tr.mu_dot(0.0).head<3>() - y_dot0).norm() < 1e-15);
  }
}

BOOST_AUTO_TEST_CASE(matrix_transient_matches_odeint_for_skew_gains_in_both_forms) {
  const Eigen::Vector3d y0 = kMu0.head<3>(), y_dot0 = kMuDot0.head<3>();
  const std::vector<double> times{0.0, 0.5, 1.7, 4.0, 9.0, 20.0, 40.0};
  for (const auto& [pv, qv] : {std::pair{kPv, kQv}, std::pair{kPvBig, kQvBig}}) {
    double forms_differ = 0;
    for (const generated::LawEntry* entry : {&kInertialMatrixEntry, &kBodyMatrixEntry}) {
      const Law law(*entry);
      const double sigma = law.inertial_error() ? 1.0 : -1.0;  // (1.1) +K, (1.2) −K
      const LawGains gains = LawGains::matrix(kP0, pv, kQ0, qv);
      BOOST_TEST(reference_form_stable(law, gains));
      const LawTransient tr(law, gains, {Eigen::Vector4d(y0[0], y0[1], y0[2], 0), Eigen::Vector4d(y_dot0[0], y_dot0[1], y_dot0[2], 0)});
      const auto ref = numerical_matrix_form(sigma, kP0, pv, kQ0, qv, y0, y_dot0, times);
      const auto other = numerical_matrix_form(-sigma, kP0, pv, kQ0, qv, y0, y_dot0, times);
      double worst = 0;
      for (std::size_t i = 0; i < times.size(); ++i) {
        worst = std::max({worst, (tr.mu(times[i]).head<3>() - ref[i].head<3>()).cwiseAbs().maxCoeff(),
                          (tr.mu_dot(times[i]).head<3>() - ref[i].tail<3>()).cwiseAbs().maxCoeff()});
        forms_differ = std::max(forms_differ, (ref[i] - other[i]).cwiseAbs().maxCoeff());
      }
      BOOST_TEST_MESSAGE(law.reference_form() << " skew gains |p_v| = " << pv.norm()
                                               << ": max |e^At x0 - odeint| = " << worst);
      BOOST_TEST(worst < 1e-11);
      // The transient decays (stable gains: e^{-0.19 t} or faster) and is not trivially zero on the way.
      BOOST_TEST(tr.mu(80.0).norm() < 1e-4 * y0.norm());
      BOOST_TEST(tr.mu(1.7).norm() > 1e-2);
    }
    BOOST_TEST(forms_differ > (pv == kPvBig ? 1e-2 : 1e-4));  // +K and −K are different forms
  }
}

BOOST_AUTO_TEST_CASE(reference_form_system_is_the_form_of_the_laws_variable) {
  // (1.1): [[0, E], [−(Q0 + K(q_v)), −(P0 + K(p_v))]]; (1.2) the same with −K.
  for (const generated::LawEntry* entry : {&kInertialMatrixEntry, &kBodyMatrixEntry}) {
    const Law law(*entry);
    const double sigma = law.inertial_error() ? 1.0 : -1.0;
    const Eigen::MatrixXd A = reference_form_system(law, LawGains::matrix(kP0, kPvBig, kQ0, kQvBig));
    BOOST_TEST_REQUIRE(A.rows() == 6);
    BOOST_TEST_REQUIRE(A.cols() == 6);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 6);
    expected.topRightCorner(3, 3).setIdentity();
    expected.bottomLeftCorner(3, 3) = -(Eigen::Matrix3d(kQ0.asDiagonal()) + sigma * cross_matrix(kQvBig));
    expected.bottomRightCorner(3, 3) = -(Eigen::Matrix3d(kP0.asDiagonal()) + sigma * cross_matrix(kPvBig));
    BOOST_TEST((A - expected).norm() == 0.0);
  }
  // Scalar gains: −p0 E, −q0 E in the law's dimension; stable for any p0, q0 > 0.
  for (const Law& law : test::every_law()) {
    if (law.gain_structure() != GainStructure::scalar) continue;
    const Eigen::MatrixXd A = reference_form_system(law, ScalarGains(1.2, 0.8));
    const int d = law.error_dimension();
    BOOST_TEST(A.rows() == 2 * d);
    BOOST_TEST((A.bottomRightCorner(d, d) + 1.2 * Eigen::MatrixXd::Identity(d, d)).norm() == 0.0);
    BOOST_TEST(reference_form_max_real_part(law, ScalarGains(1.2, 0.8)) == -0.6,
               boost::test_tools::tolerance(1e-12));
    require_throw_naming([&] { reference_form_system(law, LawGains::matrix(kP0, kPv, kQ0, kQv)); },
                         {law.id(), "matrix gains"});
  }
}

BOOST_AUTO_TEST_CASE(unstable_matrix_gains_are_refused_where_a_loop_is_built) {
  // q_v = (2, 0, 0): det(s²E + sP + Q) gets roots with real part +0.45 (both forms: the (1.2)
  // system's polynomial is the transpose's, the same).
  const LawGains unstable = LawGains::matrix(kP0, kPv, kQ0, {2.0, 0.0, 0.0});
  const LawGains stable = LawGains::matrix(kP0, kPv, kQ0, kQv);
  const InertiaTensor J(Eigen::Matrix3d(Eigen::Vector3d(3, 4, 5).asDiagonal()));
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX())), Eigen::Vector3d::Zero()};
  for (const generated::LawEntry* entry : {&kInertialMatrixEntry, &kBodyMatrixEntry}) {
    const Law law(*entry);
    BOOST_TEST_CONTEXT(law.reference_form()) {
      const double re = reference_form_max_real_part(law, unstable);
      BOOST_TEST(re == 0.451319, boost::test_tools::tolerance(1e-5));
      BOOST_TEST(!reference_form_stable(law, unstable));
      BOOST_TEST(reference_form_stable(law, stable));
      BOOST_TEST(reference_form_max_real_part(law, stable) < -0.1);
      const std::initializer_list<std::string> naming{law.id(), "largest real part", format_number(re),
                                                     "not", law.reference_form()};
      require_throw_naming([&] { require_stable_gains(law, unstable); }, naming);
      require_throw_naming([&] { OnboardController(law, unstable, J, start.lambda); }, naming);
      require_throw_naming([&] { simulate_closed_loop({law, unstable, J}, rest, {}, start, 1.0, 0.1); },
                           naming);
      BOOST_CHECK_NO_THROW(require_stable_gains(law, stable));
      // The exact transient of an unstable form exists and grows.
      const LawTransient tr(law, unstable, {Eigen::Vector4d(0.1, 0.2, -0.1, 0), Eigen::Vector4d::Zero()});
      BOOST_TEST(tr.mu(30.0).norm() > 1e3);
    }
  }
  // Scalar gains are never refused by it.
  for (const Law& law : test::every_law())
    if (law.gain_structure() == GainStructure::scalar)
      BOOST_CHECK_NO_THROW(require_stable_gains(law, ScalarGains(1.2, 0.8)));
}

BOOST_AUTO_TEST_CASE(bad_transient_inputs_are_named) {
  const Eigen::Vector4d bad(0, std::nan(""), 0, 0);
  require_throw_naming([&] { ScalarTransient(kGains[0], bad, kMuDot0); }, {"mu0", "nan"});
  require_throw_naming([&] { ScalarTransient(kGains[0], kMu0, bad); }, {"mu_dot0", "nan"});
  require_throw_naming([&] { ScalarTransient(kGains[0], kMu0, kMuDot0).mu(HUGE_VAL); }, {"t", "inf"});
  const ProgramSample p0 = kProgram.at(0.0);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains g = test::gains_for(law, kGains[0]);
      require_throw_naming(
          [&] { transient_start(law, g, Eigen::Quaterniond(1, 0, 0.1, 0), kOmega0, p0); },
          {"lambda", "(1, 0, 0.1, 0)"});
      // transient_start names its inputs as Law::error does: the body rate is "omega_x".
      require_throw_naming([&] { transient_start(law, g, kLambda0, {0, 0, std::nan("")}, p0); },
                           {"omega_x", "nan"});
      if (law.state_count() == 2)
        require_throw_naming(
            [&] { transient_start(law, g, kLambda0, kOmega0, p0, LawStates(-1.0, 0.0)); },
            {"s", "-1"});
      ProgramSample bad_program = p0;
      bad_program.lambda = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.0);
      require_throw_naming([&] { transient_start(law, g, kLambda0, kOmega0, bad_program); },
                           {"program lambda", "0.866"});
    }
  }
}

BOOST_AUTO_TEST_CASE(mu_and_rate_is_mu_and_its_derivative) {
  // The figures take μ and μ̇ of the exact transient together (RunFigures), and mu_dot() is that
  // rate. Its μ must be mu()'s (a formula of its own) to the bit, and its rate the derivative of
  // mu(): a central difference, for every law, every regime (the quaternion forms' one-root case at
  // the critical gains) and quaternion gains that do not commute with μ.
  auto check = [](const LawTransient& tr, const std::string& label) {
    for (double t : {0.0, 0.013, 0.4, 2.0, 9.0, 61.7}) {
      Eigen::Vector4d mu, mu_dot;
      tr.mu_and_rate(t, mu, mu_dot);
      const Eigen::Vector4d a = tr.mu(t);
      BOOST_TEST((mu.array() == a.array()).all(), label << " mu at t = " << t);
      const double h = 1e-5;
      const Eigen::Vector4d difference = (tr.mu(t + h) - tr.mu(t - h)) / (2 * h);
      BOOST_TEST((mu_dot - difference).norm() <= 1e-8 * (1 + mu_dot.norm()), label << " rate at t = " << t << ": "
                                                                               << (mu_dot - difference).norm());
    }
  };
  for (const Law& law : test::every_law())
    for (const ScalarGains& g : kGains) {
      const Eigen::Vector4d mu0 = law.gain_structure() == GainStructure::matrix
                                      ? Eigen::Vector4d(kMu0[0], kMu0[1], kMu0[2], 0)
                                      : Eigen::Vector4d(kMu0);
      const Eigen::Vector4d mu_dot0 = law.gain_structure() == GainStructure::matrix
                                          ? Eigen::Vector4d(kMuDot0[0], kMuDot0[1], kMuDot0[2], 0)
                                          : Eigen::Vector4d(kMuDot0);
      check(LawTransient(law, test::gains_for(law, g), {mu0, mu_dot0}), test::label(law) + " " + to_string(g.regime()));
    }
  const Eigen::Vector4d p(1.4, 0.3, -0.2, 0.5), q(1.1, -0.4, 0.6, 0.2);
  for (ErrorVariable variable : {ErrorVariable::N, ErrorVariable::N_star}) {
    const generated::LawEntry entry = quaternion_gain_entry(variable);
    check(LawTransient(Law(entry), LawGains::quaternion(p, q), {kMu0, kMuDot0}), "non-commuting quaternion gains");
  }
}
