#define BOOST_TEST_MODULE runtime_program_motions
// The program motions of sec. 4 against (4.1) integrated independently (Boost.Odeint), their
// boundary conditions, and closed forms checked against second implementations.
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/euler_rotation_program.hpp"
#include "etalon/runtime/flight/gravity_gradient.hpp"
#include "etalon/runtime/flight/kepler_orbit.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_program.hpp"
#include "etalon/runtime/flight/tracking_program.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "tests/test_runtime_support.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 7>;  // λ°, ω_Z°
constexpr double kPi = 3.14159265358979323846;
constexpr double kMuEarth = 3.986004418e14;

// Sign-blind distance of two attitudes.
double attitude_gap(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((to_vector4(a) - to_vector4(b)).norm(), (to_vector4(a) + to_vector4(b)).norm());
}

struct Deviation {
  double lambda = 0, omega = 0;
};

// Integrates (4.1), 2 λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z°(t), from the program's own state at t_a to t_b and
// compares with program.at(t) every `step` seconds. Dormand-Prince 5(4), not Fehlberg 7(8): ε_Z°
// depends on t only, and Fehlberg's error estimate (k1 + k11 − k12 − k13) vanishes identically for
// such a term, so it would step blindly over a kink of ε_Z° (at t0 and t0 + T of (4.4), (4.5)).
Deviation integrate_4_1(const ProgramMotion& program, double t_a, double t_b, double step) {
  const ProgramSample p0 = program.at(t_a);
  const Eigen::Vector4d l0 = to_vector4(p0.lambda);
  State x{l0[0], l0[1], l0[2], l0[3], p0.omega_z[0], p0.omega_z[1], p0.omega_z[2]};
  auto rhs = [&](const State& s, State& d, double t) {
    const Eigen::Quaterniond l(s[0], s[1], s[2], s[3]);
    const Eigen::Vector4d ld = 0.5 * to_vector4(l * pure(Eigen::Vector3d(s[4], s[5], s[6])));
    const Eigen::Vector3d e = program.at(t).eps_z;
    for (int i = 0; i < 4; ++i) d[i] = ld[i];
    for (int i = 0; i < 3; ++i) d[4 + i] = e[i];
  };
  Deviation dev;
  std::vector<double> times;
  for (double t = t_a; t < t_b - 1e-12; t += step) times.push_back(t);
  times.push_back(t_b);
  odeint::integrate_times(
      odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(1e-14, 1e-14), rhs, x,
      times.begin(), times.end(), std::min(step, 0.01),
      [&](const State& s, double t) {
        const ProgramSample p = program.at(t);
        dev.lambda = std::max(dev.lambda, attitude_gap(Eigen::Quaterniond(s[0], s[1], s[2], s[3]), p.lambda));
        dev.omega = std::max(dev.omega, (Eigen::Vector3d(s[4], s[5], s[6]) - p.omega_z).norm());
      },
      odeint::max_step_checker(10000000));
  return dev;
}

void require_4_1(const char* name, const ProgramMotion& program, double t_a, double t_b, double step) {
  const Deviation d = integrate_4_1(program, t_a, t_b, step);
  BOOST_TEST_MESSAGE(name << ": (4.1) integrated over [" << t_a << ", " << t_b << "] s: max |dlambda| = "
                          << d.lambda << ", max |domega| = " << d.omega);
  BOOST_TEST(d.lambda < 1e-10, name);
  BOOST_TEST(d.omega < 1e-10, name);
}

const Eigen::Quaterniond kTarget(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()));
const Eigen::Quaterniond kStart(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 0.4, -0.2).normalized()));

KeplerOrbit sample_orbit(double e = 0.1) { return KeplerOrbit(7.0e6 * (1 - e * e), e, kMuEarth, 0.4); }

// A target tumbling like a free axisymmetric body: spin about Z3 and a nutation about Z1.
ConingProgram tumbling_target() {
  return ConingProgram(kStart, ConingAngle{0.08, 0.3, 0.05}, ConingAngle{0.02, 0.2, 0.11});
}

