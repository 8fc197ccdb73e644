// Simbody cross-check: frame conventions of the Free mobilizer, and the generated
// laws closing the loop on Simbody's rigid-body dynamics against the exact transient (3.1)-(3.7).
#define BOOST_TEST_MODULE verify_simbody
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "etalon/runtime/design/quaternion_roots.hpp"
#include "etalon/runtime/design/stability.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "test_verify_support.hpp"
#include "verify/crosscheck.hpp"
#include "verify/simbody_closed_loop.hpp"
#include "verify/simbody_frames.hpp"

namespace sf = etalon::simbody_frames;

namespace {

using etalon::test::euler_rhs;
using etalon::test::kLambda;
using etalon::test::kOmega;
using etalon::test::test_inertia;

// One free body with inertia J about its mass centre at the body origin, gravity off, and a
// body-axes torque applied through sf::apply_body_axes_torque.
struct FreeBody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free body;
  Eigen::Vector3d torque_x = Eigen::Vector3d::Zero();

  struct Torque : SimTK::Force::Custom::Implementation {
    const FreeBody& owner;
    explicit Torque(const FreeBody& o) : owner(o) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
      sf::apply_body_axes_torque(owner.body, s, owner.torque_x, bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  };

  explicit FreeBody(const Eigen::Matrix3d& J) {
    const SimTK::Body::Rigid info(
        SimTK::MassProperties(5.0, SimTK::Vec3(0), sf::to_simbody_inertia(J)));
    body = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), info, SimTK::Transform());
    SimTK::Force::Custom(forces, new Torque(*this));
    system.realizeTopology();
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(frames)

BOOST_AUTO_TEST_CASE(attitude_rate_and_kinematics_match_the_project_conventions) {
  FreeBody fb(test_inertia());
  SimTK::State state = fb.system.getDefaultState();
  sf::set_attitude_and_rate(fb.body, state, kLambda, kOmega);
  fb.system.realize(state, SimTK::Stage::Velocity);

  // λ round-trips (sign included) and R(λ) is Simbody's R_GB.
  const Eigen::Quaterniond lambda = sf::attitude(fb.body, state);
  BOOST_TEST((lambda.coeffs() - kLambda.coeffs()).norm() < 1e-15);
  const SimTK::Rotation& R_GB = fb.body.getBodyRotation(state);
  const Eigen::Matrix3d R = kLambda.toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) BOOST_TEST(std::abs(R_GB[i][j] - R(i, j)) < 1e-15);

  // ω_X round-trips; Simbody's u is the ground-axes rate R_GB ω_X.
  BOOST_TEST((sf::body_rate_in_body_axes(fb.body, state) - kOmega).norm() < 1e-15);
  const SimTK::Vec6& u = fb.body.getU(state);
  BOOST_TEST((Eigen::Vector3d(u[0], u[1], u[2]) - R * kOmega).norm() < 1e-15);

  // Simbody's q̇ is (5.1): 2 λ̇ = λ∘ω_X (Hamilton product, scalar first).
  const SimTK::Vec7& qdot = fb.body.getQDot(state);
  const Eigen::Quaterniond expected = kLambda * Eigen::Quaterniond(0, kOmega.x(), kOmega.y(), kOmega.z());
  const Eigen::Vector4d half(0.5 * expected.w(), 0.5 * expected.x(), 0.5 * expected.y(), 0.5 * expected.z());
  BOOST_TEST((Eigen::Vector4d(qdot[0], qdot[1], qdot[2], qdot[3]) - half).norm() < 1e-15);
}

BOOST_AUTO_TEST_CASE(body_axes_torque_gives_eulers_equations_with_full_inertia) {
  const Eigen::Matrix3d J = test_inertia();
  FreeBody fb(J);
  fb.torque_x = Eigen::Vector3d(0.7, -1.1, 0.35);
  SimTK::State state = fb.system.getDefaultState();
  sf::set_attitude_and_rate(fb.body, state, kLambda, kOmega);
  fb.system.realize(state, SimTK::Stage::Acceleration);
  const Eigen::Vector3d wdot = sf::body_acceleration_in_body_axes(fb.body, state);
  const Eigen::Vector3d expected = euler_rhs(J, kOmega, fb.torque_x);
  BOOST_TEST((wdot - expected).norm() < 1e-13 * expected.norm());
  // Sanity: the same torque misread as ground-axes would give a visibly different answer.
  const Eigen::Vector3d wrong = euler_rhs(J, kOmega, kLambda.toRotationMatrix() * fb.torque_x);
  BOOST_TEST((wdot - wrong).norm() > 1e-2);
}

