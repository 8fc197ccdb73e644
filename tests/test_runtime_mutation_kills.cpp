#define BOOST_TEST_MODULE runtime_mutation_kills
// Tests written against the survivors of a mutation pass over the realism layer (docs/testing.md):
// each checks a figure, a composition or a piece of bookkeeping against its definition or against
// the physics, on a case where a plausible fault changes the answer (an oscillating φ that crosses
// the settling level several times, a program attitude other than the identity, a moving program, a
// criterion met with equality, a sensor error held constant).
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"
#include "etalon/runtime/scenario/run_figures.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

using namespace etalon;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A piece of a made-up solution whose samples are an analytic function of t: what a loop hands
// RunFigures, with the figure's value known in closed form at every instant. Each piece holds its own
// torque, as a sampled loop's control interval does: consecutive pieces are different right-hand
// sides (RunFigures reuses the previous end's rates only for an identical sample, run_figures.cpp).
class AnalyticInterval final : public LoopInterval {
 public:
  AnalyticInterval(std::function<LoopSample(double)> f, double t0, double t1, double held = 0)
      : f_([f = std::move(f), held](double t) {
          LoopSample s = f(t);
          s.torque = Eigen::Vector3d(held, 0, 0);
          return s;
        }),
        start_(f_(t0)), end_(f_(t1)) {}
  const LoopSample& start() const override { return start_; }
  const LoopSample& end() const override { return end_; }
  LoopSample at(double t) const override { return f_(t); }
  LoopSample along(bool from_end, double h) const override { return f_((from_end ? end_.t : start_.t) + h); }
  bool saturated() const override { return false; }

 private:
  std::function<LoopSample(double)> f_;
  LoopSample start_, end_;
};

// The body at error angle phi_deg(t) about x from the identity, at rest, no torque.
LoopSample at_angle(double t, double phi_deg) {
  const Eigen::Quaterniond l(Eigen::AngleAxisd(phi_deg * kPi / 180, Eigen::Vector3d::UnitX()));
  return LoopSample{t, l, Eigen::Vector3d::Zero(), 0, 0, Eigen::Vector3d::Zero(), Eigen::Vector4d::Zero(), 0};
}

// An exact transient for the made-up intervals: the settling figures do not read it, the μ figures
// are measured against it.
struct Fixture {
  RestProgram program{Eigen::Quaterniond::Identity()};
  Law law = Law::find("(5.7)-(5.12)");
  ScalarGains gains{1.0, 0.25};
  LawTransient exact{law, gains,
                     transient_start(law, gains, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())),
                                     Eigen::Vector3d::Zero(), program.at(0.0))};
};

Eigen::Matrix3d body() {
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  return J;
}

ExternalTorque no_torque() {
  return [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
}

// The nominal run of `law` on `program`: on body(), no torque, continuous, at the campaign runs'
// tolerance 1e-10, from `initial`.
RunSpec law_run(const char* law, const LawGains& gains, const std::shared_ptr<const ProgramMotion>& program,
                const BodyState& initial, double duration) {
  RunSpec spec(LoopSetup{Law::find(law), gains, InertiaTensor(body())});
  spec.program = program;
  spec.torque = no_torque();
  spec.initial = initial;
  spec.duration = duration;
  spec.tolerances = {1e-10, 1e-10};
  return spec;
}

// The start on the program itself: no attitude error ν*(0) = 1, no rate error Δω_X(0) = 0.
BodyState on_program(const ProgramMotion& program) {
  const ProgramSample p0 = program.at(0.0);
  return BodyState{p0.lambda, p0.omega_z};
}

// A campaign on a program that is turned (λ°(0) ≠ 1) and moving (ω_Z°, ε_Z° ≠ 0): the coning
// program of coning_program.hpp from a skew λ°(0).
Campaign turned_campaign(const char* law, const LawGains& gains) {
  Campaign c;
  const auto program = std::make_shared<ConingProgram>(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.81).normalized())),
      ConingAngle{0.06, 0.03, 0.4}, ConingAngle{0.04, 0.02, 0.7});
  c.laws = {law_run(law, gains, program, on_program(*program), 40)};
  c.environment = [program](const std::vector<std::pair<std::string, double>>&, const InertiaTensor&) {
    return Environment{program, no_torque(), {}};
  };
  c.seed = 17;
  c.dispersions.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle, {20, 60}};
  c.dispersions.rate = RateDispersion{{0.05, 0.2}};
  return c;
}

double angle_deg(const Eigen::Quaterniond& q) { return 2 * std::atan2(q.vec().norm(), std::abs(q.w())) * 180 / kPi; }

// A slew like examples/saturated-slew.json without its limit: 170° rest to rest, (5.7)-(5.12) with
// p0 = 1, q0 = 0.25.
struct SaturatedSlewLike {
  RestProgram program{Eigen::Quaterniond::Identity()};
  BodyState start{Eigen::Quaterniond(0.08715574274765814, 0.4066947824651193, 0.8133895649302386, -0.4066947824651193).normalized(),
                  Eigen::Vector3d::Zero()};
  LoopSetup setup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), InertiaTensor(body())};
};

}  // namespace

BOOST_AUTO_TEST_CASE(settling_is_the_last_downward_crossing_also_one_inside_an_interval) {
  // φ(t), settle_deg = 1: 2 → 0.5 on [0, 1] (down at 2/3); 0.5 + sin(π (t − 1)) on [1, 2], which
  // rises through 1 at 1 + 1/6 and falls back at 1 + 5/6 inside the one interval; up to 2 on [2, 3]
  // (not settled at the end); down again on [3, 4] (at 3 + 2/3). After each interval the settling
  // time is the last downward crossing so far, INFINITY while φ ends above the level.
  Fixture fx;
  RunFigures f(fx.program, fx.exact, fx.law.error_variable(), 1.0);
  auto piece = [](double a, double b, std::function<double(double)> phi) {
    return AnalyticInterval([phi](double t) { return at_angle(t, phi(t)); }, a, b, a);
  };
  f(piece(0, 1, [](double t) { return 2 - 1.5 * t; }));
  BOOST_TEST(std::abs(f.settling_time() - 2.0 / 3) < 2e-14, "settling " << f.settling_time());
  f(piece(1, 2, [](double t) { return 0.5 + std::sin(kPi * (t - 1)); }));
  BOOST_TEST(std::abs(f.settling_time() - (1 + 5.0 / 6)) < 2e-14, "settling " << f.settling_time());
  f(piece(2, 3, [](double t) { return 0.5 + 1.5 * (t - 2); }));
  BOOST_TEST(f.settling_time() == INFINITY);
  f(piece(3, 4, [](double t) { return 2 - 1.5 * (t - 3); }));
  BOOST_TEST(std::abs(f.settling_time() - (3 + 2.0 / 3)) < 2e-14, "settling " << f.settling_time());
  BOOST_TEST(std::abs(f.final_phi_deg - 0.5) < 1e-15);
  // Measured: each crossing within 2e-15 s (TOMS 748 to the last bits of t).
}