std::vector<StreamSample> stream_of(const ProgramMotion& program, double t_end, double dt) {
  std::vector<StreamSample> out;
  for (int k = 0; k * dt <= t_end + 1e-9; ++k) {
    const ProgramSample p = program.at(k * dt);
    out.push_back({k * dt, p.lambda, p.omega_z, p.eps_z});
  }
  return out;
}

}  // namespace

// ---- rest and the coning program -------------------------------------------------------------

BOOST_AUTO_TEST_CASE(rest_and_coning_satisfy_4_1_over_300_s) {
  require_4_1("rest", RestProgram(kTarget), 0.0, 300.0, 10.0);
  require_4_1("coning (tumbling target)", tumbling_target(), 0.0, 300.0, 5.0);
}

// ---- plane Euler rotation (4.2)-(4.3) -----------------------------------------------------------

BOOST_AUTO_TEST_CASE(euler_rotation_reaches_the_final_state_in_both_readings) {
  const Eigen::Vector3d w_z(0.01, -0.02, 0.015);
  const Eigen::Vector3d w_xi = (kTarget * pure(w_z) * kTarget.conjugate()).vec();
  const EulerRotationProgram in_z(kTarget, w_z, RateAxes::program_z, 80.0, 5.0);
  const EulerRotationProgram in_xi(kTarget, w_xi, RateAxes::inertial_xi, 80.0, 5.0);
  for (const EulerRotationProgram* p : {&in_z, &in_xi}) {
    BOOST_TEST(attitude_gap(p->at(85.0).lambda, kTarget) < 1e-14);   // λ°(t0 + T) = λ*°
    BOOST_TEST((p->at(40.0).omega_z - w_z).norm() < 1e-15);          // ω_Z° = ω*_Z°
    BOOST_TEST(p->at(40.0).eps_z.norm() == 0.0);
  }
  // The two forms of (4.2) describe one motion when e_ξ = λ°∘e_Z∘λ̄°.
  double worst = 0;
  for (double t = 0; t <= 100; t += 3.7) worst = std::max(worst, attitude_gap(in_z.at(t).lambda, in_xi.at(t).lambda));
  BOOST_TEST(worst < 1e-14);
  // The initial attitude is (4.3): λ*° turned back by φ* = |ω°| T.
  const Eigen::Quaterniond back(Eigen::AngleAxisd(-w_z.norm() * 80.0, w_z.normalized()));
  BOOST_TEST(attitude_gap(in_z.initial_attitude(), kTarget * back) < 1e-14);
  require_4_1("Euler rotation (Z)", in_z, 5.0, 85.0, 1.0);
  require_4_1("Euler rotation (xi)", in_xi, 5.0, 85.0, 1.0);
  // The readings differ when the same numbers are taken in the other axes.
  const EulerRotationProgram misread(kTarget, w_z, RateAxes::inertial_xi, 80.0, 5.0);
  BOOST_TEST(attitude_gap(misread.at(5.0).lambda, in_z.at(5.0).lambda) > 1e-3);
}

BOOST_AUTO_TEST_CASE(euler_rotation_refuses_bad_inputs) {
  require_throw_naming([] { EulerRotationProgram(Eigen::Quaterniond(2, 0, 0, 0), Eigen::Vector3d::Zero(), RateAxes::program_z, 1); },
                       {"Euler rotation final attitude"});
  require_throw_naming([] { EulerRotationProgram(kTarget, Eigen::Vector3d(NAN, 0, 0), RateAxes::program_z, 1); },
                       {"Euler rotation final rate", "nan"});
  require_throw_naming([] { EulerRotationProgram(kTarget, Eigen::Vector3d::Zero(), RateAxes::program_z, 0); },
                       {"Euler rotation duration T", "0"});
}

// ---- orbital frame on an elliptic orbit --------------------------------------------------------

