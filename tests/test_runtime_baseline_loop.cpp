#define BOOST_TEST_MODULE runtime_baseline_loop
// The classical baselines flown by runtime/simulation/baseline_loop.hpp, checked against what is
// independent of the loop: the small-angle linearization (runtime/design/small_angle_prediction.hpp)
// in the limit where it is exact, at rest and on a moving program (there for Basilisk's mrpPD a
// linearization of its own, with its gyroscopic coupling, integrated here), the sampled loop against the continuous one, the reference-form
// angle of the paper's laws against the attitude, and the classic behaviours: which way each law
// turns from ν0 slightly below 0 (the hysteretic law unwinds within its band, the memoryless ones do
// not), and the switch chattering that attitude noise near 180° causes in the memoryless law only.
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/settling_time.hpp"
#include "etalon/runtime/design/small_angle_prediction.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/attitude_sensor.hpp"
#include "etalon/runtime/simulation/baseline_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180 / kPi;
const InertiaTensor kJ((Eigen::Matrix3d() << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7).finished());
const RestProgram kRest(Eigen::Quaterniond::Identity());
const ExternalTorque kNone = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
  return Eigen::Vector3d::Zero().eval();
};
const Eigen::Vector3d kAxis = Eigen::Vector3d(1, 2, -1).normalized();

Eigen::Quaterniond about_axis(double deg) { return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180, kAxis)); }

const BaselineSpec spec_of(const std::string& kind) { return BaselineSpec{kind, 0.8, 0.5, 0.2}; }

std::vector<LoopSample> fly(const std::string& kind, const BodyState& start, double t_end, double dt,
                            const AttitudeMeasurement& attitude = {}, const RateSensor& gyro = {},
                            const ProgramMotion& program = kRest) {
  std::vector<LoopSample> out;
  fly_baseline(BaselineSetup{spec_of(kind), kJ}, program, kNone, start, t_end, dt, gyro, attitude,
               [&out](const LoopSample& s) { out.push_back(s); });
  return out;
}

// The continuous loop's rows every `step` on its continuous solution (OutputGrid), not its steps.
std::vector<LoopSample> rows(const std::string& kind, const BodyState& start, double t_end, double step) {
  std::vector<LoopSample> out;
  OutputGrid grid(step, t_end);
  fly_baseline_intervals(BaselineSetup{spec_of(kind), kJ}, kRest, kNone, start, t_end, 0, {}, {},
                         [&](const LoopInterval& piece) { grid(piece, [&out](const LoopSample& s) { out.push_back(s); }); });
  return out;
}

double phi_deg(const LoopSample& s) { return error_angle(s.lambda, Eigen::Quaterniond::Identity()) * kDeg; }

// The rotation vector θ of the error ν* (LoopSample::mu, scalar first), on the branch ν0 ≥ 0.
Eigen::Vector3d rotation_vector(const Eigen::Vector4d& mu) {
  const Eigen::Vector4d m = mu[0] < 0 ? (-mu).eval() : mu;
  const Eigen::Vector3d v = m.tail<3>();
  return v.norm() > 0 ? (2 * std::atan2(v.norm(), m[0]) / v.norm() * v).eval() : Eigen::Vector3d::Zero().eval();
}

// Basilisk's mrpPD linearized on a moving program, J θ̈ + P θ̇ + (K/4) θ + θ̇ × J ω_Z°(t) = 0
// (J Δω̇_X = −K σ − P Δω_X − Δω_X × J ω_X at σ ≈ θ/4, Δω_X ≈ θ̇, ω_X ≈ ω_Z°), by classical RK4 at
// step h: θ(t) at every multiple of h.
class CoupledLinearization {
 public:
  CoupledLinearization(const BaselineLaw& law, const ProgramMotion& program, const Eigen::Vector3d& theta0,
                       const Eigen::Vector3d& theta_dot0, double t_end, double h)
      : h_(h) {
    const Eigen::Matrix3d& J = kJ.matrix();
    const double K = law.position_gain(), P = law.rate_gain();
    auto f = [&](double t, const Eigen::Matrix<double, 6, 1>& x) {
      const Eigen::Vector3d th = x.head<3>(), thd = x.tail<3>();
      Eigen::Matrix<double, 6, 1> d;
      d << thd, kJ.inverse() * (-P * thd - K / 4 * th - thd.cross(J * program.at(t).omega_z));
      return d;
    };
    Eigen::Matrix<double, 6, 1> x;
    x << theta0, theta_dot0;
    const auto n = static_cast<std::size_t>(std::llround(t_end / h));
    theta_.push_back(theta0);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * h;
      const auto k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1), k3 = f(t + h / 2, x + h / 2 * k2), k4 = f(t + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      theta_.push_back(x.head<3>());
    }
  }
  // θ(t), linear between the steps (the steps are 1e-3 s: far below the figures compared).
  Eigen::Vector3d theta(double t) const {
    const double u = t / h_;
    const auto k = std::min(static_cast<std::size_t>(u), theta_.size() - 2);
    const double a = u - static_cast<double>(k);
    return (1 - a) * theta_[k] + a * theta_[k + 1];
  }

 private:
  double h_;
  std::vector<Eigen::Vector3d> theta_;
};

}  // namespace