BOOST_AUTO_TEST_CASE(the_largest_mu_error_and_its_time_are_located_inside_an_interval) {
  // μ − μ_exact = (0, 1e-6 (1 + sin(π (t − 1))), 0, 0) on [1, 2] after 1e-7 on [0, 1]: the ends of the
  // second interval read 1e-6, its maximum 2e-6 lies at t = 1.5.
  Fixture fx;
  RunFigures f(fx.program, fx.exact, fx.law.error_variable(), 1.0);
  auto with_error = [&fx](std::function<double(double)> e) {
    return [&fx, e](double t) {
      LoopSample s = at_angle(t, 2.0);
      s.mu = fx.exact.mu(t) + Eigen::Vector4d(0, e(t), 0, 0);
      return s;
    };
  };
  f(AnalyticInterval(with_error([](double) { return 1e-7; }), 0, 1));
  f(AnalyticInterval(with_error([](double t) { return 1e-6 * (1 + std::sin(kPi * (t - 1))); }), 1, 2, 1.0));
  // Measured: the value to the last bit, the time to 4e-9 s (Brent's method on a flat maximum).
  BOOST_TEST(std::abs(f.max_mu_error - 2e-6) < 1e-20, "max " << f.max_mu_error);
  BOOST_TEST(std::abs(f.max_mu_error_time - 1.5) < 4e-8, "at " << f.max_mu_error_time);
}

BOOST_AUTO_TEST_CASE(a_peak_of_a_norm_that_rises_from_zero_at_an_interval_end_is_found) {
  // |Δω_X| = |sin(π t)| on [0, 1] (ω_X along x, rest program): zero at both ends, where the norm is
  // not differentiable; its peak 1 at t = 0.5 must still be found (the end rates are one-sided
  // quotients into the interval).
  Fixture fx;
  RunFigures f(fx.program, fx.exact, fx.law.error_variable(), 1.0);
  f(AnalyticInterval([](double t) {
      LoopSample s = at_angle(t, 2.0);
      s.omega_x = Eigen::Vector3d(std::sin(kPi * t), 0, 0);
      return s;
    }, 0, 1));
  BOOST_TEST(std::abs(f.peak_rate - 1) < 1e-15, "peak rate " << f.peak_rate);  // measured: 1.1e-16
}

BOOST_AUTO_TEST_CASE(the_largest_mu_error_is_found_while_the_exact_transient_moves) {
  // μ − μ_exact = 1e-3 (1 + sin(π t)) u on [0, 1], u a fixed unit 4-vector against μ̇_exact(0), the
  // exact transient of a start with a rate (|μ̇_exact(0)| > π 1e-3): the error's rate at the start is
  // π 1e-3 > 0 whatever μ_exact does, and its maximum 2e-3 lies at t = 0.5.
  Fixture fx;
  const LawTransient moving(fx.law, fx.gains,
                            transient_start(fx.law, fx.gains, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())),
                                            Eigen::Vector3d(0.3, -0.2, 0.1), fx.program.at(0.0)));
  const Eigen::Vector4d u = -moving.mu_dot(0.0).normalized();
  BOOST_TEST_REQUIRE(moving.mu_dot(0.0).norm() > 10 * kPi * 1e-3);
  RunFigures f(fx.program, moving, fx.law.error_variable(), 1.0);
  f(AnalyticInterval([&moving, u](double t) {
      LoopSample s = at_angle(t, 2.0);
      s.mu = moving.mu(t) + 1e-3 * (1 + std::sin(kPi * t)) * u;
      return s;
    }, 0, 1));
  // Measured: the value within 4.3e-18, the time within 1.8e-8 s.
  BOOST_TEST(std::abs(f.max_mu_error - 2e-3) < 4e-17, "max " << f.max_mu_error);
  BOOST_TEST(std::abs(f.max_mu_error_time - 0.5) < 1.8e-7, "at " << f.max_mu_error_time);
}

BOOST_AUTO_TEST_CASE(the_phi_deviation_is_an_absolute_value) {
  // φ = φ_predicted − 0.5° throughout: max |φ − φ_predicted| = 0.5°, though φ is below the prediction.
  Fixture fx;
  RunFigures f(fx.program, fx.exact, fx.law.error_variable(), 1.0);
  const ErrorVariable v = fx.law.error_variable();
  f(AnalyticInterval([&fx, v](double t) { return at_angle(t, error_angle_deg(v, fx.exact.mu(t)) - 0.5); }, 0, 2));
  BOOST_TEST(std::abs(f.max_phi_deviation_deg - 0.5) < 3.5e-14, "max deviation " << f.max_phi_deviation_deg);  // measured: 3.6e-15
}

BOOST_AUTO_TEST_CASE(a_run_that_starts_on_the_settling_level_and_falls_is_settled_at_its_start) {
  // φ(0) = settle_deg exactly (the level taken from the figure's own φ of the first sample), then
  // falling: φ ≤ settle_deg from t = 0 on, so the settling time is 0.
  Fixture fx;
  const double level = RunFigures(fx.program, fx.exact, fx.law.error_variable(), 1.0).phi_deg(at_angle(0, 1.0));
  RunFigures f(fx.program, fx.exact, fx.law.error_variable(), level);
  f(AnalyticInterval([](double t) { return at_angle(t, 1.0 - 0.5 * t); }, 0, 1));
  BOOST_TEST(f.settling_time() == 0.0);
}

// --- sensors with a constant error (a normal source that always returns the same value) ----------

BOOST_AUTO_TEST_CASE(a_gyro_with_constant_errors_reads_rate_plus_scale_plus_bias_plus_sigma) {
  // Every normal = 0.5: the reading is ω + diag(s) ω + b + 0.5 σ per axis (gyro_sensor.hpp); with a
  // bias walk q the bias moves by q √Δt · 0.5 per axis between readings Δt apart, from the second one.
  GyroErrors e;
  e.noise_rad_s = 2e-3;
  e.bias = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
  e.bias_walk = 4e-3;
  e.scale_factor = Eigen::Vector3d(0.01, -0.02, 0.03);
  GyroSensor gyro(e, [] { return 0.5; });
  const Eigen::Vector3d w(0.3, -0.2, 0.1);
  const Eigen::Vector3d m0 = gyro(0.0, w);
  const Eigen::Vector3d expected0 = w + e.scale_factor.cwiseProduct(w) + e.bias + Eigen::Vector3d::Constant(0.5 * e.noise_rad_s);
  // Measured: the readings and the bias equal to the last bit.
  BOOST_TEST((m0 - expected0).norm() < 2e-16, "reading " << m0.transpose() << " expected " << expected0.transpose());
  const double dt = 0.25;
  const Eigen::Vector3d m1 = gyro(dt, w);
  const Eigen::Vector3d bias1 = e.bias + Eigen::Vector3d::Constant(e.bias_walk * std::sqrt(dt) * 0.5);
  BOOST_TEST((gyro.bias() - bias1).norm() < 2e-16, "bias " << gyro.bias().transpose() << " expected " << bias1.transpose());
  BOOST_TEST((m1 - (expected0 - e.bias + bias1)).norm() < 2e-16);
}