BOOST_AUTO_TEST_CASE(kepler_true_anomaly_solves_its_ode) {
  // ϑ̇ = c r⁻² integrated by Odeint against the closed form through Kepler's equation, over two
  // revolutions of an e = 0.1 orbit (period ≈ 5830 s).
  const KeplerOrbit orbit = sample_orbit();
  std::array<double, 1> th{orbit.true_anomaly0()};
  double worst = 0;
  std::vector<double> times;
  for (double t = 0; t <= 12000; t += 50) times.push_back(t);
  odeint::integrate_times(
      odeint::make_controlled<odeint::runge_kutta_fehlberg78<std::array<double, 1>>>(1e-15, 1e-15),
      [&](const std::array<double, 1>& x, std::array<double, 1>& d, double) { d[0] = orbit.anomaly_rate_at(x[0]); },
      th, times.begin(), times.end(), 1.0,
      [&](const std::array<double, 1>& x, double t) { worst = std::max(worst, std::abs(x[0] - orbit.true_anomaly(t))); });
  BOOST_TEST_MESSAGE("Kepler: max |theta_ode - theta_kepler| = " << worst << " rad over 12000 s");
  BOOST_TEST(worst < 1e-10);
  BOOST_TEST(orbit.true_anomaly(12000) > 4 * kPi);  // continuous over revolutions
  BOOST_TEST(std::abs(orbit.true_anomaly(0) - 0.4) < 1e-15);
}

BOOST_AUTO_TEST_CASE(orbital_frame_satisfies_4_1_and_points_z3_along_the_radius) {
  const KeplerOrbit orbit = sample_orbit();
  const OrbitalFrameProgram program(orbit, kStart);
  require_4_1("orbital frame e = 0.1", program, 0.0, 6000.0, 50.0);
  // ε_Z° as printed is dω_Z°/dt (central differences of c r⁻²).
  double worst = 0;
  for (double t = 0; t < 6000; t += 97) {
    const double h = 1e-2;
    const Eigen::Vector3d d = (program.at(t + h).omega_z - program.at(t - h).omega_z) / (2 * h);
    worst = std::max(worst, (d - program.at(t).eps_z).norm() / program.at(t).eps_z.norm() * (std::abs(std::sin(orbit.true_anomaly(t))) > 0.1));
  }
  BOOST_TEST(worst < 1e-6);
  // Z3 in ξ turns in the orbit plane by Δϑ: the angle between the radius at 0 and at t is ϑ(t) − ϑ(0).
  const double dtheta = orbit.true_anomaly(1000) - orbit.true_anomaly(0);
  BOOST_TEST(std::abs(std::acos(program.radial_direction(0).dot(program.radial_direction(1000))) - dtheta) < 1e-9);
}

