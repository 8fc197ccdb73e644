#define BOOST_TEST_MODULE runtime_onboard_flight
// The onboard controller as flight software: the two example cases (a 179.99° tumble and the
// antipodal start at rest, the program at rest, gains p0 = 1, q0 = 0.25, 100 s), its order, its
// hemisphere choice, its dt bound, its error types and reset, the inertia and quaternion checks.
// Figures print with --log_level=message.
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"
#include "tests/test_runtime_onboard_support.hpp"

#include <cmath>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;
using namespace etalon::test::onboard;

namespace {

const Eigen::Vector3d kTumbleAxis = Eigen::Vector3d(0.3, 1, -0.5).normalized();

std::vector<Law> regular_laws() {
  return test::laws_with([](const Law& l) { return test::has_regular_error(l); },
                         "with the regular error variable N or N*");
}

// ν* = λ̄°∘λ is the rotation by phi about kErrorAxis (phi in degrees, any value: > 180 gives ν0 < 0).
BodyState start(double phi_deg, const Eigen::Vector3d& omega_x) {
  return {kProgramAttitude * error_rotation(phi_deg), omega_x};
}

double error_deg(const Eigen::Quaterniond& lambda) {
  return test::error_angle(lambda, kProgramAttitude) / kDeg;
}

struct Run {
  double final_error_deg = 0;
  double max_torque = 0;
  double max_s = 0;
  double final_rate = 0;
  double peak_rate = 0;
};

Run onboard_run(const Law& law, const BodyState& s0, double dt, double t_end = 100.0) {
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  const auto samples = simulate_onboard({law, gains_of(law), J}, rest, no_torque(),
      s0, t_end, dt, {1e-12, 1e-12});
  Run r;
  for (const LoopSample& x : samples) {
    r.max_torque = std::max(r.max_torque, x.torque.norm());
    r.max_s = std::max(r.max_s, x.s);
    r.peak_rate = std::max(r.peak_rate, x.omega_x.norm());
  }
  r.final_error_deg = error_deg(samples.back().lambda);
  r.final_rate = samples.back().omega_x.norm();
  return r;
}


}  // namespace

BOOST_AUTO_TEST_CASE(tumble_from_179_99_deg_comes_to_rest_on_the_program_second_order_in_dt) {
  // First row of the table: 179.99° error, 1 rad/s tumble, rest program, full J, (1, 0.25), 100 s.
  // Before: 0.29° at 100 Hz, 2.9° at 10 Hz (held-rate propagation, first order).
  const BodyState s0 = start(179.99, kTumbleAxis);
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const Run r100 = onboard_run(law, s0, 0.01), r50 = onboard_run(law, s0, 0.02),
                r10 = onboard_run(law, s0, 0.1);
      const InertiaTensor J(test::scenario_inertia());
      const auto cont = simulate_closed_loop({law, gains_of(law), J}, RestProgram(kProgramAttitude),
                                             no_torque(), s0, 100.0, 1.0);
      const double cont_deg = error_deg(cont.back().lambda);
      BOOST_TEST_MESSAGE(test::label(law)
                         << " tumble 179.99 deg, 1 rad/s: final_error_deg 100 Hz " << r100.final_error_deg
                         << ", 50 Hz " << r50.final_error_deg << ", 10 Hz " << r10.final_error_deg
                         << "; ratio 50/100 Hz " << r50.final_error_deg / r100.final_error_deg
                         << ", 10/50 Hz " << r10.final_error_deg / r50.final_error_deg
                         << "; max_torque " << r100.max_torque << " (100 Hz); max s " << r100.max_s
                         << "; continuous " << cont_deg);
      // Measured (every law alike): 1.257e-4° at 100 Hz, 5.033e-4° at 50 Hz, 0.01268° at 10 Hz,
      // asserted at 2.4× (README, "Order: second").
      BOOST_TEST(r100.final_error_deg <= 3e-4);
      BOOST_TEST(r50.final_error_deg <= 1.2e-3);
      BOOST_TEST(r10.final_error_deg < 0.03);
      // Second order: halving dt divides the offset by 4 (measured 4.004).
      BOOST_TEST(r50.final_error_deg / r100.final_error_deg >= 3.8);
      BOOST_TEST(r50.final_error_deg / r100.final_error_deg <= 4.2);
      BOOST_TEST(r100.final_rate < 1e-6);
      BOOST_TEST(cont_deg < 1e-6);
    }
  }
}