BOOST_AUTO_TEST_CASE(an_attitude_sensor_error_is_a_rotation_in_body_axes) {
  // Every normal = 1: the fix is λ∘exp(θ/2), θ = σ (1, 1, 1) in body axes (attitude_sensor.cpp), so
  // λ̄∘fix is the same rotation whatever λ is, and its angle is σ √3.
  const double sigma = 0.01;
  AttitudeSensor sensor(sigma, [] { return 1.0; });
  const Eigen::Vector3d theta = Eigen::Vector3d::Constant(sigma);
  for (const Eigen::Quaterniond& truth :
       {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 0.5).normalized())),
        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 0.6, 0.8)))}) {
    const Eigen::Quaterniond fix = sensor(0.0, truth);
    const Eigen::Quaterniond error = truth.conjugate() * fix;
    const Eigen::Vector3d axis_angle = 2 * std::atan2(error.vec().norm(), error.w()) * error.vec().normalized();
    BOOST_TEST((axis_angle - theta).norm() < 1e-15, "body-axes error " << axis_angle.transpose());  // measured: 9.3e-17
  }
}

// --- drawn quantities composed with their nominal ones ----------------------------------------

BOOST_AUTO_TEST_CASE(a_drawn_start_is_composed_with_a_turned_moving_program) {
  // RunDraw's attitude error is ν*(0) = λ̄°(0)∘λ(0) and its rate error Δω_X(0) = ω_X(0) − ν̄*∘ω_Z°(0)∘ν*
  // in body axes (dispersions.hpp): the built start must give them back on a program whose
  // λ°(0) ≠ 1 and ω_Z°(0) ≠ 0, and the recorded φ0, |Δω_X(0)| must be theirs.
  const Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  for (std::uint64_t run = 0; run < 6; ++run) {
    const RunDraw d = draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.front()));
    const RunSpec rc = build_run(c, 0, d);
    const ProgramSample p0 = rc.program->at(0.0);
    BOOST_TEST_REQUIRE(p0.omega_z.norm() > 0.05);
    Eigen::Quaterniond nu = p0.lambda.conjugate() * rc.initial.lambda;
    if (nu.coeffs().dot(d.attitude_error.coeffs()) < 0) nu.coeffs() = -nu.coeffs();
    // Measured: ν* within 3.9e-16, Δω_X within 5.7e-17 rad/s, φ0 within 7.1e-15°, |Δω_X(0)| within 2.8e-17.
    BOOST_TEST((nu.coeffs() - d.attitude_error.coeffs()).norm() < 4e-15, "run " << run);
    const Eigen::Vector3d delta = rc.initial.omega_x - rotate_by_conjugate(nu, p0.omega_z);
    BOOST_TEST((delta - d.rate_error).norm() < 6e-16, "run " << run << ": " << delta.transpose() << " vs " << d.rate_error.transpose());
    const RunResult r = fly_run(c, 0, d);
    BOOST_TEST(std::abs(r.phi0_deg - angle_deg(d.attitude_error)) < 7e-14, "run " << run);
    BOOST_TEST(std::abs(r.rate0 - d.rate_error.norm()) < 3e-16, "run " << run);
  }
}

BOOST_AUTO_TEST_CASE(the_rate_figures_on_a_turned_moving_program_are_the_relative_rate) {
  // |Δω_X| = |ω_X − ν̄*∘ω_Z°∘ν*| of the loop's own rows every 0.01 s: the run's peak rate at or above
  // every row and above the largest by less than a row's curvature; its final rate that of the
  // last row (the same instant); its peak torque the rows' (these runs peak at the start).
  const Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  for (std::uint64_t run = 0; run < 3; ++run) {
    const RunDraw d = draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.front()));
    const RunResult r = fly_run(c, 0, d);
    BOOST_TEST_REQUIRE(to_string(r.outcome) == std::string("converged"));
    const RunSpec rc = build_run(c, 0, d);
    const ProgramMotion& program = *rc.program;
    const auto rows = simulate_closed_loop(rc.setup, program, rc.torque, rc.initial, rc.duration, 0.01, rc.tolerances);
    double row_peak = 0, row_final = 0, row_torque = 0;
    for (const LoopSample& s : rows) {
      const ProgramSample p = program.at(s.t);
      const Eigen::Quaterniond nu = p.lambda.conjugate() * s.lambda;
      row_final = (s.omega_x - rotate_by_conjugate(nu, p.omega_z)).norm();
      row_peak = std::max(row_peak, row_final);
      row_torque = std::max(row_torque, s.torque.norm());
    }
    BOOST_TEST_MESSAGE("run " << run << ": peak " << r.peak_rate << " rows " << row_peak << " (rel " << r.peak_rate / row_peak - 1
                              << "), final " << r.final_rate << " rows " << row_final << ", torque " << r.peak_torque << " rows " << row_torque << " (rel " << r.peak_torque / row_torque - 1 << ")");
    BOOST_TEST(r.peak_rate >= row_peak * (1 - 1e-12));
    BOOST_TEST(r.peak_rate <= row_peak * (1 + 2e-5));  // measured: 2.9e-6 at most
    BOOST_TEST(std::abs(r.final_rate - row_final) <= 1e-12 * row_final);  // measured: equal
    BOOST_TEST(r.peak_torque >= row_torque * (1 - 1e-12));
    BOOST_TEST(r.peak_torque <= row_torque * (1 + 1e-12));  // measured: equal (these peak at the start)
  }
}

BOOST_AUTO_TEST_CASE(a_drawn_quantity_replaces_its_nominal_one) {
  // "The drawn inputs of one run; the nominal value where nothing is dispersed" (dispersions.hpp):
  // with a nominal attitude error of 90° and rate error of 1 rad/s, the drawn ones lie in their
  // intervals, not around the nominal.
  const NominalRun nominal{Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())), Eigen::Vector3d(1, 0, 0),
                           InertiaTensor(body())};
  Dispersions d;
  d.attitude = AttitudeDispersion{AttitudeDispersion::Kind::angle, {10, 20}};
  d.rate = RateDispersion{{0.05, 0.2}};
  for (std::uint64_t run = 0; run < 50; ++run) {
    const RunDraw x = draw_run(9, run, d, nominal);
    BOOST_TEST(angle_deg(x.attitude_error) >= 10 - 1e-12, "run " << run << ": " << angle_deg(x.attitude_error));
    BOOST_TEST(angle_deg(x.attitude_error) <= 20 + 1e-12, "run " << run << ": " << angle_deg(x.attitude_error));
    BOOST_TEST(x.rate_error.norm() >= 0.05 - 1e-15);
    BOOST_TEST(x.rate_error.norm() <= 0.2 + 1e-15);
  }
  const RunDraw none = draw_run(9, 0, Dispersions{}, nominal);
  BOOST_TEST(none.attitude_error.coeffs() == nominal.attitude_error.coeffs());
  BOOST_TEST(none.rate_error == nominal.rate_error);
}