BOOST_AUTO_TEST_CASE(gravity_gradient_matches_a_rotation_matrix_form) {
  const KeplerOrbit orbit = sample_orbit();
  const OrbitalFrameProgram frame(orbit, kStart);
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  const GravityGradientTorque gg(frame, InertiaTensor(J));
  const Eigen::Quaterniond body(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.3).normalized()));
  const double t = 1234.5;
  // Second implementation: r from the orbit geometry, e_X = Rᵀ(λ) R(λ°) i3.
  const double theta = orbit.true_anomaly(t);
  const double r = orbit.parameter() / (1 + orbit.eccentricity() * std::cos(theta));
  const Eigen::Quaterniond l0 = kStart * Eigen::Quaterniond(Eigen::AngleAxisd(theta - 0.4, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d e = body.toRotationMatrix().transpose() * l0.toRotationMatrix() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d expected = 3 * kMuEarth / std::pow(r, 3) * e.cross(J * e);
  const Eigen::Vector3d M = gg(t, body, Eigen::Vector3d::Zero());
  BOOST_TEST((M - expected).norm() < 1e-12 * expected.norm());
  BOOST_TEST(expected.norm() > 1e-6);
  // No torque with a principal axis along the vertical.
  const Eigen::Matrix3d D = Eigen::Vector3d(10, 8, 6).asDiagonal();
  const GravityGradientTorque principal(frame, InertiaTensor(D));
  BOOST_TEST(principal(t, frame.at(t).lambda, Eigen::Vector3d::Zero()).norm() < 1e-18);
}

BOOST_AUTO_TEST_CASE(orbit_refuses_bad_elements) {
  require_throw_naming([] { KeplerOrbit(7e6, 1.0, kMuEarth, 0); }, {"eccentricity", "[0, 1)", "1"});
  require_throw_naming([] { KeplerOrbit(-7e6, 0.1, kMuEarth, 0); }, {"orbit parameter p", "-7e+06"});
  require_throw_naming([] { KeplerOrbit(7e6, 0.1, 0, 0); }, {"gravitational parameter mu"});
}

// ---- tracking stream ----------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(tracking_stream_interpolates_consistently) {
  const ConingProgram target = tumbling_target();
  const TrackingProgram stream(stream_of(target, 300.0, 0.25), 1e-9);
  BOOST_TEST_MESSAGE("tracking: worst gap between the integral and the next sample " << stream.worst_gap() << " rad");
  BOOST_TEST(stream.worst_gap() <= 1e-9);
  // (4.1) within every segment (the program restarts at each sample).
  Deviation worst;
  for (double t = 0; t < 300.0 - 1e-9; t += 0.25) {
    const Deviation d = integrate_4_1(stream, t, t + 0.25, 0.05);
    worst.lambda = std::max(worst.lambda, d.lambda);
    worst.omega = std::max(worst.omega, d.omega);
  }
  BOOST_TEST_MESSAGE("tracking: (4.1) per segment over 300 s: max |dlambda| = " << worst.lambda << ", |domega| = " << worst.omega);
  BOOST_TEST(worst.lambda < 1e-10);
  BOOST_TEST(worst.omega < 1e-10);
  // Against the motion the stream was sampled from.
  double gap = 0, rate = 0;
  for (double t = 0; t <= 300.0; t += 0.173) {
    gap = std::max(gap, attitude_gap(stream.at(t).lambda, target.at(t).lambda));
    rate = std::max(rate, (stream.at(t).omega_z - target.at(t).omega_z).norm());
  }
  BOOST_TEST_MESSAGE("tracking vs the sampled motion: |dlambda| " << gap << ", |domega| " << rate);
  BOOST_TEST(gap < 1e-8);
  BOOST_TEST(rate < 1e-8);
}

BOOST_AUTO_TEST_CASE(tracking_stream_refuses_contradicting_samples) {
  std::vector<StreamSample> s = stream_of(tumbling_target(), 10.0, 0.25);
  std::vector<StreamSample> wrong_rate = s;
  wrong_rate[17].omega_z *= 1.01;
  require_throw_naming([&] { TrackingProgram(wrong_rate, 1e-9); }, {"sample 17", "above the tolerance 1e-09 rad"});
  std::vector<StreamSample> skipped = s;
  skipped.erase(skipped.begin() + 5);  // a lost sample is fine: the motion is smooth …
  std::vector<StreamSample> flipped = s;
  flipped[9].lambda.coeffs() *= -1;    // … and so is −λ°, the same attitude
  BOOST_CHECK_NO_THROW(TrackingProgram(flipped, 1e-9));
  std::vector<StreamSample> late = s;
  late[3].t = late[2].t;
  require_throw_naming([&] { TrackingProgram(late, 1e-9); }, {"sample 3", "increase strictly"});
  std::vector<StreamSample> bad = s;
  bad[4].lambda = Eigen::Quaterniond(1, 0.5, 0, 0);
  require_throw_naming([&] { TrackingProgram(bad, 1e-9); }, {"sample 4", "unit quaternion"});
  const TrackingProgram ok(s);
  require_throw_naming([&] { ok.at(10.5); }, {"t = 10.5", "outside the stream's span [0, 10]"});
  // Past the end by rounding only (a k·dt grid): the last segment, continued, which differs from
  // the last sample by at most the stream's tolerance (the jump at a sample).
  BOOST_TEST(attitude_gap(ok.at(10.0 + 1e-12).lambda, ok.at(10.0).lambda) < 1e-9);
  BOOST_TEST(attitude_gap(ok.at(10.0).lambda, s.back().lambda) < 1e-15);
}

