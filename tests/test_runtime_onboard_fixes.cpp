#define BOOST_TEST_MODULE runtime_onboard_fixes
// The onboard controller's attitude source beyond the gyro (onboard_controller.hpp): attitude fixes
// folded into λ without restarting s, ω0, the gyro-bias estimate from them (the bias term of
// Mahony, Hamel & Pflimlin's explicit complementary filter, sampled at the fixes), and the
// external-estimate mode. Law (5.7)-(5.12), p0 = 1, q0 = 0.25, 100 Hz, the body integrated by
// propagate_plant. Figures print with --log_level=message.
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "tests/test_runtime_onboard_support.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;
using namespace etalon::test::onboard;

namespace {

const double kArcsec = kDeg / 3600.0;
const double kDt = 0.01;  // 100 Hz
// 1e-3 rad/s about a skew axis.
const Eigen::Vector3d kBias = 1e-3 * Eigen::Vector3d(1, -2, 0.7).normalized();
const double kRateNoise = 1e-4;      // rad/s per axis per sample
const double kFixNoise = 10 * kArcsec;  // rad per axis
const double kFixGain = 1.0;
const double kBiasGain = 0.25;

Law law() { return Law::find("(5.7)-(5.12)"); }

Eigen::Quaterniond attitude(const PlantState& x) {
  return Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
}
Eigen::Vector3d rate(const PlantState& x) { return {x[4], x[5], x[6]}; }

struct Options {
  bool fixes = false;
  bool bias_estimate = false;
  bool external_truth = false;  // the exact body attitude as the external estimate at each sample
  bool gyro_errors = true;      // bias and white noise on the gyro
  BodyState start{kProgramAttitude, Eigen::Vector3d::Zero()};
  double t_end = 300.0;
};

struct Run {
  double final_error_deg = 0;
  double max_error_deg = 0;        // after the first 60 s (the bias estimate's settling)
  double max_error_10_deg = 0;     // after the first 10 s
  int s_returned_to_1 = 0;         // samples after the first second with s == 1 exactly
  double max_s_jump = 0;           // largest |s(t_k) − s(t_{k−1})| after the first sample
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaterniond> body;  // the body's λ at each sample
};

// A standard normal deviate by Box–Muller from the 64-bit Mersenne Twister (whose sequence the
// standard fixes, unlike std::normal_distribution's), so the run is the same on every library.
double gaussian(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// The sampled loop of fly_onboard, with the gyro model, the fixes and the estimate in the loop.
Run fly(const Options& o) {
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  const ExternalTorque M = no_torque();
  OnboardController c(law(), kGains, J, o.start.lambda);
  if (o.bias_estimate) c.enable_bias_estimate(kBiasGain);
  std::mt19937_64 rng(20080501);
  auto noise = [&](double sigma) { return Eigen::Vector3d(sigma * gaussian(rng), sigma * gaussian(rng), sigma * gaussian(rng)); };
  const Eigen::Vector4d l0 = to_vector4(o.start.lambda);
  PlantState x{l0[0], l0[1], l0[2], l0[3], o.start.omega_x[0], o.start.omega_x[1], o.start.omega_x[2]};
  PlantRate carried;
  const int count = static_cast<int>(std::lround(o.t_end / kDt));
  Run r;
  double previous_s = 1.0;
  for (int k = 0; k <= count; ++k) {
    const double t = k * kDt;
    const Eigen::Quaterniond body = attitude(x);
    const Eigen::Vector3d omega = rate(x);
    const Eigen::Vector3d measured = o.gyro_errors ? Eigen::Vector3d(omega + kBias + noise(kRateNoise)) : omega;
    const ProgramSample p = rest.at(t);
    const Eigen::Vector3d U = o.external_truth ? c.update(kDt, measured, p, Eigen::Vector3d::Zero(), body)
                                               : c.update(kDt, measured, p, Eigen::Vector3d::Zero());
    if (o.fixes && k > 0 && k % 100 == 0)  // 1 Hz, at the sample after its update
      c.apply_attitude_fix(body * rotation_increment(noise(kFixNoise), 1.0), kFixGain);
    if (k > 0) r.max_s_jump = std::max(r.max_s_jump, std::abs(c.s() - previous_s));
    previous_s = c.s();
    if (t > 1.0 && c.s() == 1.0) ++r.s_returned_to_1;
    const double err = test::error_angle(body, kProgramAttitude) / kDeg;
    if (t > 10.0) r.max_error_10_deg = std::max(r.max_error_10_deg, err);
    if (t > 60.0) r.max_error_deg = std::max(r.max_error_deg, err);
    r.final_error_deg = err;
    r.body.push_back(body);
    if (k == count) break;
    propagate_plant(J, M, U, x, t, (k + 1) * kDt, {1e-12, 1e-12}, &carried);
  }
  r.bias = c.bias();
  return r;
}

// A controller some way into a run from an error of 30°, the bias estimate on and one fix taken.
OnboardController running_controller() {
  const Eigen::Quaterniond start = kProgramAttitude * Eigen::Quaterniond(Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d(1, 2, -1).normalized()));
  OnboardController c(law(), kGains, InertiaTensor(test::scenario_inertia()), start);
  c.enable_bias_estimate(kBiasGain);
  const RestProgram rest(kProgramAttitude);
  const Eigen::Vector3d w(0.02, -0.01, 0.03);
  for (int k = 0; k < 50; ++k) c.update(kDt, w, rest.at(k * kDt), Eigen::Vector3d::Zero());
  c.apply_attitude_fix(c.lambda() * rotation_increment(Eigen::Vector3d(1e-3, 0, 0), 1.0), 0.5);
  for (int k = 50; k < 100; ++k) c.update(kDt, w, rest.at(k * kDt), Eigen::Vector3d::Zero());
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(fixes_at_1_hz_and_the_bias_estimate_hold_a_biased_noisy_gyro_on_the_program) {
  // Rest program, 300 s, gyro bias 1e-3 rad/s about a skew axis and 1e-4 rad/s white noise per
  // sample; fixes at 1 Hz with 10 arcsec noise per axis, gain 1, bias gain 0.25.
  Options with;
  with.fixes = true;
  with.bias_estimate = true;
  const Run fixed = fly(with);
  Options fixes_only = with;
  fixes_only.bias_estimate = false;
  const Run unbiased = fly(fixes_only);
  const Run gyro_only = fly(Options{});
  BOOST_TEST_MESSAGE("final error: fixes + bias estimate " << fixed.final_error_deg << " deg (max after 10 s "
                     << fixed.max_error_10_deg << ", after 60 s " << fixed.max_error_deg << "), fixes only " << unbiased.final_error_deg
                     << " deg, gyro only " << gyro_only.final_error_deg << " deg; bias estimate "
                     << format_vector(fixed.bias) << " against " << format_vector(kBias)
                     << " rad/s; max |ds| per sample " << fixed.max_s_jump);
  BOOST_TEST(fixed.final_error_deg <= 0.01);
  BOOST_TEST(fixed.max_error_deg <= 0.01);  // every sample once the bias estimate has settled
  // b̂ within its noise floor: 10" fixes through k_b δθ/Δt_fix, a few 1e-5 rad/s (4.5e-5 measured).
  BOOST_TEST((fixed.bias - kBias).norm() < 0.15 * kBias.norm());
  // s, ω0 were never restarted: s moves continuously and never comes back to its start value 1.
  BOOST_TEST(fixed.s_returned_to_1 == 0);
  BOOST_TEST(fixed.max_s_jump < 1e-3);
  // Without fixes the bias walks the body off by degrees (|b| t ≈ 17° less the transient's lag).
  BOOST_TEST(gyro_only.final_error_deg > 1.0);
  BOOST_TEST(gyro_only.final_error_deg > 100 * fixed.final_error_deg);
  // Fixes without the bias estimate bound the walk to the drift between fixes and its response.
  BOOST_TEST(unbiased.final_error_deg < gyro_only.final_error_deg);
}

BOOST_AUTO_TEST_CASE(a_fix_with_gain_1_takes_the_measurement_and_keeps_the_states) {
  OnboardController c = running_controller();
  const Snapshot before(c);
  BOOST_TEST(c.s() != 1.0);
  BOOST_TEST(c.omega0() != 0.0);
  const Eigen::Quaterniond measured =
      c.lambda() * rotation_increment(Eigen::Vector3d(2e-3, -1e-3, 5e-4), 1.0);
  c.apply_attitude_fix(measured, 1.0);
  const Eigen::Quaterniond expected = normalized_unit(measured, "expected");
  for (int i = 0; i < 4; ++i) BOOST_TEST(c.lambda().coeffs()[i] == expected.coeffs()[i]);
  BOOST_TEST((c.states().array() == before.states.array()).all());
  BOOST_TEST(c.time_since_fix() == 0.0);
  // −q is the same attitude: it is taken on λ's hemisphere, so λ does not flip.
  OnboardController d = running_controller();
  Eigen::Quaterniond flipped = measured;
  flipped.coeffs() = -measured.coeffs();
  d.apply_attitude_fix(flipped, 1.0);
  for (int i = 0; i < 4; ++i) BOOST_TEST(d.lambda().coeffs()[i] == expected.coeffs()[i]);
  // A gain k < 1 turns λ by k δθ toward the measurement, about the same axis.
  OnboardController h = running_controller();
  const Eigen::Quaterniond lambda0 = h.lambda();
  h.apply_attitude_fix(measured, 0.5);
  const Eigen::Quaterniond half = lambda0 * rotation_increment(Eigen::Vector3d(2e-3, -1e-3, 5e-4), 0.5);
  BOOST_TEST((h.lambda().coeffs() - half.coeffs()).norm() < 1e-15);
  BOOST_TEST((h.states().array() == before.states.array()).all());
  // The bias step: δθ over the 0.5 s since the previous fix, with gain 0.25.
  const Eigen::Vector3d db = -kBiasGain * Eigen::Vector3d(2e-3, -1e-3, 5e-4) / 0.5;
  BOOST_TEST((c.bias() - (before.bias + db)).norm() < 1e-15);
  BOOST_TEST((c.previous_rate() - (before.previous_rate - db)).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(refused_fixes_and_estimates_change_nothing) {
  OnboardController c = running_controller();
  const Snapshot before(c);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Quaterniond good = c.lambda();
  require_throw_naming([&] { c.apply_attitude_fix(Eigen::Quaterniond(0, 0, 0, 0), 1.0); }, {"attitude fix", "(0, 0, 0, 0)"});
  BOOST_TEST((Snapshot(c) == before));
  require_throw_naming([&] { c.apply_attitude_fix(Eigen::Quaterniond(1.1, 0, 0, 0), 1.0); }, {"attitude fix", "1.1"});
  BOOST_TEST((Snapshot(c) == before));
  require_throw_naming([&] { c.apply_attitude_fix(Eigen::Quaterniond(nan, 0, 0, 0), 1.0); }, {"attitude fix", "nan"});
  BOOST_TEST((Snapshot(c) == before));
  for (double gain : {0.0, -0.5, 1.5, nan, HUGE_VAL}) {
    require_throw_naming([&] { c.apply_attitude_fix(good, gain); }, {"attitude fix gain", format_number(gain)});
    BOOST_TEST((Snapshot(c) == before));
  }
  // A fix 90° off after 0.5 s would make the bias estimate ~0.8 rad/s: an outlier, refused.
  const Eigen::Quaterniond outlier = good * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  require_throw_naming([&] { c.apply_attitude_fix(outlier, 1.0); }, {"bias estimate", "0.1"});
  BOOST_TEST((Snapshot(c) == before));
  for (double gain : {0.0, 1.5, nan})
    require_throw_naming([&] { c.enable_bias_estimate(gain); }, {"bias estimate gain", format_number(gain)});
  for (double limit : {0.0, -1.0, nan, HUGE_VAL, 0.1 * c.bias().norm()})
    require_throw_naming([&] { c.enable_bias_estimate(0.1, limit); }, {"bias estimate limit", format_number(limit)});
  BOOST_TEST((Snapshot(c) == before));
  const RestProgram rest(kProgramAttitude);
  require_throw_naming([&] { c.update(kDt, Eigen::Vector3d::Zero(), rest.at(1.0), Eigen::Vector3d::Zero(), Eigen::Quaterniond(2, 0, 0, 0)); },
                       {"attitude estimate", "(2, 0, 0, 0)"});
  BOOST_TEST((Snapshot(c) == before));
  // ... and a good fix is then taken as by a twin that never saw the refused calls.
  OnboardController twin = running_controller();
  const Eigen::Quaterniond m = good * rotation_increment(Eigen::Vector3d(1e-4, 2e-4, 0), 1.0);
  c.apply_attitude_fix(m, 0.5);
  twin.apply_attitude_fix(m, 0.5);
  BOOST_TEST((Snapshot(c) == Snapshot(twin)));
}

BOOST_AUTO_TEST_CASE(fixes_and_the_bias_estimate_unused_leave_update_as_it_was) {
  // enable_bias_estimate with no fix yet (b̂ = 0) and the plain update: the same numbers bit for bit.
  const BodyState s0 = test::scenario_start(test::scenario_program());
  const ConingProgram program = test::scenario_program();
  const InertiaTensor J(test::scenario_inertia());
  OnboardController a(law(), kGains, J, s0.lambda), b(law(), kGains, J, s0.lambda);
  b.enable_bias_estimate(0.2);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d w = s0.omega_x * std::cos(0.01 * k);
    const Eigen::Vector3d ua = a.update(kDt, w, program.at(k * kDt), Eigen::Vector3d::Zero());
    const Eigen::Vector3d ub = b.update(kDt, w, program.at(k * kDt), Eigen::Vector3d::Zero());
    BOOST_TEST(((ua.array() == ub.array()).all()));
  }
  BOOST_TEST((Snapshot(a).lambda.array() == Snapshot(b).lambda.array()).all());
  BOOST_TEST((a.states().array() == b.states().array()).all());
}

BOOST_AUTO_TEST_CASE(reset_keeps_the_bias_estimate_and_restarts_the_fix_clock) {
  OnboardController c = running_controller();
  const Eigen::Vector3d b = c.bias();
  BOOST_TEST(c.time_since_fix() == 0.5, boost::test_tools::tolerance(1e-12));
  c.reset(c.lambda(), Eigen::Vector3d(0.01, 0, 0));
  BOOST_TEST((c.bias().array() == b.array()).all());
  BOOST_TEST((c.previous_rate() - (Eigen::Vector3d(0.01, 0, 0) - b)).norm() == 0.0);
  BOOST_TEST(c.s() == 1.0);
  BOOST_TEST(c.time_since_fix() == 0.0);
  // The first fix after the reset corrects λ only.
  const RestProgram rest(kProgramAttitude);
  c.update(kDt, Eigen::Vector3d(0.01, 0, 0), rest.at(0.0), Eigen::Vector3d::Zero());
  c.apply_attitude_fix(c.lambda() * rotation_increment(Eigen::Vector3d(1e-3, 0, 0), 1.0), 1.0);
  BOOST_TEST((c.bias().array() == b.array()).all());
}

BOOST_AUTO_TEST_CASE(external_truth_at_every_sample_converges_like_the_true_rate_loop) {
  // From 120° and a 0.2 rad/s tumble, the exact gyro: the loop given the body's own λ at each sample
  // and the gyro-only loop (simulate_onboard, exact rate) come to rest on the program alike.
  const Eigen::Quaterniond lambda0 = kProgramAttitude * Eigen::Quaterniond(Eigen::AngleAxisd(120 * kDeg, Eigen::Vector3d(1, -2, 0.5).normalized()));
  const BodyState start{lambda0, 0.2 * Eigen::Vector3d(0.3, 1, -0.5).normalized()};
  Options o;
  o.external_truth = true;
  o.gyro_errors = false;
  o.start = start;
  o.t_end = 100.0;
  const Run ext = fly(o);
  const InertiaTensor J(test::scenario_inertia());
  const std::vector<LoopSample> ref = simulate_onboard({law(), kGains, J}, RestProgram(kProgramAttitude), no_torque(), start, o.t_end, kDt, {1e-12, 1e-12});
  BOOST_TEST(ref.size() == ext.body.size());
  double gap = 0;
  for (std::size_t i = 0; i < std::min(ref.size(), ext.body.size()); ++i)
    gap = std::max(gap, test::error_angle(ext.body[i], ref[i].lambda));
  const double ref_final = test::error_angle(ref.back().lambda, kProgramAttitude) / kDeg;
  BOOST_TEST_MESSAGE("external truth: final error " << ext.final_error_deg << " deg, true-rate loop "
                     << ref_final << " deg, largest gap between the two " << gap / kDeg << " deg");
  BOOST_TEST(ext.final_error_deg < 0.01);
  BOOST_TEST(ref_final < 0.01);
  BOOST_TEST(gap < 2e-6);  // rad; measured 2.5e-7 (1.46e-5 deg)
  // With a biased, noisy gyro the true attitude still brings it to the program (no walk).
  o.gyro_errors = true;
  o.t_end = 300.0;
  const Run biased = fly(o);
  BOOST_TEST_MESSAGE("external truth, biased gyro: final error " << biased.final_error_deg << " deg");
  BOOST_TEST(biased.final_error_deg < 1.0);
}