BOOST_AUTO_TEST_CASE(dispersed_bodies_keep_the_nominal_principal_axes_unless_rotated) {
  // Without rotate_axes the drawn body is the nominal one with its principal moments scaled
  // (dispersions.hpp): V' J V is diagonal for the nominal principal axes V, each moment within
  // its interval of the nominal one.
  const InertiaTensor J(body());
  const NominalRun nominal{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), J};
  const Eigen::Matrix3d V = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J.matrix()).eigenvectors();
  const Eigen::Vector3d I0 = J.principal_moments();
  Dispersions d;
  d.inertia = InertiaDispersion{InertiaDispersion::Distribution::uniform, {-0.2, 0.3}, 0, false};
  for (std::uint64_t run = 0; run < 50; ++run) {
    const Eigen::Matrix3d D = V.transpose() * draw_run(3, run, d, nominal).inertia * V;
    const double off = (D - Eigen::Matrix3d(D.diagonal().asDiagonal())).norm();
    BOOST_TEST(off < 1.2e-15 * D.norm(), "run " << run << ": off-diagonal " << off);  // measured: 1.5e-16 |D|
    for (int i = 0; i < 3; ++i) {
      BOOST_TEST(D(i, i) >= I0[i] * 0.8 * (1 - 1e-12));
      BOOST_TEST(D(i, i) <= I0[i] * 1.3 * (1 + 1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(the_drawn_gyro_bias_adds_to_the_constant_one) {
  // campaign_gyro: the campaign's GyroErrors with the drawn bias added (run_outcome.hpp). Without
  // noise the reading at the body's rate is ω + diag(s) ω + b_constant + b_drawn.
  Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  for (RunSpec& law : c.laws) {
    law.rate_hz = 20;
    law.gyro.bias = Eigen::Vector3d(2e-3, -1e-3, 5e-4);
    law.gyro.scale_factor = Eigen::Vector3d(0.01, 0.02, -0.01);
  }
  c.dispersions.gyro_bias = GyroBiasDispersion{{1e-3, 3e-3}};
  const GyroErrors& gyro = c.laws.front().gyro;
  const Eigen::Vector3d w(0.1, -0.05, 0.2);
  for (std::uint64_t run = 0; run < 4; ++run) {
    const RunDraw d = draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.front()));
    BOOST_TEST_REQUIRE(d.gyro_bias.norm() >= 1e-3);
    const Eigen::Vector3d m = campaign_gyro(c, d)(0.0, w);
    const Eigen::Vector3d expected = w + gyro.scale_factor.cwiseProduct(w) + gyro.bias + d.gyro_bias;
    BOOST_TEST((m - expected).norm() < 1.5e-16, "run "  // measured: 1.4e-17
                << run << ": " << m.transpose() << " vs " << expected.transpose());
  }
}

BOOST_AUTO_TEST_CASE(an_underdamped_run_settles_at_its_last_crossing_and_peaks_between_steps) {
  // (5.7)-(5.12) with p0 = 0.25, q0 = 1 (ζ = 0.125): φ falls through settle_deg = 1° and rises above it
  // again several times; from 2° with a rate of 0.11 rad/s |U_X| peaks along the first swing, not
  // at the start.
  // Against the loop's own rows every 1 ms: the settling time lies in the cell after the last row
  // above 1°, the peak torque at or above every row, above the largest by less than a row's curvature.
  Campaign c;
  const auto program = std::make_shared<RestProgram>(Eigen::Quaterniond::Identity());
  // On the rest program λ°= 1, ω_Z° = 0: the start is the nominal error itself, ν*(0) = λ(0), Δω_X(0) = ω_X(0).
  c.laws = {law_run("(5.7)-(5.12)", ScalarGains(0.25, 1.0), program,
                    BodyState{Eigen::Quaterniond(Eigen::AngleAxisd(2 * kPi / 180, Eigen::Vector3d(1, 2, -1).normalized())),
                              Eigen::Vector3d(0.08, -0.05, 0.06)},
                    40)};
  c.environment = [program](const std::vector<std::pair<std::string, double>>&, const InertiaTensor&) {
    return Environment{program, no_torque(), {}};
  };
  const RunDraw d = draw_run(c.seed, 0, c.dispersions, nominal_run(c.laws.front()));
  const RunResult r = fly_run(c, 0, d);
  const RunSpec rc = build_run(c, 0, d);
  const auto rows = simulate_closed_loop(rc.setup, *program, rc.torque, rc.initial, rc.duration, 1e-3, rc.tolerances);
  double last_above = 0, row_torque = 0;
  int downward = 0;
  bool above = true;
  for (const LoopSample& s : rows) {
    const double phi = angle_deg(s.lambda);
    if (phi > c.criteria.settle_deg) last_above = s.t;
    if (above && !(phi > c.criteria.settle_deg)) ++downward;
    above = phi > c.criteria.settle_deg;
    row_torque = std::max(row_torque, s.torque.norm());
  }
  BOOST_TEST_MESSAGE("settling " << r.settling_time << ", last row above " << last_above << ", " << downward
                                 << " downward crossings; peak torque " << r.peak_torque << " rows " << row_torque
                                 << " at start " << rows.front().torque.norm() << " (rel " << r.peak_torque / row_torque - 1
                                 << "); predicted settling - settling " << r.predicted_settling_time - r.settling_time);
  BOOST_TEST_REQUIRE(downward >= 3);
  BOOST_TEST_REQUIRE(row_torque > 1.2 * rows.front().torque.norm());
  BOOST_TEST(r.settling_time > last_above);
  BOOST_TEST(r.settling_time <= last_above + 1e-3);
  // The ideal loop follows its exact transient: the predicted settling is the same last crossing.
  BOOST_TEST(std::abs(r.predicted_settling_time - r.settling_time) < 2e-7,  // measured: 2.1e-8
             "predicted " << r.predicted_settling_time << " vs " << r.settling_time);
  BOOST_TEST(r.peak_torque >= row_torque * (1 - 1e-12));
  BOOST_TEST(r.peak_torque <= row_torque * (1 + 4e-7));  // measured: 4.7e-8
}

// --- the outcome's criteria -----------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(criteria_met_with_equality_are_converged_for_a_law_and_a_baseline) {
  // converged: final error <= final_error_deg and final rate <= final_rate_error (campaign.hpp). A run
  // flown again with the criteria set to its own final figures meets them with equality (the run is
  // deterministic); one ulp tighter on either, it does not.
  for (const bool baseline : {false, true}) {
    BOOST_TEST_CONTEXT((baseline ? "baseline:quaternion_pd" : "(5.7)-(5.12)")) {
      Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
      if (baseline) c.laws[0].baseline = BaselineSpec{"quaternion_pd", 1.0, 0.5, 0.2};
      for (RunSpec& law : c.laws) law.duration = 20;
      const RunDraw d = draw_run(c.seed, 1, c.dispersions, nominal_run(c.laws.front()));
      const RunResult first = fly_run(c, 0, d);
      BOOST_TEST_REQUIRE(first.final_error_deg > 0);
      BOOST_TEST_REQUIRE(first.final_rate > 0);
      c.criteria.final_error_deg = first.final_error_deg;
      c.criteria.final_rate_error = first.final_rate;
      const RunResult again = fly_run(c, 0, d);
      BOOST_TEST(again.final_error_deg == first.final_error_deg);
      BOOST_TEST(to_string(again.outcome) == std::string("converged"));
      Campaign tight = c;
      tight.criteria.final_error_deg = std::nextafter(first.final_error_deg, 0.0);
      BOOST_TEST(to_string(fly_run(tight, 0, d).outcome) == std::string("not_converged"));
      tight = c;
      tight.criteria.final_rate_error = std::nextafter(first.final_rate, 0.0);
      BOOST_TEST(to_string(fly_run(tight, 0, d).outcome) == std::string("not_converged"));
    }
  }
}

// --- the loops' timing and their intervals' bookkeeping -----------------------------------------

BOOST_AUTO_TEST_CASE(attitude_fixes_come_after_the_update_at_every_nth_step_against_a_twin_controller) {
  // AttitudeFixes{every = 4}: at t_k, k = 4, 8, … (not at k = 0), the measurement is folded in after
  // the update at t_k, so the torque held over [t_k, t_k+1] is the one formed before the fix, and the
  // next update starts from it (simulation.hpp, onboard_controller.hpp). A twin OnboardController fed
  // the loop's own sampled body states and the same biased gyro, with the fix applied after its
  // update at the same steps, must form the same torques; the measurement is called at those t_k only.
  const Law law = Law::find("(5.7)-(5.12)");
  const InertiaTensor J(body());
  LoopSetup setup{law, ScalarGains(1.0, 0.25), J};
  const ConingProgram program(Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 1, 0).normalized())),
                              ConingAngle{0.06, 0.03, 0.4}, ConingAngle{0.04, 0.02, 0.7});
  const ProgramSample p0 = program.at(0.0);
  const BodyState start{(p0.lambda * Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d(0, 1, 2).normalized()))).normalized(),
                        Eigen::Vector3d(0.05, -0.02, 0.03)};
  const Eigen::Vector3d bias(2e-3, -1e-3, 1.5e-3);
  const RateSensor gyro = [bias](double, const Eigen::Vector3d& w) { return (w + bias).eval(); };
  std::vector<double> measured_at;
  AttitudeFixes fixes{4, [&measured_at](double t, const Eigen::Quaterniond& truth) {
                        measured_at.push_back(t);
                        return truth;
                      }, 0.5, 0};
  const double dt = 0.1;
  std::vector<LoopSample> samples;
  fly_onboard(setup, program, no_torque(), start, 6.0, dt, gyro, [&samples](const LoopSample& s) { samples.push_back(s); },
              {}, fixes);
  BOOST_TEST_REQUIRE(samples.size() == 61u);
  OnboardController twin(law, setup.gains, J, start.lambda);
  double worst = 0;
  std::vector<double> expected_at;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const LoopSample& s = samples[k];
    const Eigen::Vector3d U = twin.update(dt, gyro(s.t, s.omega_x), program.at(s.t), Eigen::Vector3d::Zero());
    worst = std::max(worst, (U - s.torque).norm() / std::max(1e-300, U.norm()));
    if (k % 4 == 0 && k > 0) {
      twin.apply_attitude_fix(s.lambda, 0.5);
      expected_at.push_back(s.t);
    }
  }
  BOOST_TEST_MESSAGE("largest relative torque difference to the twin " << worst);
  BOOST_TEST(worst <= 1e-15);
  BOOST_TEST(measured_at == expected_at, "fixes measured at " << measured_at.size() << " steps, expected " << expected_at.size());
}