BOOST_AUTO_TEST_CASE(antipodal_start_at_rest_is_already_there) {
  // Third row: λ = −λ°, at rest, 100 Hz. Before: s grew to 1.5e30 in 3.4 s, then every update
  // threw. The controller takes λ on λ°'s hemisphere, where the error is 0: nothing to do.
  const BodyState s0{Eigen::Quaterniond(-kProgramAttitude.coeffs()), Eigen::Vector3d::Zero()};
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const Run r = onboard_run(law, s0, 0.01);
      BOOST_TEST_MESSAGE(test::label(law) << " antipodal at rest: final_error_deg " << r.final_error_deg
                                          << ", max_torque " << r.max_torque << ", max s " << r.max_s);
      BOOST_TEST(r.final_error_deg <= 1e-12);  // measured 0 (1.3e-14° through `etalon simulate`)
      BOOST_TEST(r.max_s < 1.0 + 1e-12);
      BOOST_TEST(r.max_torque < 1e-12);
      // The continuous loop makes the same choice: no motion, s = 1 throughout.
      const auto cont = simulate_closed_loop({law, gains_of(law), InertiaTensor(test::scenario_inertia())},
                                             RestProgram(kProgramAttitude), no_torque(), s0, 20.0, 1.0);
      for (const LoopSample& x : cont) {
        BOOST_TEST(x.s == 1.0, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(error_deg(x.lambda) < 1e-9);
        BOOST_TEST(x.lambda.dot(kProgramAttitude) > 0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(every_attitude_at_rest_and_tumbling_converges_the_short_way) {
  // ν0 = −1 + 1e-6 (φ = 359.92°) and a sweep of φ over both hemispheres, at rest and tumbling
  // at 1 rad/s, 20 Hz, 60 s: finite, converged, and at rest the body never goes beyond its
  // start's short-way angle min(φ, 360° − φ).
  const double near_antipodal = 2 * std::acos(-1 + 1e-6) / kDeg;
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      for (double phi : {0.0, 45.0, 120.0, 179.99, 180.0, 200.0, 300.0, near_antipodal}) {
        for (double rate : {0.0, 1.0}) {
          const BodyState s0 = start(phi, rate * kTumbleAxis);
          const InertiaTensor J(test::scenario_inertia());
          const auto samples = simulate_onboard({law, gains_of(law), J}, RestProgram(kProgramAttitude),
                                                no_torque(), s0, 60.0, 0.05, {1e-11, 1e-11});
          double worst = 0;
          bool finite = true;
          for (const LoopSample& x : samples) {
            worst = std::max(worst, error_deg(x.lambda));
            finite = finite && x.torque.allFinite() && std::isfinite(x.s) && std::isfinite(x.omega0);
          }
          BOOST_TEST(finite, "phi " << phi << " rate " << rate);
          BOOST_TEST(error_deg(samples.back().lambda) < 0.05, "phi " << phi << " rate " << rate);
          if (rate == 0.0)
            BOOST_TEST(worst <= std::min(phi, 360.0 - phi) + 1e-6, "phi " << phi << ": worst " << worst);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(dt_above_the_bound_is_the_callers_error_and_changes_nothing) {
  // Fourth and fifth rows: dt = 10 s, 1e6 s accepted before (s = 807 or 6.4e74 after one step);
  // ω_X = 1e6 rad/s at dt = 0.01 threw "s must be finite and > 0, got -6249998.87".
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const BodyState s0 = start(law.singular_at_180() ? 150.0 : 179.99, kTumbleAxis);
      OnboardController c(law, gains_of(law), J, s0.lambda);
      BOOST_TEST(c.reference_rate() > 0);
      // The bound: 0.5 / (ρ + |ω_X| + |ω_Z°|); ρ = 0.5 for (1, 0.25) and its equivalents.
      BOOST_TEST(c.reference_rate() == 0.5, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(c.dt_bound(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()) == 1.0,
                 boost::test_tools::tolerance(1e-9));
      for (int k = 0; k < 3; ++k) c.update(0.01, s0.omega_x, rest.at(0.01 * k), Eigen::Vector3d::Zero());
      const Snapshot before(c);
      for (double dt : {10.0, 1e6})
        require_throw_naming([&] { c.update(dt, s0.omega_x, rest.at(0.03), Eigen::Vector3d::Zero()); },
                             {"dt = " + format_number(dt), "bound", "rho = 0.5", "|omega_x| = "});
      BOOST_TEST((Snapshot(c) == before));
      try {
        c.update(0.01, Eigen::Vector3d(1e6, 0, 0), rest.at(0.03), Eigen::Vector3d::Zero());
        BOOST_ERROR("dt = 0.01 at 1e6 rad/s was accepted");
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        BOOST_TEST(what.find("dt = 0.01") != std::string::npos, what);
        BOOST_TEST(what.find("|omega_x| = 1e+06") != std::string::npos, what);
        BOOST_TEST(what.find("s must be") == std::string::npos, what);
      }
      BOOST_TEST((Snapshot(c) == before));
      // Within the bound the step is taken.
      const double dt_ok = 0.99 * c.dt_bound(s0.omega_x, Eigen::Vector3d::Zero());
      BOOST_CHECK_NO_THROW(c.update(dt_ok, s0.omega_x, rest.at(0.03 + dt_ok), Eigen::Vector3d::Zero()));
    }
  }
}

BOOST_AUTO_TEST_CASE(within_the_bound_the_sampled_loop_is_stable) {
  // The bound is a stability bound: the sampled loop at 0.9 of it, taken at the peak rate of the
  // transient (measured at 100 Hz), converges from 170° at rest (dt ≈ 0.47 s) and from the
  // 1 rad/s tumble (dt ≈ 0.29 s). At rest the final offset is O(dt²) of a motion that stops.
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      for (double rate : {0.0, 1.0}) {
        const BodyState s0 = start(170.0, rate * kTumbleAxis);
        const Run fine = onboard_run(law, s0, 0.01, 100.0);
        const double dt = 0.9 * 0.5 / (0.5 + 1.05 * fine.peak_rate);
        const Run coarse = onboard_run(law, s0, dt, 200.0);
        BOOST_TEST_MESSAGE(test::label(law) << " rate " << rate << ": peak rate " << fine.peak_rate
                                            << ", dt " << dt << " (0.9 of the bound): final error "
                                            << coarse.final_error_deg << " deg, final rate " << coarse.final_rate);
        // Measured 0.0485° at rest, 0.108° tumbling (every law alike); asserted at 2.5×.
        BOOST_TEST(coarse.final_error_deg < (rate == 0.0 ? 0.12 : 0.27));
        BOOST_TEST(coarse.final_rate < 1e-6);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(non_physical_and_ill_conditioned_inertia_is_refused) {
  // Sixth and seventh rows.
  require_throw_naming([] { InertiaTensor(Eigen::Vector3d(1, 1, 1e-310).asDiagonal().toDenseMatrix()); },
                       {"principal moments", "1e-310", "1e-100"});
  require_throw_naming([] { InertiaTensor(Eigen::Vector3d(1e300, 1e300, 1e300).asDiagonal().toDenseMatrix()); },
                       {"principal moments", "1e+300", "1e+100"});
  require_throw_naming([] { InertiaTensor(Eigen::Vector3d(1, 1, 1e-9).asDiagonal().toDenseMatrix()); },
                       {"ill-conditioned", "I3 / I1 = ", "exceeds 1e+08", "1e-09"});
  require_throw_naming([] { InertiaTensor(Eigen::Vector3d(1, 10, 100).asDiagonal().toDenseMatrix()); },
                       {"no real body", "I1 + I2 >= I3", "1 + 10 < 100"});
  // The same moments rotated: the check is on the principal moments, not the diagonal.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  require_throw_naming([&] { InertiaTensor(R * Eigen::Vector3d(1, 10, 100).asDiagonal() * R.transpose()); },
                       {"no real body", "I1 + I2 >= I3"});
  // Real bodies at the edges are accepted: a flat plate (I1 + I2 = I3), a thin rod (κ = 1e6).
  BOOST_CHECK_NO_THROW(InertiaTensor(R * Eigen::Vector3d(1, 2, 3).asDiagonal() * R.transpose()));
  const InertiaTensor rod(Eigen::Vector3d(1e-6, 1, 1).asDiagonal().toDenseMatrix());
  BOOST_TEST((rod.matrix() * rod.inverse() - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  // What is accepted gives finite accelerations at any finite rate it is asked about.
  const InertiaTensor J(test::scenario_inertia());
  BOOST_TEST(angular_acceleration(J, Eigen::Vector3d(1e6, -1e6, 1e6), Eigen::Vector3d(1e3, 0, 0),
                                  Eigen::Vector3d::Zero()).allFinite());
  BOOST_TEST(J.principal_moments()[0] + J.principal_moments()[1] >= J.principal_moments()[2]);
}

BOOST_AUTO_TEST_CASE(one_quaternion_tolerance_at_construction_reset_and_every_update) {
  // Eighth row: ‖λ0‖ − 1 = 1e-9 was accepted, then 5 of 5 updates threw.
  const double tol = unit_quaternion_tolerance;
  BOOST_TEST(tol == 1e-9);
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  const BodyState s0 = start(120.0, kTumbleAxis);
  const Eigen::Quaterniond within(s0.lambda.coeffs() * (1 + 0.9 * tol));
  const Eigen::Quaterniond beyond(s0.lambda.coeffs() * (1 + 2 * tol));
  for (const Law& law : test::every_law()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      OnboardController c(law, gains_of(law), J, within);
      BOOST_TEST(std::abs(c.lambda().norm() - 1) < 1e-15);  // normalized on entry
      for (int k = 0; k < 5; ++k)
        BOOST_CHECK_NO_THROW(c.update(0.01, s0.omega_x, rest.at(0.01 * k), Eigen::Vector3d::Zero()));
      require_throw_naming([&] { OnboardController(law, gains_of(law), J, beyond); },
                           {"lambda0", "unit within 1e-09"});
      // The program's λ° on entry to update: the same constant.
      ProgramSample p = rest.at(0.05);
      p.lambda.coeffs() *= 1 + 0.9 * tol;
      BOOST_CHECK_NO_THROW(c.update(0.01, s0.omega_x, p, Eigen::Vector3d::Zero()));
      p.lambda.coeffs() *= (1 + 2 * tol) / (1 + 0.9 * tol);
      const Snapshot before(c);
      require_throw_naming([&] { c.update(0.01, s0.omega_x, p, Eigen::Vector3d::Zero()); },
                           {"program lambda", "unit within 1e-09"});
      BOOST_TEST((Snapshot(c) == before));
      // ... and reset.
      require_throw_naming([&] { c.reset(beyond, s0.omega_x); }, {"reset attitude", "unit within 1e-09"});
      BOOST_TEST((Snapshot(c) == before));
      BOOST_CHECK_NO_THROW(c.reset(within, s0.omega_x));
      BOOST_TEST(std::abs(c.lambda().norm() - 1) < 1e-15);
    }
  }
}

BOOST_AUTO_TEST_CASE(reset_restarts_the_controller_from_an_attitude_and_rate) {
  // After a run has gone on, reset(attitude, rate) at t_r: the next update, dt later, advances from
  // there; the hemisphere is chosen again; the states restart at s = 1, ω0 = 0. A controller reset
  // to the body's true state converges like a fresh one (and unlike the one left with a wrong λ).
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      OnboardController c(law, gains_of(law), J, start(30.0, Eigen::Vector3d::Zero()).lambda);
      for (int k = 0; k < 50; ++k) c.update(0.01, Eigen::Vector3d(0.2, 0, 0), rest.at(0.01 * k), Eigen::Vector3d::Zero());
      BOOST_TEST(!c.hemisphere_pending());
      const Eigen::Quaterniond fix(-start(200.0, Eigen::Vector3d::Zero()).lambda.coeffs());  // other sign
      const Eigen::Vector3d rate(0.1, -0.05, 0.02);
      c.reset(fix, rate);
      BOOST_TEST(c.hemisphere_pending());
      BOOST_TEST((c.states() == law.initial_states()));
      BOOST_TEST((c.previous_rate().array() == rate.array()).all());
      BOOST_TEST((c.lambda().coeffs() - fix.coeffs()).norm() < 1e-15);
      // One interval later: advanced by the coning increment of (rate, ω), on λ°'s hemisphere.
      const Eigen::Vector3d omega(0.12, -0.04, 0.0);
      c.update(0.01, omega, rest.at(0.5), Eigen::Vector3d::Zero());
      const Eigen::Quaterniond expected = in_hemisphere_of(fix * coning_increment(rate, omega, 0.01, 0.01),
                                                           kProgramAttitude);
      BOOST_TEST((c.lambda().coeffs() - expected.coeffs()).norm() < 1e-14);
      BOOST_TEST(c.lambda().dot(kProgramAttitude) >= 0);
      BOOST_TEST(!c.hemisphere_pending());
    }
  }
}

BOOST_AUTO_TEST_CASE(internal_divergence_is_a_distinct_error_naming_the_state_then_reset_recovers) {
  // An underdamped law (p0 = 1, q0 = 1) on an eigenaxis tumble aimed at N* = 0: from φ = 180°
  // with rate Ω = 2/b(t1) along the error axis, b(t) = e^{−t/2} sin(βt)/β, t1 the first zero of
  // a(t) = e^{−t/2}(cos βt + sin(βt)/(2β)), β = √3/2, the reference transient N = 1 + a μ(0) + b μ̇(0)
  // passes through 0 at t1 (s → ∞ in the continuous law too). The sampled controller meets a state
  // outside its range: ControllerDivergence naming s or omega0 (not std::invalid_argument), the step
  // changes nothing, and reset to the body's true state then converges.
  const ScalarGains under(1.0, 1.0);
  const double beta = std::sqrt(3.0) / 2;
  const double t1 = (M_PI - std::atan(2 * beta)) / beta;
  const double b1 = std::exp(-t1 / 2) * std::sin(beta * t1) / beta;
  const double omega = 2 / b1;
  const Eigen::Matrix3d Jm = Eigen::Vector3d(3, 4, 5).asDiagonal();
  const InertiaTensor J(Jm);
  const RestProgram rest(kProgramAttitude);
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // a principal axis: the tumble stays on it
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      const LawGains gains = test::gains_for(law, under);
      const double dt = 0.001;
      OnboardController c(law, gains, J, kProgramAttitude * make_quaternion(0.0, axis));
      // The body integrated as in simulate_onboard, step by step, so the test can reset it.
      Eigen::Quaterniond lambda = c.lambda();
      Eigen::Vector3d w = omega * axis;
      bool diverged = false;
      double t = 0;
      for (int k = 0; k < 10000 && !diverged; ++k, t += dt) {
        try {
          const Eigen::Vector3d U = c.update(dt, w, rest.at(t), Eigen::Vector3d::Zero());
          // Body: about a principal axis the rate stays on it; exact for constant ε over dt.
          const Eigen::Vector3d eps = angular_acceleration(J, w, U, Eigen::Vector3d::Zero());
          lambda = lambda * rotation_increment(w + 0.5 * dt * eps, dt);
          w += dt * eps;
        } catch (const std::invalid_argument& e) {
          BOOST_ERROR("internal divergence reported as a caller error: " << e.what());
          break;
        } catch (const ControllerDivergence& e) {
          diverged = true;
          const std::string what = e.what();
          BOOST_TEST_MESSAGE(test::label(law) << " at t = " << t << ": " << what);
          BOOST_TEST((e.state() == "s" || e.state() == "omega0" || e.state() == "states"), what);
          BOOST_TEST(what.find(e.state()) != std::string::npos);
          BOOST_TEST(what.find("reset") != std::string::npos);
          BOOST_TEST(std::abs(t - t1) < 0.5, "t = " << t << ", t1 = " << t1);
          const Snapshot before(c);
          BOOST_CHECK_THROW(c.update(dt, w, rest.at(t), Eigen::Vector3d::Zero()), ControllerDivergence);
          BOOST_TEST((Snapshot(c) == before));
        }
      }
      BOOST_TEST(diverged);
      // Recovery: reset to the body's state at the rejected sample (an attitude fix and the gyro);
      // no torque over the interval that follows (about a principal axis: ε = 0), then fly on.
      c.reset(lambda, w);
      BOOST_TEST_MESSAGE(test::label(law) << " reset at |omega_x| = " << w.norm() << " rad/s");
      lambda = lambda * rotation_increment(w, dt);
      double final_err = 0;
      for (int k = 0; k < 30000; ++k, t += dt) {
        const Eigen::Vector3d U = c.update(dt, w, rest.at(t), Eigen::Vector3d::Zero());
        const Eigen::Vector3d eps = angular_acceleration(J, w, U, Eigen::Vector3d::Zero());
        lambda = lambda * rotation_increment(w + 0.5 * dt * eps, dt);
        w += dt * eps;
        final_err = error_deg(lambda);
      }
      BOOST_TEST_MESSAGE(test::label(law) << " after reset: final error " << final_err << " deg, rate " << w.norm());
      BOOST_TEST(final_err < 0.01);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_bound_holds_for_both_samples_of_the_interval) {
  // After a sample at 10 rad/s, an interval ending at rest still turns at up to 10 rad/s: its dt is
  // bounded by the larger rate (0.5 / 10.5 s), not by the rest the last sample shows (1 s).
  const InertiaTensor J(test::scenario_inertia());
  const RestProgram rest(kProgramAttitude);
  for (const Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(test::label(law)) {
      OnboardController c(law, gains_of(law), J, start(30.0, Eigen::Vector3d::Zero()).lambda);
      c.update(0.01, 10 * kTumbleAxis, rest.at(0.0), Eigen::Vector3d::Zero());
      const Snapshot before(c);
      require_throw_naming([&] { c.update(0.5, Eigen::Vector3d::Zero(), rest.at(0.5), Eigen::Vector3d::Zero()); },
                           {"dt = 0.5", "|omega_x| = 10"});
      BOOST_TEST((Snapshot(c) == before));
      BOOST_CHECK_NO_THROW(c.update(0.04, Eigen::Vector3d::Zero(), rest.at(0.04), Eigen::Vector3d::Zero()));
    }
  }
}