BOOST_AUTO_TEST_CASE(at_small_angles_each_baseline_follows_its_linearization) {
  // 0.5° and 0.002 rad/s at rest: the linearization's neglected terms in φ are O(φ³) for the J-scaled
  // laws, so the flown angle stays within 5.8e-6 of the start angle's scale of the prediction; Basilisk's
  // mrpPD (on J's principal axes, SmallAnglePrediction::of_baseline with J) keeps −Δω_X × J Δω_X,
  // within 1e-4 of it.
  const Eigen::Vector3d rate(0.002, -0.001, 0.0015);
  for (const std::string& kind : baseline_ids()) {
    const BodyState start{about_axis(0.5), rate};
    const auto samples = rows(kind, start, 30, 0.01);
    const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec_of(kind), kJ, kRest.at(0), start);
    double worst = 0;
    for (const LoopSample& s : samples) worst = std::max(worst, std::abs(phi_deg(s) - lin.phi_deg(s.t)));
    BOOST_TEST_MESSAGE(kind << ": max |phi - phi_lin| " << worst << " deg over " << samples.size() << " rows");
    BOOST_TEST(worst < (kind == "basilisk_mrp_pd" ? 1e-4 : 5.8e-6) * 0.5);
    BOOST_TEST(phi_deg(samples.back()) < 1e-3);
    BOOST_TEST(samples.back().t == 30.0);
  }
}

BOOST_AUTO_TEST_CASE(on_a_moving_program_each_baseline_tracks_its_linearization) {
  // A coning program (ω_Z° and ε_Z° ≠ 0, changing direction and size, up to 0.08 rad/s) from a
  // λ°(0) ≠ 1; the body φ0 = 0.5° off it with Δω_X(0) = (0.002, −0.001, 0.0015). The J-scaled laws
  // make Δω̇_X = −u exactly on any program, so SmallAnglePrediction holds as at rest. Basilisk's
  // mrpPD adds −Δω_X × J ω_X: its prediction is the coupled linearization (CoupledLinearization);
  // the uncoupled one (of_baseline with J) misses by the coupling. What the linearizations leave out
  // is second order (θ × Δω_X in the kinematics), so |θ − θ_lin| / θ0 halves with the start: the
  // same run from 0.25° and half the rate error checks that it is the linearization being tracked.
  const ConingProgram program(Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0, 1, 1).normalized())),
                              ConingAngle{0.05, 0.1, 0.3}, ConingAngle{0.02, 0.05, 0.5});
  const ProgramSample p0 = program.at(0);
  for (const std::string& kind : baseline_ids()) {
    // max |θ − θ_lin| / θ0 from φ0 = 0.5° · scale, against the coupled and the uncoupled prediction.
    auto deviation = [&](double scale, double& uncoupled) {
      const double theta0 = 0.5 * scale / kDeg;
      const Eigen::Quaterniond nu0(Eigen::AngleAxisd(theta0, kAxis));
      const Eigen::Vector3d rate_error = scale * Eigen::Vector3d(0.002, -0.001, 0.0015);
      const BodyState start{p0.lambda * nu0, rate_error + rotate_by_conjugate(nu0, p0.omega_z)};
      const auto samples = fly(kind, start, 30, 0, {}, {}, program);
      BOOST_TEST(samples.back().t == 30.0);
      BOOST_TEST(rotation_vector(samples.back().mu).norm() < 3.5e-5 * theta0);  // measured 3.8e-6 to 4.8e-6
      const SmallAnglePrediction lin = SmallAnglePrediction::of_baseline(spec_of(kind), kJ, p0, start);
      double worst = 0;
      uncoupled = 0;
      if (kind == "basilisk_mrp_pd") {
        const CoupledLinearization coupled(BaselineLaw(spec_of(kind), kJ), program, lin.theta(0), rate_error, 30, 1e-3);
        for (const LoopSample& s : samples) {
          worst = std::max(worst, (rotation_vector(s.mu) - coupled.theta(s.t)).norm());
          uncoupled = std::max(uncoupled, (rotation_vector(s.mu) - lin.theta(s.t)).norm());
        }
      } else {
        for (const LoopSample& s : samples) worst = std::max(worst, (rotation_vector(s.mu) - lin.theta(s.t)).norm());
        uncoupled = worst;
      }
      return worst / theta0;
    };
    double uncoupled = 0, uncoupled_half = 0;
    const double full = deviation(1, uncoupled), half = deviation(0.5, uncoupled_half);
    BOOST_TEST_MESSAGE(kind << ": max |theta - theta_lin| / theta0 " << full << " from 0.5 deg, " << half
                                       << " from 0.25 deg"
                                       << (kind == "basilisk_mrp_pd"
                                               ? "; without the gyroscopic coupling " + std::to_string(uncoupled / (0.5 / kDeg))
                                               : std::string()));
    BOOST_TEST(full < 3e-3);
    BOOST_TEST(full / half > 1.8);
    BOOST_TEST(full / half < 2.2);
    if (kind == "basilisk_mrp_pd") BOOST_TEST(uncoupled / (0.5 / kDeg) > 10 * full);
  }
}