BOOST_AUTO_TEST_CASE(a_duration_that_is_a_multiple_of_dt_ends_with_a_sample_at_it) {
  // The sampled loop samples t_k = k dt for k = 0 … t_end/dt when t_end is a multiple of dt, though
  // the quotient rounds below k for some k (0.3 / 0.1 = 2.9999999999999996; also k = 6, 7, 12).
  const LoopSetup setup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), InertiaTensor(body())};
  const RestProgram program(Eigen::Quaterniond::Identity());
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())), Eigen::Vector3d::Zero()};
  for (int k = 1; k <= 12; ++k) {
    const double t_end = k / 10.0;  // the double nearest k/10
    const auto samples = simulate_onboard(setup, program, no_torque(), start, t_end, 0.1);
    BOOST_TEST(samples.size() == static_cast<std::size_t>(k + 1), "t_end " << t_end << ": " << samples.size() << " samples");
    BOOST_TEST(std::abs(samples.back().t - t_end) < 2e-15,  // measured: 2.2e-16
               "t_end " << t_end << ": last sample at " << samples.back().t);
  }
}

BOOST_AUTO_TEST_CASE(every_interval_ends_on_its_own_branch) {
  // loop_interval.hpp: the samples at an interval's ends are on its branch. For the continuous loop
  // under a norm and a box limit (the saturated slew: saturated, then not) and the continuous
  // baseline through its sign switch under a box limit: start().saturated and end().saturated are
  // saturated(), a baseline's start().sign is its end().sign, and the next interval starts where
  // this one ends.
  const Law law = Law::find("(5.7)-(5.12)");
  const InertiaTensor J(body());
  const Eigen::Quaterniond slew(0.08715574274765814, 0.4066947824651193, 0.8133895649302386, -0.4066947824651193);
  const RestProgram rest(Eigen::Quaterniond::Identity());
  for (const ActuatorLimits::Kind kind : {ActuatorLimits::Kind::norm, ActuatorLimits::Kind::box}) {
    LoopSetup setup{law, ScalarGains(1.0, 0.25), J};
    setup.plant.actuator.kind = kind;
    setup.plant.actuator.max_torque = 0.8;
    std::size_t switches = 0, bad = 0;
    bool last = false, first = true;
    double last_end = 0;
    fly_closed_loop_intervals(setup, rest, no_torque(), BodyState{slew.normalized(), Eigen::Vector3d::Zero()}, 30.0,
                              [&](const LoopInterval& I) {
                                if (!first && I.saturated() != last) ++switches;
                                if (I.start().saturated != I.saturated() || I.end().saturated != I.saturated()) ++bad;
                                if (!first && I.start().t != last_end) ++bad;
                                last = I.saturated(), first = false, last_end = I.end().t;
                              });
    BOOST_TEST_REQUIRE(switches >= 1u);
    BOOST_TEST(bad == 0u, bad << " intervals off their branch");
  }
  BaselineSetup base{BaselineSpec{"quaternion_pd", 1.0, 0.5, 0.2}, J};
  base.plant.actuator.kind = ActuatorLimits::Kind::box;
  base.plant.actuator.max_torque = 0.5;
  // From ν0 just below 0 turning further: the memoryless sign switches once the body passes 180°.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -1, 2).normalized();
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(179 * kPi / 180, axis)), 0.2 * axis};
  std::size_t sign_switches = 0, saturated = 0, bad = 0;
  int last_sign = 0;
  fly_baseline_intervals(base, rest, no_torque(), start, 60.0, 0.0, RateSensor(), AttitudeMeasurement(), [&](const LoopInterval& I) {
    if (last_sign != 0 && I.start().sign != last_sign) ++sign_switches;
    if (I.saturated()) ++saturated;
    if (I.start().sign != I.end().sign) ++bad;
    if (I.start().saturated != I.saturated() || I.end().saturated != I.saturated()) ++bad;
    last_sign = I.end().sign;
  });
  BOOST_TEST_REQUIRE(sign_switches >= 1u);
  BOOST_TEST_REQUIRE(saturated >= 1u);
  BOOST_TEST(bad == 0u, bad << " baseline intervals off their branch");
  // The sampled loops, paper law and baseline at 4 Hz under the box limit: an interval holds the
  // update's torque, so its flag is that sample's, at both ends.
  LoopSetup sampled{law, ScalarGains(1.0, 0.25), J};
  sampled.plant.actuator = base.plant.actuator;
  for (const bool baseline : {false, true}) {
    std::size_t held_saturated = 0, off = 0;
    const IntervalObserver check = [&](const LoopInterval& I) {
      if (I.saturated()) ++held_saturated;
      if (I.start().saturated != I.saturated() || I.end().saturated != I.saturated()) ++off;
    };
    if (baseline)
      fly_baseline_intervals(base, rest, no_torque(), start, 30.0, 0.25, RateSensor(), AttitudeMeasurement(), check);
    else
      fly_onboard_intervals(sampled, rest, no_torque(), BodyState{slew.normalized(), Eigen::Vector3d::Zero()}, 30.0, 0.25,
                            RateSensor(), check);
    BOOST_TEST_CONTEXT((baseline ? "sampled baseline" : "sampled paper law")) {
      BOOST_TEST_REQUIRE(held_saturated >= 1u);
      BOOST_TEST(off == 0u, off << " intervals off their branch");
    }
  }
}