BOOST_AUTO_TEST_CASE(tracking_stream_csv_round_trip_and_errors) {
  const std::string path = "test_runtime_program_motions_stream.csv";
  const std::vector<StreamSample> s = stream_of(tumbling_target(), 2.0, 0.5);
  {
    std::ofstream out(path);
    out << "# sampled from a coning program\nt,q0,q1,q2,q3,w1,w2,w3,e1,e2,e3\n";
    out.precision(17);
    for (const StreamSample& x : s)
      out << x.t << ',' << x.lambda.w() << ',' << x.lambda.x() << ',' << x.lambda.y() << ',' << x.lambda.z() << ','
          << x.omega_z[0] << ',' << x.omega_z[1] << ',' << x.omega_z[2] << ',' << x.eps_z[0] << ','
          << x.eps_z[1] << ',' << x.eps_z[2] << '\n';
  }
  const std::vector<StreamSample> back = read_stream_csv(path);
  BOOST_TEST(back.size() == s.size());
  BOOST_TEST((back[3].omega_z - s[3].omega_z).norm() == 0.0);
  { std::ofstream out(path); out << "t,q0,q1,q2,q3,w1,w2,w3\n"; }
  require_throw_naming([&] { read_stream_csv(path); }, {"line 1", "header must be"});
  { std::ofstream out(path); out << "t,q0,q1,q2,q3,w1,w2,w3,e1,e2,e3\n0,1,0,0,0,0,0,x,0,0,0\n"; }
  require_throw_naming([&] { read_stream_csv(path); }, {"line 2", "column w3", "'x'"});
  { std::ofstream out(path); out << "t,q0,q1,q2,q3,w1,w2,w3,e1,e2,e3\n0,1,0,0,0,0,0,0,0,0\n"; }
  require_throw_naming([&] { read_stream_csv(path); }, {"line 2", "expected 11 fields, got 10"});
  std::remove(path.c_str());
  require_throw_naming([&] { read_stream_csv(path); }, {"cannot be read"});
}

// ---- reference programs (4.4), (4.5) ------------------------------------------------------------

namespace {
const ProgramState kSpinning{kStart, Eigen::Vector3d(0.05, -0.03, 0.04)};
const ProgramState kRestAtTarget{Eigen::Quaterniond(Eigen::AngleAxisd(1.4, Eigen::Vector3d(0.3, -1, 0.5).normalized())),
                                 Eigen::Vector3d::Zero()};

void require_ends(const char* name, const ProgramMotion& p, const ProgramState& a, const ProgramState& b, double t0, double T) {
  const ProgramSample s = p.at(t0), e = p.at(t0 + T);
  const double worst = std::max({attitude_gap(s.lambda, a.lambda), (s.omega_z - a.omega_z).norm(),
                                 attitude_gap(e.lambda, b.lambda), (e.omega_z - b.omega_z).norm()});
  BOOST_TEST_MESSAGE(name << ": worst boundary error " << worst);
  BOOST_TEST(worst < 1e-9, name);
}
}  // namespace

BOOST_AUTO_TEST_CASE(gibbs_reference_program_meets_both_ends_and_4_1) {
  const GibbsReferenceProgram p(kSpinning, kRestAtTarget, 120.0, 0.6, 0.09, 2.0);
  require_ends("(4.4)", p, kSpinning, kRestAtTarget, 2.0, 120.0);
  require_4_1("(4.4) reference program", p, 2.0, 122.0, 2.0);
  require_4_1("(4.4) reference program, then rest", p, 0.0, 300.0, 5.0);
  // The printed ε_Z° does not depend on p°, q° on the same trajectory; u° does.
  const GibbsReferenceProgram other(kSpinning, kRestAtTarget, 120.0, 2.0, -0.5, 2.0);
  BOOST_TEST((p.at(50).eps_z - other.at(50).eps_z).norm() < 1e-13);
  BOOST_TEST((p.control(50) - other.control(50)).norm() > 1e-3);
  // u° satisfies (4.4) along Θ = λ°_v/λ°_0 of the program (central differences).
  const double h = 1e-3, t = 61.3;
  auto theta = [&](double s) { const Eigen::Quaterniond l = p.at(s).lambda; return Eigen::Vector3d(l.vec() / l.w()); };
  const Eigen::Vector3d th = theta(t), thd = (theta(t + h) - theta(t - h)) / (2 * h),
                        thdd = (theta(t + h) - 2 * th + theta(t - h)) / (h * h);
  BOOST_TEST((thdd + 0.6 * thd + 0.09 * th - p.control(t)).norm() < 1e-6);
}