BOOST_AUTO_TEST_CASE(at_170_deg_the_linearization_is_too_fast) {
  // sin(φ/2) < φ/2: the position feedback is weaker than linearized, so the body settles later.
  const BodyState start{about_axis(170), Eigen::Vector3d::Zero()};
  const auto samples = rows("quaternion_pd", start, 60, 1e-3);
  const SmallAnglePrediction lin = SmallAnglePrediction::at_start(0.8, 0.5, start.lambda, 1, Eigen::Vector3d::Zero());
  const double predicted = settling_time([&](double t) { return lin.phi_deg(t); }, 1.0, 60, 0.01);
  double actual = 0;
  for (const LoopSample& s : samples)
    if (phi_deg(s) > 1.0) actual = s.t;
  BOOST_TEST_MESSAGE("settling to 1 deg: predicted " << predicted << " s, flown " << actual << " s");
  BOOST_TEST(actual > predicted);
}

BOOST_AUTO_TEST_CASE(the_sampled_loop_converges_to_the_continuous_one_at_first_order) {
  // The held torque lags the continuous law by dt/2 on average, so the sampled angle differs from
  // the continuous one by O(dt): halving dt halves the largest difference along a 120° slew.
  const BodyState start{about_axis(120), Eigen::Vector3d(0.05, -0.02, 0.03)};
  for (const std::string& kind : baseline_ids()) {
    const auto cont = rows(kind, start, 20, 1e-3);  // on the sampled loops' grids
    auto deviation = [&](double dt) {
      const auto samp = fly(kind, start, 20, dt);
      double worst = 0;
      std::size_t j = 0;
      for (const LoopSample& s : cont) {
        while (j + 1 < samp.size() && samp[j + 1].t <= s.t + 1e-12) ++j;
        if (std::abs(samp[j].t - s.t) < 1e-9) worst = std::max(worst, std::abs(phi_deg(s) - phi_deg(samp[j])));
      }
      return worst;
    };
    const double coarse = deviation(2e-3), fine = deviation(1e-3);
    BOOST_TEST_MESSAGE(kind << ": continuous vs 500 Hz / 1 kHz max |dphi| " << coarse << " / " << fine << " deg");
    BOOST_TEST(fine < 0.02);
    BOOST_TEST(coarse / fine > 1.8);
    BOOST_TEST(coarse / fine < 2.2);
  }
}