namespace {

// How an interval's extension meets its own definition (loop_interval.hpp), the worst over a run:
// `probe` the miss of along(from_end, ±h) from at(t_e ± h), h = 1e-4 of the interval, as a fraction
// of the change of ω_X and λ over h (a second-order remainder: small); `joint` the gap from
// at(t1 − δ) to end(), δ = 1e-3 of the interval, as a fraction of the change over the δ before
// (about 1 when the extension runs into the end).
struct ExtensionCheck {
  double probe = 0, joint = 0;
  std::size_t intervals = 0;
  static double distance(const LoopSample& a, const LoopSample& b) {
    return (a.omega_x - b.omega_x).norm() + (a.lambda.coeffs() - b.lambda.coeffs()).norm();
  }
  void operator()(const LoopInterval& I) {
    const double span = I.end().t - I.start().t, h = 1e-4 * span, d = 1e-3 * span;
    for (const bool from_end : {false, true}) {
      const LoopSample& e = from_end ? I.end() : I.start();
      const double step = from_end ? -h : h;
      const LoopSample solution = I.at(e.t + step);
      const double change = distance(solution, e);
      if (change > 0) probe = std::max(probe, distance(I.along(from_end, step), solution) / change);
    }
    const LoopSample a = I.at(I.end().t - 2 * d), b = I.at(I.end().t - d);
    if (distance(a, b) > 0) joint = std::max(joint, distance(b, I.end()) / distance(a, b));
    ++intervals;
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(every_loops_interval_extension_meets_its_ends_and_its_tangent) {
  // The sampled slew at 4 Hz (OnboardInterval), the continuous slew under a norm limit
  // (HybridInterval of the paper's loop), and the quaternion PD baseline under a box limit, sampled at
  // 4 Hz (its SampledInterval) and continuous (its HybridInterval).
  SaturatedSlewLike c;
  const double dt = 0.25;
  BaselineSetup base{BaselineSpec{"quaternion_pd", 0.8, 0.5, 0.2}, c.setup.inertia};
  base.plant.actuator.kind = ActuatorLimits::Kind::box;
  base.plant.actuator.max_torque = 0.8;
  LoopSetup limited = c.setup;
  limited.plant.actuator.kind = ActuatorLimits::Kind::norm;
  limited.plant.actuator.max_torque = 0.8;
  std::vector<std::pair<const char*, ExtensionCheck>> checks(4);
  checks[0].first = "onboard 4 Hz", checks[1].first = "continuous, norm limit";
  checks[2].first = "baseline 4 Hz, box limit", checks[3].first = "baseline continuous, box limit";
  fly_onboard_intervals(c.setup, c.program, no_torque(), c.start, 20.0, dt, RateSensor(), std::ref(checks[0].second));
  fly_closed_loop_intervals(limited, c.program, no_torque(), c.start, 20.0, std::ref(checks[1].second));
  fly_baseline_intervals(base, c.program, no_torque(), c.start, 20.0, dt, RateSensor(), AttitudeMeasurement(),
                         std::ref(checks[2].second));
  fly_baseline_intervals(base, c.program, no_torque(), c.start, 20.0, 0.0, RateSensor(), AttitudeMeasurement(),
                         std::ref(checks[3].second));
  for (const auto& [name, x] : checks) {
    BOOST_TEST_MESSAGE(name << ": tangent probe miss / change " << x.probe << ", end joint " << x.joint << " over "
                            << x.intervals << " intervals");
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST_REQUIRE(x.intervals > 10u);
      BOOST_TEST(x.probe < 2.5e-4);  // measured: 6.2e-6 … 2.8e-5
      BOOST_TEST(x.joint < 1.0015);  // measured: 1.00011 … 1.00016
    }
  }
}

// --- campaign bookkeeping -----------------------------------------------------------------------

namespace {

RunResult result(std::uint64_t run, RunOutcome outcome, double settling, double torque, double saturated, double phi0) {
  RunResult r;
  r.run = run, r.outcome = outcome, r.settling_time = settling, r.peak_torque = torque, r.saturated_time = saturated;
  r.phi0_deg = phi0;
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_summary_counts_ranks_and_states_its_runs_by_their_outcomes) {
  // Seven runs by hand (campaign_summary.hpp): four converged, one not converged, one failed, one
  // refused (its figures never enter). Ties rank the smaller run index first.
  const std::vector<RunResult> runs{
      result(0, RunOutcome::converged, 10, 1.0, 0, 5),      result(1, RunOutcome::converged, 30, 3.0, 2.5, 15),
      result(2, RunOutcome::not_converged, 5, 2.0, 0, 25),  result(3, RunOutcome::failed, INFINITY, 0.5, 0, 35),
      result(4, RunOutcome::refused, 0, 99.0, 9.0, 12),     result(5, RunOutcome::converged, 30, 3.0, 0.1, 175),
      result(6, RunOutcome::converged, 20, 0.2, 0, 95)};
  const LawSummary s = summarize(runs, 0.9);
  BOOST_TEST(s.runs == 7u);
  BOOST_TEST(s.flown == 6u);
  BOOST_TEST(s.converged == 4u);
  BOOST_TEST(s.not_converged == 1u);
  BOOST_TEST(s.failed == 1u);
  BOOST_TEST(s.refused == 1u);
  BOOST_TEST(s.saturated == 2u);  // runs 1 and 5: saturated for some time
  // Not converged or failed first (their settling counts as infinite), then the slowest to settle.
  BOOST_TEST(s.worst_settling == (std::vector<std::uint64_t>{2, 3, 1, 5, 6}), boost::test_tools::per_element());
  BOOST_TEST(s.worst_torque == (std::vector<std::uint64_t>{1, 5, 2, 0, 3}), boost::test_tools::per_element());
  // Settling over the flown runs, infinite for the two that did not converge: 10 20 30 30 ∞ ∞;
  // nearest rank 3 of 6 for the median.
  BOOST_TEST(s.settling_time.count == 6u);
  BOOST_TEST(s.settling_time.values[0] == 30.0);
  BOOST_TEST(s.settling_time.values[1] == INFINITY);
  BOOST_TEST(s.peak_torque.values[4] == 3.0);  // the refused run's 99 is not a flown figure
  BOOST_TEST(s.saturated_time.values[4] == 2.5);
  BOOST_TEST(s.converged_lower_bound == success_lower_bound(6, 4, 0.9));
  // 10° bins of φ0: 5 → 0, 12 and 15 → 1, 25 → 2, 35 → 3, 95 → 9, 175 → 17.
  const std::vector<std::pair<std::size_t, std::array<std::uint64_t, 3>>> bins{
      {0, {1, 0, 0}}, {1, {2, 1, 0}}, {2, {1, 0, 1}}, {3, {1, 0, 1}}, {9, {1, 0, 0}}, {17, {1, 0, 0}}};
  std::uint64_t binned = 0;
  for (const AngleBin& b : s.phi0_bins) binned += b.runs;
  BOOST_TEST(binned == 7u);
  for (const auto& [b, counts] : bins) {
    BOOST_TEST(s.phi0_bins[b].runs == counts[0], "bin " << b);
    BOOST_TEST(s.phi0_bins[b].refused == counts[1], "bin " << b);
    BOOST_TEST(s.phi0_bins[b].failures == counts[2], "bin " << b);
  }
  const std::string statement = reviewer_statement(s);
  BOOST_TEST(statement.find("(6 flown runs, 2 not converged, 1 refused and not flown)") != std::string::npos, statement);
}

BOOST_AUTO_TEST_CASE(a_refused_draw_keeps_its_run_index) {
  // run_indices(n) is 0 … n − 1; a run whose draw is refused (no physical body within max_draws:
  // every moment scaled by 1 − 1 = 0) is recorded under its own index, not its position.
  BOOST_TEST(run_indices(4) == (std::vector<std::uint64_t>{0, 1, 2, 3}), boost::test_tools::per_element());
  Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  c.dispersions.inertia = InertiaDispersion{InertiaDispersion::Distribution::uniform, {-1, -1}, 0, false};
  const CampaignResults r = run_campaign(c, {5, 9}, 1);
  BOOST_TEST_REQUIRE(r.by_law.at(0).size() == 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const RunResult& x = r.by_law[0][i];
    BOOST_TEST(x.run == (i == 0 ? 5u : 9u));
    BOOST_TEST(to_string(x.outcome) == std::string("refused"));
    BOOST_TEST(x.message.find("run " + std::to_string(x.run)) != std::string::npos, x.message);
  }
}

BOOST_AUTO_TEST_CASE(a_runs_sample_count_is_the_samples_its_loop_formed) {
  // RunResult::samples: the control steps of a sampled run (k = 0 … 20 at 10 Hz over 2 s), the
  // samples fly_closed_loop hands its observer for a continuous one (its start and every step's end).
  Campaign c = turned_campaign("(5.7)-(5.12)", ScalarGains(1.0, 0.25));
  for (RunSpec& law : c.laws) law.duration = 2;
  const RunDraw d = draw_run(c.seed, 0, c.dispersions, nominal_run(c.laws.front()));
  const RunResult continuous = fly_run(c, 0, d);
  const RunSpec rc = build_run(c, 0, d);
  std::uint64_t observed = 0;
  fly_closed_loop(rc.setup, *rc.program, rc.torque, rc.initial, rc.duration,
                  [&observed](const LoopSample&) { ++observed; }, rc.tolerances);
  BOOST_TEST(continuous.samples == observed);
  for (RunSpec& law : c.laws) law.rate_hz = 10;
  const RunResult sampled = fly_run(c, 0, d);
  BOOST_TEST_REQUIRE(to_string(sampled.outcome) != std::string("refused"), sampled.message);
  BOOST_TEST(sampled.samples == 21u);
  BOOST_TEST(sampled.end_time == 2.0);
}

// --- the baselines' loops -----------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(a_sampled_baselines_limits_act_on_its_delivered_torque_against_a_twin_law) {
  // The sampled baseline at 10 Hz under a box limit of 0.6 N m and a rate limit of 0.5 N m/s
  // (actuator.hpp): at k = 0 the command box-clipped; then each component also within max_rate dt
  // of the torque delivered at the previous step. A twin BaselineLaw fed the loop's own sampled
  // states forms the commands.
  const InertiaTensor J(body());
  const BaselineSpec spec{"quaternion_pd", 0.8, 0.5, 0.2};
  BaselineSetup setup{spec, J};
  setup.plant.actuator.kind = ActuatorLimits::Kind::box;
  setup.plant.actuator.max_torque = 0.6;
  setup.plant.actuator.max_rate = 0.5;
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, -1).normalized())),
                        Eigen::Vector3d(0.05, 0, -0.02)};
  const double dt = 0.1;
  std::vector<LoopSample> samples;
  fly_baseline(setup, rest, no_torque(), start, 30.0, dt, RateSensor(), AttitudeMeasurement(),
               [&samples](const LoopSample& s) { samples.push_back(s); });
  BaselineLaw twin(spec, J);
  double worst = 0;
  std::size_t rate_limited = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const LoopSample& s = samples[k];
    const Eigen::Vector3d command = twin.torque(s.lambda, s.omega_x, rest.at(s.t), Eigen::Vector3d::Zero());
    Eigen::Vector3d u = command.cwiseMax(-0.6).cwiseMin(0.6);
    if (k > 0) {
      const Eigen::Vector3d step = Eigen::Vector3d::Constant(0.5 * dt);
      const Eigen::Vector3d limited = u.cwiseMax(previous - step).cwiseMin(previous + step);
      rate_limited += limited != u;
      u = limited;
    }
    worst = std::max(worst, (u - s.torque).norm());
    previous = s.torque;
  }
  BOOST_TEST_MESSAGE("largest difference to the twin's limited command " << worst << " N m; " << rate_limited
                                                                           << " steps rate-limited");
  BOOST_TEST_REQUIRE(rate_limited > 5u);
  BOOST_TEST(samples.front().torque.cwiseAbs().maxCoeff() > 0.5 * dt);  // the first step is not rate-limited from 0
  BOOST_TEST(worst <= 1e-15);
}