BOOST_AUTO_TEST_CASE(torque_free_body_conserves_ground_angular_momentum_and_energy) {
  const Eigen::Matrix3d J = test_inertia();
  FreeBody fb(J);
  SimTK::State state = fb.system.getDefaultState();
  sf::set_attitude_and_rate(fb.body, state, kLambda, kOmega);
  fb.system.realize(state, SimTK::Stage::Velocity);
  auto momentum = [&](const SimTK::State& s) {
    const Eigen::Matrix3d R = sf::attitude(fb.body, s).toRotationMatrix();
    return Eigen::Vector3d(R * J * sf::body_rate_in_body_axes(fb.body, s));
  };
  auto energy = [&](const SimTK::State& s) {
    const Eigen::Vector3d w = sf::body_rate_in_body_axes(fb.body, s);
    return 0.5 * w.dot(J * w);
  };
  const Eigen::Vector3d H0 = momentum(state);
  const double T0 = energy(state);
  // Cross-check against Simbody's own momentum about the system mass centre.
  const SimTK::SpatialVec Hs = fb.matter.calcSystemCentralMomentum(state);
  BOOST_TEST((sf::to_eigen(Hs[0]) - H0).norm() < 1e-13);

  SimTK::RungeKuttaMersonIntegrator integ(fb.system);
  integ.setAccuracy(1e-11);
  integ.initialize(state);
  double max_dH = 0, max_dT = 0;
  for (int k = 1; k <= 100; ++k) {
    integ.stepTo(0.5 * k);
    max_dH = std::max(max_dH, (momentum(integ.getState()) - H0).norm());
    max_dT = std::max(max_dT, std::abs(energy(integ.getState()) - T0));
  }
  BOOST_TEST_MESSAGE("torque-free 50 s: max |H - H0| = " << max_dH << ", max |T - T0| = " << max_dT);
  BOOST_TEST(max_dH < 1e-8 * H0.norm());
  BOOST_TEST(max_dT < 1e-8 * T0);
  // The motion is not trivial: the body rate in body axes wanders (non-principal spin).
  BOOST_TEST((sf::body_rate_in_body_axes(fb.body, integ.getState()) - kOmega).norm() > 1e-2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(crosscheck)

BOOST_AUTO_TEST_CASE(regime_gains_are_the_stated_ones) {
  using etalon::Regime;
  for (Regime r : {Regime::underdamped, Regime::critical, Regime::overdamped}) {
    const etalon::ScalarGains g = etalon::regime_gains(r);
    BOOST_TEST((g.regime() == r));
    // Every regime decays at least as fast as e^{-0.2 t}: 300 s take μ far below the tolerance.
    const double k = 0.5 * g.p0(), d = k * k - g.q0();
    const double slowest = d > 0 ? k - std::sqrt(d) : k;
    BOOST_TEST(slowest >= 0.2 - 1e-12);
  }
}

namespace {

// A law entry of the catalogue's shape with matrix gains and a vector error variable (form (1.1)
// for ν_v, (1.2) for ν*_v); only its shape is used, never its kernels.
etalon::generated::LawEntry matrix_gain_entry(etalon::ErrorVariable variable) {
  etalon::generated::LawEntry e = etalon::Law::catalogue().front().entry();
  e.error_variable = variable;
  e.reference_form = variable == etalon::ErrorVariable::nu_v ? "(1.1)" : "(1.2)";
  e.gains = etalon::GainStructure::matrix;
  e.gain_count = etalon::generated::MatrixGainInputs::size;
  e.state_count = 0;
  e.error_dimension = 3;
  return e;
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_scenario_is_the_required_one) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  // Every law of the catalogue: three cases (the regimes, or matrix-a/b/c), two for quaternion
  // gains (complex-roots, real-root), each label once.
  std::size_t expected_cases = 0;
  for (const etalon::Law& law : etalon::Law::catalogue())
    expected_cases += law.gain_structure() == etalon::GainStructure::quaternion ? 2 : 3;
  BOOST_TEST(sc.cases.size() == expected_cases);
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    BOOST_TEST_CONTEXT(law.id()) {
      std::vector<std::string> labels;
      for (const etalon::CrosscheckCase& c : sc.cases)
        if (c.law == law) {
          labels.push_back(c.regime);
          BOOST_TEST((c.gains.structure() == law.gain_structure()));
          // 150° for a law singular at 180°, 170° for a regular one.
          BOOST_TEST(c.initial_error_deg == (law.singular_at_180() ? 150.0 : 170.0));
          BOOST_TEST(c.initial_error_deg == etalon::default_initial_error_deg(law));
          if (law.gain_structure() == etalon::GainStructure::matrix)
            BOOST_TEST(etalon::reference_form_max_real_part(law, c.gains) < -0.1);
        }
      std::sort(labels.begin(), labels.end());
      const std::vector<std::string> expected =
          law.gain_structure() == etalon::GainStructure::matrix
              ? std::vector<std::string>{"matrix-a", "matrix-b", "matrix-c"}
          : law.gain_structure() == etalon::GainStructure::quaternion
              ? std::vector<std::string>{"complex-roots", "real-root"}
              : std::vector<std::string>{"critical", "overdamped", "underdamped"};
      BOOST_TEST(labels == expected, boost::test_tools::per_element());
    }
  }
  BOOST_TEST(sc.duration >= 300.0);
  BOOST_TEST(sc.accuracy <= 1e-10);
  BOOST_TEST(sc.mu_tolerance == 1e-7);
  BOOST_TEST(sc.initial_rate_error.norm() > 0);
  BOOST_TEST(std::abs(sc.inertia(0, 1)) + std::abs(sc.inertia(0, 2)) + std::abs(sc.inertia(1, 2)) > 0);
}

BOOST_AUTO_TEST_CASE(matrix_case_gains_are_unequal_skew_and_stable_in_both_forms) {
  // What the comment on matrix_case_gains claims: unequal diagonals, non-zero skew parts, largest
  // real part of the 6×6 system's eigenvalues below −0.1 for (1.1) and for (1.2).
  const etalon::generated::LawEntry inertial = matrix_gain_entry(etalon::ErrorVariable::nu_v);
  const etalon::generated::LawEntry body = matrix_gain_entry(etalon::ErrorVariable::nu_star_v);
  for (int i = 0; i < 3; ++i) {
    const etalon::LawGains g = etalon::matrix_case_gains(i);
    const auto m = etalon::generated::MatrixGainInputs::from(g.packed());
    BOOST_TEST(m.p0[0] != m.p0[1]);
    BOOST_TEST(m.p0[1] != m.p0[2]);
    BOOST_TEST(m.q0[0] != m.q0[1]);
    BOOST_TEST(m.q0[1] != m.q0[2]);
    for (int k = 0; k < 3; ++k) {
      BOOST_TEST(m.p_v[k] != 0.0);
      BOOST_TEST(m.q_v[k] != 0.0);
    }
    for (const etalon::generated::LawEntry* e : {&inertial, &body}) {
      const double re = etalon::reference_form_max_real_part(etalon::Law(*e), g);
      BOOST_TEST_MESSAGE("matrix case " << i << ", form " << e->reference_form << ": max Re = " << re);
      BOOST_TEST(re < -0.1);
    }
  }
  BOOST_CHECK_THROW(etalon::matrix_case_gains(3), std::invalid_argument);
  BOOST_CHECK_THROW(etalon::matrix_case_gains(-1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(quaternion_case_gains_have_vector_parts_the_stated_roots_and_are_stable) {
  // What the comment on quaternion_case_gains claims, from independent computations: the roots of
  // (3.9) by (3.10)-(3.13), the 8x8 eigenvalues of (1.11), the stability tests of sec. 3.2.
  for (int i = 0; i < 2; ++i) {
    BOOST_TEST_CONTEXT(etalon::quaternion_case_label(i)) {
      const etalon::LawGains g = etalon::quaternion_case_gains(i);
      BOOST_TEST_REQUIRE((g.structure() == etalon::GainStructure::quaternion));
      const auto qg = etalon::generated::QuaternionGainInputs::from(g.packed());
      const Eigen::Vector4d p(qg.p[0], qg.p[1], qg.p[2], qg.p[3]);
      const Eigen::Vector4d q(qg.q[0], qg.q[1], qg.q[2], qg.q[3]);
      BOOST_TEST(p.tail<3>().norm() > 0.05);
      BOOST_TEST(q.tail<3>().norm() > 0.05);
      const etalon::StabilityVerdict v = etalon::stability_tests(p, q);
      BOOST_TEST(v.roots);
      BOOST_TEST(v.routh_hurwitz);
      const etalon::QuaternionRoots r = etalon::quaternion_roots(p, q);
      BOOST_TEST(r.residual < 1e-12);
      const double z1v = r.z1.tail<3>().norm(), z2v = r.z2.tail<3>().norm();
      if (i == 0) {   // both roots non-real: two complex-conjugate eigenvalue pairs
        BOOST_TEST(std::min(z1v, z2v) > 0.1);
      } else {        // one real root -0.40
        BOOST_TEST(std::min(z1v, z2v) < 1e-9);
        BOOST_TEST(std::max(z1v, z2v) > 0.1);
        BOOST_TEST(std::abs((z1v < z2v ? r.z1 : r.z2)(0) + 0.40) < 1e-9);
      }
      const Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(etalon::first_order_matrix(p, q));
      BOOST_TEST(es.eigenvalues().real().maxCoeff() < -0.3);
    }
  }
  BOOST_CHECK_THROW(etalon::quaternion_case_gains(2), std::invalid_argument);
  BOOST_CHECK_THROW(etalon::quaternion_case_label(-1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(cases_of_selects_a_laws_cases_by_id_or_equations) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  BOOST_TEST(etalon::cases_of(sc, {}).size() == sc.cases.size());
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    for (const std::string& key : {std::string(law.id()), std::string(law.equations())}) {
      const std::vector<etalon::CrosscheckCase> cases = etalon::cases_of(sc, {key});
      const std::size_t expected = law.gain_structure() == etalon::GainStructure::quaternion ? 2u : 3u;
      BOOST_TEST(cases.size() == expected, key);
      for (const etalon::CrosscheckCase& c : cases) BOOST_TEST((c.law == law));
    }
  }
  // Two laws (the same one twice counts once).
  const etalon::Law first = etalon::Law::catalogue().front(), last = etalon::Law::catalogue().back();
  const auto two = etalon::cases_of(sc, {last.id(), first.equations(), first.id()});
  BOOST_TEST(two.size() == (first == last ? 3u : 6u));
  try {
    etalon::cases_of(sc, {first.id(), "(9.9)"});
    BOOST_ERROR("expected std::invalid_argument for an unknown law");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("unknown law '(9.9)'") != std::string::npos, e.what());
  }
  etalon::CrosscheckScenario without = sc;
  without.cases.clear();
  BOOST_CHECK_THROW(etalon::cases_of(without, {first.id()}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(bad_initial_errors_are_named) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  for (double bad : {-1.0, 360.5, std::nan(""), HUGE_VAL}) {
    etalon::CrosscheckCase c = sc.cases.front();
    c.initial_error_deg = bad;
    try {
      etalon::run_crosscheck_case(sc, c);
      BOOST_ERROR("expected std::invalid_argument for initial_error_deg " << bad);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      BOOST_TEST(what.find("initial_error_deg") != std::string::npos, what);
      BOOST_TEST(what.find(etalon::format_number(bad)) != std::string::npos, what);
    }
  }
}

BOOST_AUTO_TEST_CASE(mismatched_regime_is_rejected) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  const etalon::CrosscheckCase bad{etalon::Law::catalogue().front(), "critical",
                                   etalon::regime_gains(etalon::Regime::overdamped)};
  BOOST_CHECK_THROW(etalon::run_crosscheck_case(sc, bad), std::invalid_argument);
}

namespace {

void check_result(const etalon::CrosscheckScenario& sc, const etalon::CrosscheckResult& r,
                  const etalon::CrosscheckCase& c) {
  const etalon::Law& law = c.law;
  BOOST_TEST_MESSAGE(r.equations << " " << r.regime << " (" << r.integrator
                                 << "): max |mu_sim - mu_exact| = " << r.max_mu_error
                                 << " at t = " << r.max_mu_error_time << ", " << r.steps
                                 << " steps, " << r.wall_s << " s wall");
  BOOST_TEST(r.max_mu_error <= 1e-7);
  BOOST_TEST(r.passed());
  BOOST_TEST(r.simulated_s == sc.duration);
  const auto expected_rows = static_cast<std::size_t>(std::llround(sc.duration / sc.output_interval)) + 1;
  BOOST_TEST_REQUIRE(r.rows.size() == expected_rows);
  const etalon::CrosscheckRow& first = r.rows.front();
  const etalon::CrosscheckRow& last = r.rows.back();
  BOOST_TEST(first.t == 0.0);
  BOOST_TEST(last.t == sc.duration);
  BOOST_TEST((first.mu - first.ref).norm() < 1e-12);
  // The transient decays.
  BOOST_TEST(last.mu.norm() < 1e-6 * first.mu.norm());
  BOOST_TEST(first.u.norm() > 0.1);  // a real torque was applied
  BOOST_TEST(r.initial_error_deg == c.initial_error_deg);
  const double half_angle = 0.5 * c.initial_error_deg * M_PI / 180.0;
  if (law.state_count() == 2) {
    // The start is the case's error φ with s = 1, ω0 = 0: μ0(0) = cos(φ/2) − 1 ...
    BOOST_TEST(first.s == 1.0);
    BOOST_TEST(first.om0 == 0.0);
    BOOST_TEST(std::abs(first.mu[0] - (std::cos(half_angle) - 1.0)) < 1e-12);
    // ... and the controller states really moved inside Simbody.
    double s_min = 1, s_max = 1;
    for (const auto& row : r.rows) s_min = std::min(s_min, row.s), s_max = std::max(s_max, row.s);
    BOOST_TEST(s_max - s_min > 1e-2);
    BOOST_TEST(std::abs(last.s - 1.0) < 1e-6);
  } else if (law.error_dimension() == 3 && law.error_variable() != etalon::ErrorVariable::theta_x &&
             law.error_variable() != etalon::ErrorVariable::theta_xi) {
    // y or z = ν_v: |ν_v(0)| = sin(φ/2).
    BOOST_TEST(std::abs(first.mu.head<3>().norm() - std::sin(half_angle)) < 1e-12);
  }
}

}  // namespace

// The default scenario itself (every law × three regimes, 300 s, accuracy 1e-11): a few
// seconds on one core in Release.
BOOST_AUTO_TEST_CASE(generated_laws_on_simbody_follow_the_exact_transient) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  const std::vector<etalon::CrosscheckResult> results = etalon::run_crosscheck(sc);
  BOOST_TEST_REQUIRE(results.size() == sc.cases.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    BOOST_TEST(results[i].law == sc.cases[i].law.id());
    BOOST_TEST(results[i].regime == sc.cases[i].regime);
    BOOST_TEST_CONTEXT(results[i].law << " " << results[i].regime) {
      check_result(sc, results[i], sc.cases[i]);
    }
  }
}

// Simbody's other error-controlled integrators reach the same bound (shorter runs).
BOOST_AUTO_TEST_CASE(other_simbody_integrators_also_meet_the_bound) {
  for (etalon::SimbodyIntegrator integ :
       {etalon::SimbodyIntegrator::runge_kutta_feldberg, etalon::SimbodyIntegrator::cpodes}) {
    etalon::CrosscheckScenario sc = etalon::default_scenario();
    sc.integrator = integ;
    sc.duration = 100.0;
    // Every law once, its default cases alternating (the second, the third, the second, ...:
    // critical, overdamped for scalar gains; the two quaternion cases in turn).
    std::vector<etalon::CrosscheckCase> picked;
    for (const etalon::Law& law : etalon::Law::catalogue()) {
      const std::vector<etalon::CrosscheckCase> own = etalon::cases_of(sc, {law.id()});
      BOOST_TEST_REQUIRE(own.size() >= 2u);
      picked.push_back(own[(own.size() == 3 ? 1 : 0) + picked.size() % 2]);
    }
    sc.cases = picked;
    for (const etalon::CrosscheckResult& r : etalon::run_crosscheck(sc)) {
      BOOST_TEST_CONTEXT(r.integrator << " " << r.equations << " " << r.regime) {
        BOOST_TEST(r.integrator == etalon::to_string(integ));
        BOOST_TEST(r.max_mu_error <= 1e-7);
        BOOST_TEST(r.simulated_s == sc.duration);
        BOOST_TEST(r.rows.back().t == sc.duration);
      }
    }
  }
}

// Negative control: a torque Simbody applies but the law is not told breaks the exact transient
// by far more than the bound, so the bound is not met by accident.
BOOST_AUTO_TEST_CASE(an_uncompensated_torque_is_detected) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 60.0;
  sc.unmodelled_disturbance = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d(1e-3, -1e-3, 5e-4);
  };
  // Every law once, its first default case (underdamped for scalar gains).
  std::vector<etalon::CrosscheckCase> picked;
  for (const etalon::Law& law : etalon::Law::catalogue()) picked.push_back(etalon::cases_of(sc, {law.id()}).front());
  sc.cases = picked;
  BOOST_TEST_REQUIRE(!sc.cases.empty());
  for (const etalon::CrosscheckResult& r : etalon::run_crosscheck(sc)) {
    BOOST_TEST_MESSAGE(r.equations << " with 1e-3 N m uncompensated: max error " << r.max_mu_error);
    BOOST_TEST(r.max_mu_error > 1e-5);
    BOOST_TEST(!r.passed());
  }
}

// (L1) inside Simbody: with the law's torque, the disturbance and the full J, Simbody's own body
// acceleration equals the law's ε_X, and the z derivatives it integrates are the law's (ṡ, ω̇0).
BOOST_AUTO_TEST_CASE(simbody_realizes_the_laws_acceleration_and_controller_rates) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    etalon::ClosedLoopConfig cfg;
    cfg.law = law;
    cfg.gains = etalon::cases_of(sc, {law.id()}).front().gains;  // the law's own structure
    cfg.inertia = sc.inertia;
    cfg.program = std::make_shared<etalon::ConingProgram>(sc.program_lambda0, sc.theta1, sc.theta2);
    cfg.disturbance = sc.disturbance;
    cfg.lambda0 = Eigen::Quaterniond(0.1, 0.7, -0.5, 0.4).normalized();
    cfg.omega_x0 = Eigen::Vector3d(0.2, -0.1, 0.15);
    cfg.duration = 20.0;
    cfg.output_interval = 0.5;
    long samples = 0;
    double max_eps_err = 0, max_M = 0;
    etalon::run_closed_loop(cfg, [&](const etalon::ClosedLoopSample& x, bool) {
      ++samples;
      BOOST_TEST_REQUIRE(x.omega_x_dot.allFinite());
      max_eps_err = std::max(max_eps_err, (x.omega_x_dot - x.law.eps_x).norm() /
                                              std::max(1.0, x.law.eps_x.norm()));
      BOOST_TEST(x.z_dot[0] == x.law.state_rate[0]);
      BOOST_TEST(x.z_dot[1] == x.law.state_rate[1]);
      max_M = std::max(max_M, x.disturbance.norm());
    });
    BOOST_TEST_MESSAGE(law.equations() << ": " << samples << " samples, max |dw/dt - eps_X| = "
                                            << max_eps_err << ", max |M| = " << max_M);
    BOOST_TEST(samples > 40);
    BOOST_TEST(max_eps_err < 1e-12);
    BOOST_TEST(max_M > 0.1);  // the disturbance is not negligible next to the control
  }
}

BOOST_AUTO_TEST_CASE(csv_has_the_exact_header_and_one_line_per_row) {
  etalon::CrosscheckResult r;
  r.law = "law_5_1_5_6";
  r.regime = "critical";
  r.rows.push_back({0.5, Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d(0.1, 0.2, 0.3), 1.0, 0.0,
                    Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector3d(1, 2, 3)});
  r.rows.push_back(r.rows.front());
  r.rows.back().t = 1.0;
  BOOST_TEST(etalon::csv_file_name(r) == "law_5_1_5_6_critical.csv");
  const std::string path = "test_verify_simbody_out.csv";
  etalon::write_csv(r, path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  BOOST_TEST(header == "t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3");
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    BOOST_TEST(std::count(line.begin(), line.end(), ',') == 20);
  }
  BOOST_TEST(lines == 2);
  std::remove(path.c_str());
  BOOST_CHECK_THROW(etalon::write_csv(r, "/nonexistent-dir/x.csv"), std::runtime_error);
}

BOOST_AUTO_TEST_SUITE_END()