BOOST_AUTO_TEST_CASE(from_nu0_just_below_zero_only_the_hysteretic_law_unwinds) {
  // λ(0) with ν0 = −0.05 at rest: 174.3° the short way, 185.7° the long way. The memoryless laws
  // take sign(ν0) and turn the short way (φ never above φ0); the hysteretic law keeps h = +1
  // (h ν0 = −0.05 > −δ = −0.2) and turns the long way, through 180°. Which way is read from the
  // integrated (continuous) quaternion: it ends at ν* = −1 the short way, +1 the long way.
  const double nu0 = -0.05;
  const Eigen::Quaterniond start(nu0, std::sqrt(1 - nu0 * nu0) * kAxis[0], std::sqrt(1 - nu0 * nu0) * kAxis[1],
                                 std::sqrt(1 - nu0 * nu0) * kAxis[2]);
  const double phi0 = 2 * std::acos(std::abs(nu0)) * kDeg;
  for (const std::string& kind : baseline_ids()) {
    // φ on 1-ms rows of the solution: its peak at 180° is not at an integrator step.
    const auto samples = rows(kind, BodyState{start, Eigen::Vector3d::Zero()}, 80, 1e-3);
    double peak = 0;
    for (const LoopSample& s : samples) peak = std::max(peak, phi_deg(s));
    const double end_nu0 = samples.back().mu[0];
    BOOST_TEST_MESSAGE(kind << ": phi0 " << phi0 << " deg, peak phi " << peak << ", final nu0 " << end_nu0);
    BOOST_TEST(phi_deg(samples.back()) < 0.01);
    if (kind == "hysteretic_quaternion_pd") {
      BOOST_TEST(end_nu0 > 0.999);
      BOOST_TEST(peak > 179.99);
    } else {
      BOOST_TEST(end_nu0 < -0.999);
      BOOST_TEST(peak <= phi0 + 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(attitude_noise_at_179_5_deg_chatters_only_the_memoryless_switch) {
  // The loop at 100 Hz, the attitude measured with 0.02 rad per axis (AttitudeSensor): ν0 starts at
  // 0.0044 and its measurement scatters by about 0.01. Gyro noise alone (1e-3 rad/s) leaves ν0's
  // measurement exact and switches nothing.
  const BodyState start{about_axis(179.5), Eigen::Vector3d::Zero()};
  auto switches = [](const std::vector<LoopSample>& samples) {
    int n = 0;
    for (std::size_t k = 1; k < samples.size() && samples[k].t <= 1.0; ++k) n += samples[k].sign != samples[k - 1].sign;
    return n;
  };
  auto noisy = [] {
    auto sensor = std::make_shared<AttitudeSensor>(0.02, 7);
    return AttitudeMeasurement([sensor](double t, const Eigen::Quaterniond& l) { return (*sensor)(t, l); });
  };
  const int memoryless = switches(fly("quaternion_pd", start, 2, 0.01, noisy()));
  const int hysteretic = switches(fly("hysteretic_quaternion_pd", start, 2, 0.01, noisy()));
  GyroErrors errors;
  errors.noise_rad_s = 1e-3;
  auto gyro = std::make_shared<GyroSensor>(errors, 3);
  const int gyro_only = switches(fly("quaternion_pd", start, 2, 0.01, {},
                                     [gyro](double t, const Eigen::Vector3d& w) { return (*gyro)(t, w); }));
  BOOST_TEST_MESSAGE("sign switches in the first second: memoryless " << memoryless << ", hysteretic " << hysteretic
                                                                      << ", memoryless with gyro noise only " << gyro_only);
  BOOST_TEST(memoryless > 1);
  BOOST_TEST(hysteretic <= 1);
  BOOST_TEST(gyro_only == 0);
}

BOOST_AUTO_TEST_CASE(the_reference_form_angle_is_the_attitude_angle_of_every_error_variable) {
  // error_angle_deg(variable, μ) at the start of each law's exact transient against φ(0) itself.
  const Eigen::Quaterniond l0 = about_axis(130);
  const Eigen::Vector3d w0(0.01, 0.02, -0.03);
  const ProgramSample p0 = kRest.at(0);
  for (const char* id : {"(2.1)+(2.5)", "(2.2)+(2.6)", "(2.3)+(2.5)", "(2.4)+(2.6)", "(2.11)", "(2.13)", "(5.1)-(5.6)", "(5.7)-(5.12)"}) {
    const Law law = Law::find(id);
    const LawGains gains = law.gain_structure() == GainStructure::scalar
                               ? LawGains(ScalarGains(1.0, 0.25))
                               : LawGains::matrix(Eigen::Vector3d::Constant(1), Eigen::Vector3d::Zero(),
                                                  Eigen::Vector3d::Constant(0.25), Eigen::Vector3d::Zero());
    const LawTransient exact(law, gains, transient_start(law, gains, l0, w0, p0, law.initial_states()));
    BOOST_TEST(std::abs(error_angle_deg(law.error_variable(), exact.mu(0)) - 130) < 1e-9, id);
  }
}

BOOST_AUTO_TEST_CASE(settling_time_finds_the_last_crossing) {
  // φ = 10 e^{−t} crosses 1° once, at ln 10; an oscillating φ crosses last at its last peak's descent.
  BOOST_TEST(std::abs(settling_time([](double t) { return 10 * std::exp(-t); }, 1.0, 20, 0.01) - std::log(10.0)) < 1e-8);
  const double t = settling_time([](double s) { return 10 * std::exp(-0.2 * s) * std::abs(std::cos(s)); }, 1.0, 30, 0.01);
  BOOST_TEST(10 * std::exp(-0.2 * t) * std::abs(std::cos(t)) == 1.0, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(t > 10);
  require_throw_naming<std::invalid_argument>([] { settling_time([](double) { return 0.0; }, 1, 0, 0.1); }, {"horizon"});
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_refused_naming_them) {
  const BodyState start{about_axis(30), Eigen::Vector3d::Zero()};
  require_throw_naming<std::invalid_argument>([&] { fly("quaternion_pd", start, 1, -0.01); }, {"dt"});
  require_throw_naming<std::invalid_argument>([&] { fly("quaternion_pd", start, 0, 0); }, {"t_end"});
  require_throw_naming<std::invalid_argument>(
      [&] { fly("quaternion_pd", BodyState{Eigen::Quaterniond(1, 1, 0, 0), Eigen::Vector3d::Zero()}, 1, 0); },
      {"lambda"});
  require_throw_naming<std::invalid_argument>(
      [&] {
        fly_baseline(BaselineSetup{BaselineSpec{"hysteretic_quaternion_pd", 1, 0.5, 1.5}, kJ}, kRest, kNone,
                     start, 1, 0, {}, {}, [](const LoopSample&) {});
      },
      {"hysteresis", "1.5"});
  require_throw_naming<std::invalid_argument>(
      [&] {
        fly_baseline(BaselineSetup{BaselineSpec{"mrp_pd_j_scaled", 1, -2}, kJ}, kRest, kNone, start, 1, 0.01, {}, {},
                     [](const LoopSample&) {});
      },
      {"omega_n"});
  BOOST_CHECK_THROW(SmallAnglePrediction(1, 0.5, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero()), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_sign_switch_is_an_event_of_the_solution) {
  // From 160° with 2 rad/s along the error axis, away from the program: ν0 (on the integrated
  // sign) falls through 0 and through −δ = −0.2, so each law switches its sign once. The switch is
  // where the branch's margin crosses 0 on the solution — ν0 = 0 for the memoryless laws, ν0 = −δ
  // for the hysteretic one — not at the next integrator step. Measured: |ν0 − level| ≤ 7e-17 at the
  // switch.
  const BodyState start{about_axis(160), 2.0 * kAxis};
  for (const std::string& kind : baseline_ids()) {
    const double level = kind == "hysteretic_quaternion_pd" ? -0.2 : 0.0;
    std::vector<double> at_switch;
    int last = 0;
    double last_nu0 = 0;
    fly_baseline_intervals(BaselineSetup{spec_of(kind), kJ}, kRest, kNone, start, 60, 0, {}, {},
                           [&](const LoopInterval& piece) {
                             if (last != 0 && piece.start().sign != last) at_switch.push_back(last_nu0);
                             last = piece.end().sign, last_nu0 = piece.end().mu[0];
                           });
    BOOST_TEST_CONTEXT(kind) {
      BOOST_TEST_REQUIRE(at_switch.size() == 1u);
      BOOST_TEST_MESSAGE(kind << ": nu0 at the switch " << at_switch[0] << ", level " << level);
      BOOST_TEST(std::abs(at_switch[0] - level) <= 1e-15);
    }
  }
}