BOOST_AUTO_TEST_CASE(a_sampled_baseline_does_not_depend_on_its_attitude_sensors_sign) {
  // λ and −λ are one attitude: a sensor that returns its quaternion with q0 >= 0 must fly the
  // hysteretic baseline as the truth does (baseline_loop.cpp takes the measurement on the
  // integrated λ's sign). From λ with λ0 < 0 at 170° (ν0 inside the hysteresis band), where the
  // sign matters to the law's memory.
  const InertiaTensor J(body());
  const BaselineSetup setup{BaselineSpec{"hysteretic_quaternion_pd", 0.8, 0.5, 0.2}, J};
  const RestProgram rest(Eigen::Quaterniond::Identity());
  Eigen::Quaterniond l0(Eigen::AngleAxisd(170 * kPi / 180, Eigen::Vector3d(1, 2, -1).normalized()));
  l0.coeffs() = -l0.coeffs();
  const BodyState start{l0, Eigen::Vector3d::Zero()};
  auto fly = [&](const AttitudeMeasurement& sensor) {
    std::vector<LoopSample> out;
    fly_baseline(setup, rest, no_torque(), start, 20.0, 0.05, RateSensor(), sensor,
                 [&out](const LoopSample& s) { out.push_back(s); });
    return out;
  };
  const auto truth = fly({});
  const auto canonical = fly([](double, const Eigen::Quaterniond& q) {
    return q.w() < 0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
  });
  BOOST_TEST_REQUIRE(truth.size() == canonical.size());
  double worst = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) worst = std::max(worst, (truth[k].torque - canonical[k].torque).norm());
  BOOST_TEST(worst == 0.0, "largest torque difference " << worst << " N m");
}