BOOST_AUTO_TEST_CASE(quaternion_reference_program_meets_both_ends_and_4_1) {
  const Eigen::Vector4d pq(0.8, 0.1, -0.05, 0.02), qq(0.16, -0.02, 0.03, 0.01);
  const QuaternionReferenceProgram p(kSpinning, kRestAtTarget, 100.0, pq, qq);
  require_ends("(4.5)", p, kSpinning, kRestAtTarget, 0.0, 100.0);
  require_4_1("(4.5) reference program, then rest", p, 0.0, 300.0, 5.0);
  const QuaternionReferenceProgram other(kSpinning, kRestAtTarget, 100.0, Eigen::Vector4d(2, 0, 0, 0), Eigen::Vector4d(1, 0, 0, 0));
  BOOST_TEST((p.at(40).eps_z - other.at(40).eps_z).norm() < 1e-13);
  BOOST_TEST((p.control(40) - other.control(40)).norm() > 1e-3);
}

BOOST_AUTO_TEST_CASE(reference_programs_refuse_bad_inputs) {
  const ProgramState half_turn{Eigen::Quaterniond(0, 1, 0, 0), Eigen::Vector3d::Zero()};
  require_throw_naming([&] { GibbsReferenceProgram(kSpinning, half_turn, 10, 1, 1); },
                       {"(4.4)", "final attitude", "|lambda0| = 0"});
  require_throw_naming([&] { GibbsReferenceProgram(kSpinning, kRestAtTarget, -1, 1, 1); },
                       {"duration T", "-1"});
  // From and to λ° = 1 at ω = (w, 0, 0), T = 1: N0 = 1 − w²T²/128 and N_v = 0 at t = T/2, so the
  // path passes through N = 0 for w T = 128^{1/2}.
  const ProgramState spin{Eigen::Quaterniond::Identity(), Eigen::Vector3d(std::sqrt(128.0), 0, 0)};
  require_throw_naming([&] { QuaternionReferenceProgram(spin, spin, 1, Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(1, 0, 0, 0)); },
                       {"(4.5)", "passes within |N| =", "choose a longer T"});
  const ProgramState nan_rate{kStart, Eigen::Vector3d(NAN, 0, 0)};
  require_throw_naming([&] { QuaternionReferenceProgram(nan_rate, kRestAtTarget, 10, Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(1, 0, 0, 0)); },
                       {"reference program initial rate", "nan"});
}

// ---- the runtime plant with the gravity-gradient torque -----------------------------------------

BOOST_AUTO_TEST_CASE(runtime_loop_compensates_the_gravity_gradient) {
  // The orbital frame on an e = 0.1 orbit; the plant and the law's M_X evaluate the same model.
  const OrbitalFrameProgram frame(sample_orbit(), kStart);
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  const InertiaTensor inertia(J);
  const GravityGradientTorque gg(frame, inertia);
  const Law law = Law::find("(5.7)-(5.12)");
  const LoopSetup setup{law, ScalarGains(1.0, 0.25), inertia};
  const ProgramSample p0 = frame.at(0);
  const BodyState start{(p0.lambda * Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, -1).normalized()))).normalized(),
                        p0.omega_z + Eigen::Vector3d(0.02, -0.01, 0.015)};
  const LawTransient exact(law, setup.gains,
                           transient_start(law, setup.gains, start.lambda, start.omega_x, p0, law.initial_states()));
  auto worst = [&](const std::vector<LoopSample>& run) {
    double w = 0;
    for (const LoopSample& x : run) w = std::max(w, (x.mu - exact.mu(x.t)).norm());
    return w;
  };
  const double told = worst(simulate_closed_loop(setup, frame, gg, start, 300.0, 1.0));
  BOOST_TEST_MESSAGE("runtime loop, gravity gradient told to the law: max |mu - mu_exact| = " << told);
  BOOST_TEST(told < 1e-9);
  // The torque compensated is not negligible next to the loop's accuracy (the negative control,
  // the torque applied but not told to the law, is on Simbody: test_verify_program_motions).
  BOOST_TEST(gg(0, start.lambda, start.omega_x).norm() > 1e-6);
}