BOOST_AUTO_TEST_CASE(the_continuous_and_the_sampled_baseline_feel_the_same_unmodelled_torque) {
  // An unmodelled constant torque (PlantTruth::unmodelled: on the body, not told to the law) offsets
  // the baseline's rest attitude; the continuous loop and the sampled one at 1 kHz (first order in
  // dt) must come to the same offset, which is far from zero.
  const InertiaTensor J(body());
  BaselineSetup setup{BaselineSpec{"quaternion_pd", 0.8, 0.5, 0.2}, J};
  setup.plant.unmodelled = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d(0.05, -0.03, 0.02).eval();
  };
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())), Eigen::Vector3d::Zero()};
  auto final_attitude = [&](double dt) {
    LoopSample last{};
    fly_baseline(setup, rest, no_torque(), start, 40.0, dt, RateSensor(), AttitudeMeasurement(),
                 [&last](const LoopSample& s) { last = s; });
    return last.lambda;
  };
  const Eigen::Quaterniond continuous = final_attitude(0.0), sampled = final_attitude(1e-3);
  const double offset = angle_deg(continuous), gap = angle_deg(continuous.conjugate() * sampled);
  BOOST_TEST_MESSAGE("offset " << offset << " deg, continuous vs sampled " << gap << " deg");
  BOOST_TEST_REQUIRE(offset > 0.1);
  BOOST_TEST(gap < 4e-8);  // measured: 4.2e-9 deg
}

BOOST_AUTO_TEST_CASE(a_baselines_peak_torque_at_its_sign_switch_is_the_old_branchs) {
  // The memoryless quaternion PD pushed through 180° by an unmodelled torque of 8 N m it cannot hold:
  // at ν0 = 0 its position term turns from opposing the motion, as the damping does, to aiding it, so
  // |U_X| peaks at the switch, on the branch that ends there. Flown to 1 s past the switch, the run's
  // peak torque (RunFigures on the continuous solution) must be at or above that branch's torque
  // along its pieces (rows every 1/200 of each, ends included), and no higher.
  const InertiaTensor J(body());
  BaselineSetup setup{BaselineSpec{"quaternion_pd", 0.8, 0.5, 0.2}, J};
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -1, 2).normalized();
  setup.plant.unmodelled = [axis](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return (8.0 * axis).eval(); };
  const RestProgram rest(Eigen::Quaterniond::Identity());
  const BodyState start{Eigen::Quaterniond(Eigen::AngleAxisd(170 * kPi / 180, axis)), Eigen::Vector3d::Zero()};
  auto fly = [&](double t_end, RunFigures* f, double* row_peak, double* before_switch) {
    double switch_time = INFINITY;
    int last_sign = 0;
    fly_baseline_intervals(setup, rest, no_torque(), start, t_end, 0.0, RateSensor(), AttitudeMeasurement(), [&](const LoopInterval& I) {
      if (f) (*f)(I);
      if (last_sign != 0 && I.start().sign != last_sign && switch_time == INFINITY) {
        switch_time = I.start().t;
        if (before_switch) *before_switch = *row_peak;
      }
      if (row_peak)
        for (int k = 0; k <= 200; ++k)
          *row_peak = std::max(*row_peak, I.at(I.start().t + k * (I.end().t - I.start().t) / 200).torque.norm());
      last_sign = I.end().sign;
    });
    return switch_time;
  };
  const double t_switch = fly(30.0, nullptr, nullptr, nullptr);
  BOOST_TEST_REQUIRE(t_switch < 29.0);
  RunFigures f(rest, [](double) { return 0.0; }, 1.0);
  double row_peak = 0, before_switch = 0;
  fly(t_switch + 1.0, &f, &row_peak, &before_switch);
  BOOST_TEST_MESSAGE("switch at " << t_switch << " s; peak torque " << f.peak_torque << ", rows " << row_peak << " (rel "
                                  << f.peak_torque / row_peak - 1 << "); largest row before the switch " << before_switch
                                  << " N m");
  BOOST_TEST_REQUIRE(f.sign_switches == 1u);
  BOOST_TEST_REQUIRE(before_switch == row_peak);  // the peak is reached on the branch that ends at the switch
  BOOST_TEST(f.peak_torque >= row_peak);
  BOOST_TEST(f.peak_torque <= row_peak * (1 + 1e-12));  // measured: equal (the peak is the piece's end)
}
