// MuJoCo cross-check: the free joint's conventions, MuJoCo's own integration and inertia errors,
// and the generated laws closing the loop on MuJoCo's rigid-body dynamics against the exact
// transient (3.1)-(3.8) and against Simbody; the negative controls it must catch on its own.
#define BOOST_TEST_MODULE verify_mujoco
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "test_verify_support.hpp"
#include "verify/crosscheck.hpp"
#include "verify/engine_agreement.hpp"
#include "verify/every_engine.hpp"
#include "verify/mujoco_closed_loop.hpp"
#include "verify/mujoco_model.hpp"

namespace {

using etalon::test::euler_rhs;
using etalon::test::kLambda;
using etalon::test::kOmega;
using etalon::test::test_inertia;

// A torque law closed on MuJoCo: a constant body-axes torque, or none.
etalon::ClosedLoopConfig constant_torque(const Eigen::Vector3d& U, double duration) {
  etalon::ClosedLoopConfig cfg;
  cfg.control = [U](double, const Eigen::Quaterniond&, const Eigen::Vector3d&, const etalon::ProgramSample&,
                    const Eigen::Vector3d&) { return U; };
  cfg.inertia = test_inertia();
  cfg.program = std::make_shared<etalon::RestProgram>(Eigen::Quaterniond::Identity());
  cfg.lambda0 = kLambda;
  cfg.omega_x0 = kOmega;
  cfg.duration = duration;
  cfg.output_interval = duration;
  return cfg;
}

// A callback installed before etalon's: MuJoCo runs outside the loop must still reach it.
std::atomic<long> foreign_control_calls{0};
void foreign_control(const mjModel*, mjData*) { ++foreign_control_calls; }

}  // namespace

BOOST_AUTO_TEST_SUITE(model)

// First in the file: nothing has installed etalon's callbacks yet.
BOOST_AUTO_TEST_CASE(a_callback_installed_before_is_kept_for_runs_outside_the_loop) {
  BOOST_TEST_REQUIRE(mjcb_control == nullptr);
  mjcb_control = foreign_control;
  // MuJoCo's compiler runs the model's forward dynamics itself (its own calls, not a loop's).
  long before = foreign_control_calls.load();
  etalon::compile_mujoco_body(test_inertia(), 1.0, 1e-3);
  const long compile_calls = foreign_control_calls.load() - before;
  before = foreign_control_calls.load();
  etalon::run_mujoco_closed_loop(constant_torque(Eigen::Vector3d::Zero(), 0.01), {});  // 10 steps, 41 evaluations
  BOOST_TEST(foreign_control_calls.load() - before == compile_calls);  // none of the loop's reached it ...
  const etalon::MujocoModel m = etalon::compile_mujoco_body(test_inertia(), 1.0, 1e-3);
  mjData* d = mj_makeData(m.get());
  before = foreign_control_calls.load();
  mj_step(m.get(), d);  // ... a run of someone else's does (RK4: four stages)
  mj_deleteData(d);
  BOOST_TEST(foreign_control_calls.load() - before == 4);
}

// A callback replaced after etalon installed its own would leave the body uncontrolled: refused.
BOOST_AUTO_TEST_CASE(a_replaced_callback_is_refused_not_flown_without_control) {
  const mjfGeneric installed = mjcb_control;
  mjcb_control = foreign_control;
  BOOST_CHECK_THROW(etalon::run_mujoco_closed_loop(constant_torque(Eigen::Vector3d::Zero(), 0.01), {}),
                    std::runtime_error);
  mjcb_control = installed;
  BOOST_CHECK_NO_THROW(etalon::run_mujoco_closed_loop(constant_torque(Eigen::Vector3d::Zero(), 0.01), {}));
}

BOOST_AUTO_TEST_CASE(mjcf_carries_the_full_tensor_and_mujoco_compiles_it_within_its_eigen_tolerance) {
  const std::string xml = etalon::mujoco_body_mjcf(test_inertia(), 50.0, 1e-3);
  BOOST_TEST(xml.find("fullinertia=\"12 9 7 -1.5 0.80000000000000004 -0.59999999999999998\"") != std::string::npos, xml);
  BOOST_TEST(xml.find("integrator=\"RK4\"") != std::string::npos);
  BOOST_TEST(xml.find("gravity=\"0 0 0\"") != std::string::npos);
  const etalon::MujocoModel m = etalon::compile_mujoco_body(test_inertia(), 50.0, 1e-3);
  BOOST_TEST(m->nq == 7);
  BOOST_TEST(m->nv == 6);
  BOOST_TEST(m->na == 2);
  BOOST_TEST(m->body_mass[1] == 50.0);
  // The principal moments are the eigenvalues (an independent decomposition, Eigen's) ...
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(test_inertia());
  std::vector<double> moments{m->body_inertia[3], m->body_inertia[4], m->body_inertia[5]};
  std::sort(moments.begin(), moments.end());
  for (int i = 0; i < 3; ++i) BOOST_TEST(std::abs(moments[i] - eig.eigenvalues()[i]) < 1e-12);
  // ... while the principal axes MuJoCo's iterative eigen-solver finds leave the tensor it
  // integrates 8.6e-8 kg m² (Frobenius) from J: the floor of its error in the cross-check.
  const double off = (etalon::compiled_inertia(*m) - test_inertia()).norm();
  BOOST_TEST_MESSAGE("|J_MuJoCo - J| = " << off << " kg m^2");
  BOOST_TEST(off < 1e-6);
  BOOST_TEST(etalon::mujoco_version().rfind("MuJoCo 2.", 0) == 0u, etalon::mujoco_version());
}

BOOST_AUTO_TEST_CASE(an_inertia_mujoco_refuses_is_named) {
  Eigen::Matrix3d J = Eigen::Vector3d(1.0, 1.0, 5.0).asDiagonal();  // 1 + 1 < 5
  try {
    etalon::compile_mujoco_body(J, 1.0, 1e-3);
    BOOST_ERROR("expected std::invalid_argument for an inertia against the triangle inequality");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("MuJoCo refuses the body with inertia [1, 0, 0, 0, 1, 0, 0, 0, 5]") != std::string::npos, what);
  }
  BOOST_CHECK_THROW(etalon::mujoco_body_mjcf(test_inertia(), 0.0, 1e-3), std::invalid_argument);
  BOOST_CHECK_THROW(etalon::mujoco_body_mjcf(test_inertia(), 1.0, -1.0), std::invalid_argument);
  J = test_inertia();
  J(0, 1) = NAN;
  BOOST_CHECK_THROW(etalon::mujoco_body_mjcf(J, 1.0, 1e-3), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(frames)

// qpos[3..6] is λ scalar first, qvel[3..5] is ω_X and qfrc_applied[3..5] a body-axes torque: the
// first sample's acceleration is Euler's equations for the tensor MuJoCo compiled; the wrong-axes
// negative control gives those of R(λ)ᵀU instead.
BOOST_AUTO_TEST_CASE(body_axes_torque_gives_eulers_equations_with_full_inertia) {
  const Eigen::Vector3d U(0.3, -0.2, 0.1);
  const etalon::MujocoModel m = etalon::compile_mujoco_body(test_inertia(), 1.0, 1e-3);
  const Eigen::Matrix3d Jm = etalon::compiled_inertia(*m);
  for (etalon::TorqueAxes axes : {etalon::TorqueAxes::body, etalon::TorqueAxes::ground}) {
    etalon::ClosedLoopConfig cfg = constant_torque(U, 0.01);
    cfg.torque_axes = axes;
    bool first = true;
    etalon::run_mujoco_closed_loop(cfg, [&](const etalon::ClosedLoopSample& x, bool) {
      if (!first) return;
      first = false;
      BOOST_TEST((x.lambda.coeffs() - kLambda.coeffs()).norm() < 1e-15);
      BOOST_TEST((x.omega_x - kOmega).norm() < 1e-15);
      BOOST_TEST((x.law.torque - U).norm() == 0.0);
      const Eigen::Vector3d body_axes = euler_rhs(Jm, kOmega, U);
      const Eigen::Vector3d wrong = euler_rhs(Jm, kOmega, kLambda.toRotationMatrix().transpose() * U);
      if (axes == etalon::TorqueAxes::body) {
        BOOST_TEST((x.omega_x_dot - body_axes).norm() < 1e-12);
        // J itself: MuJoCo's compiled tensor is 8.6e-8 away.
        BOOST_TEST((x.omega_x_dot - euler_rhs(test_inertia(), kOmega, U)).norm() < 1e-7);
      } else {
        BOOST_TEST((x.omega_x_dot - wrong).norm() < 1e-12);
        BOOST_TEST((x.omega_x_dot - body_axes).norm() > 1e-2);
      }
    });
  }
}

// Torque-free: the world angular momentum R J ω and the energy ½ωᵀJω (MuJoCo's own J) are kept to
// MuJoCo's integration error, which falls as h² (its quaternion update is of second order, the
// reason for the cross-check's 1e-3 s step), and the body really tumbles.
BOOST_AUTO_TEST_CASE(torque_free_body_keeps_momentum_and_energy_at_second_order) {
  const etalon::MujocoModel m = etalon::compile_mujoco_body(test_inertia(), 1.0, 1e-3);
  const Eigen::Matrix3d Jm = etalon::compiled_inertia(*m);
  const Eigen::Vector3d H0 = kLambda.toRotationMatrix() * Jm * kOmega;
  const double T0 = 0.5 * kOmega.dot(Jm * kOmega);
  std::vector<double> drift;
  for (double h : {4e-3, 2e-3, 1e-3}) {
    etalon::ClosedLoopConfig cfg = constant_torque(Eigen::Vector3d::Zero(), 20.0);
    cfg.timestep = h;
    double max_dH = 0, max_dT = 0;
    Eigen::Vector3d w_end;
    const etalon::ClosedLoopStats stats = etalon::run_mujoco_closed_loop(cfg, [&](const etalon::ClosedLoopSample& x, bool) {
      max_dH = std::max(max_dH, (x.lambda.toRotationMatrix() * Jm * x.omega_x - H0).norm());
      max_dT = std::max(max_dT, std::abs(0.5 * x.omega_x.dot(Jm * x.omega_x) - T0));
      w_end = x.omega_x;
    });
    BOOST_TEST(stats.steps == std::lround(20.0 / h));
    BOOST_TEST(stats.final_time == 20.0);
    BOOST_TEST_MESSAGE("h = " << h << ": max |H - H0| " << max_dH << ", max |T - T0| " << max_dT);
    BOOST_TEST(max_dH < 1e-4 * H0.norm());
    BOOST_TEST(max_dT < 1e-9 * T0);
    BOOST_TEST((w_end - kOmega).norm() > 1e-2);
    drift.push_back(max_dH);
  }
  for (std::size_t i = 1; i < drift.size(); ++i) {
    BOOST_TEST(drift[i - 1] / drift[i] > 3.5);  // second order: 4 per halving
    BOOST_TEST(drift[i - 1] / drift[i] < 4.5);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(closed_loop)

// (L1) inside MuJoCo: its acceleration is the law's ε_X (to its compiled tensor's distance from J)
// and the activations' rates it integrates are the law's (ṡ, ω̇0), bit for bit.
BOOST_AUTO_TEST_CASE(mujoco_realizes_the_laws_acceleration_and_controller_rates) {
  const etalon::CrosscheckScenario sc = etalon::default_scenario();
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    etalon::ClosedLoopConfig cfg;
    cfg.law = law;
    cfg.gains = etalon::cases_of(sc, {law.id()}).front().gains;
    cfg.inertia = sc.inertia;
    cfg.program = std::make_shared<etalon::ConingProgram>(sc.program_lambda0, sc.theta1, sc.theta2);
    cfg.disturbance = sc.disturbance;
    cfg.lambda0 = Eigen::Quaterniond(0.1, 0.7, -0.5, 0.4).normalized();
    cfg.omega_x0 = Eigen::Vector3d(0.2, -0.1, 0.15);
    cfg.duration = 5.0;
    cfg.output_interval = 0.5;
    long samples = 0, outputs = 0;
    double max_eps_err = 0, s_moved = 0;
    etalon::run_mujoco_closed_loop(cfg, [&](const etalon::ClosedLoopSample& x, bool at_output) {
      ++samples;
      outputs += at_output;
      max_eps_err = std::max(max_eps_err, (x.omega_x_dot - x.law.eps_x).norm() / std::max(1.0, x.law.eps_x.norm()));
      BOOST_TEST(x.z_dot[0] == x.law.state_rate[0]);
      BOOST_TEST(x.z_dot[1] == x.law.state_rate[1]);
      s_moved = std::max(s_moved, std::abs(x.s - (law.state_count() == 2 ? 1.0 : 0.0)));
    });
    BOOST_TEST_MESSAGE(law.equations() << ": max |dw/dt - eps_X| / max(1, |eps_X|) = " << max_eps_err);
    BOOST_TEST(samples == 5001);
    BOOST_TEST(outputs == 11);
    BOOST_TEST(max_eps_err < 1e-7);
    if (law.state_count() == 2)
      BOOST_TEST(s_moved > 1e-3);  // s moved inside MuJoCo
    else
      BOOST_TEST(s_moved == 0.0);
  }
}

// Every built-in case on MuJoCo for 100 s (the transient and its largest errors are over by then;
// cli_crosscheck flies the full 300 s with --engine all): within the cross-check tolerance of the
// exact transient, and Simbody's trajectory within it too (μ, λ and ω_X at the rows).
BOOST_AUTO_TEST_CASE(generated_laws_on_mujoco_follow_the_exact_transient_and_simbody) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 100.0;
  double worst = 0, worst_agreement = 0;
  for (const etalon::CrosscheckCase& c : sc.cases) {
    const etalon::CrosscheckResult mj = etalon::run_crosscheck_case(sc, c, etalon::Engine::mujoco);
    const etalon::CrosscheckResult sb = etalon::run_crosscheck_case(sc, c, etalon::Engine::simbody);
    const etalon::EngineAgreement a = etalon::compare_engines(sb, mj);
    BOOST_TEST_CONTEXT(mj.law << " " << mj.regime) {
      BOOST_TEST_MESSAGE(mj.equations << " " << mj.regime << ": MuJoCo " << mj.max_mu_error << " at t = "
                                      << mj.max_mu_error_time << " (" << mj.steps << " steps, " << mj.wall_s
                                      << " s), Simbody " << sb.max_mu_error << ", |mu_sb - mu_mj| "
                                      << a.max_mu_difference << ", |q| " << a.max_lambda_difference << ", |w| "
                                      << a.max_rate_difference);
      BOOST_TEST(mj.engine == "mujoco");
      // 1e-3 s, or shorter for a case whose fastest motion would turn more than 2e-3 rad a step.
      const double h = etalon::mujoco_timestep(sc, c);
      const long per_second = std::lround(std::ceil(1.0 / h * (1 - 1e-12)));
      BOOST_TEST(h == std::min(1e-3, 2e-3 / etalon::fastest_rate(sc, c)));
      char integration[64];
      std::snprintf(integration, sizeof integration, "RK4, h = %.6g s", 1.0 / static_cast<double>(per_second));
      BOOST_TEST(mj.integrator == integration);
      BOOST_TEST(mj.passed());
      BOOST_TEST(mj.max_mu_error <= sc.mu_tolerance);
      BOOST_TEST(mj.steps == 100 * per_second);
      BOOST_TEST(mj.rows.size() == 101u);
      BOOST_TEST(mj.rows.back().t == 100.0);
      BOOST_TEST((mj.rows.front().mu - mj.rows.front().ref).norm() < 1e-12);
      BOOST_TEST(mj.rows.back().mu.norm() < 1e-6 * mj.rows.front().mu.norm());
      BOOST_TEST(a.rows == 101u);
      BOOST_TEST(a.passed());
      worst = std::max(worst, mj.max_mu_error);
      worst_agreement = std::max({worst_agreement, a.max_mu_difference, a.max_lambda_difference, a.max_rate_difference});
    }
  }
  BOOST_TEST_MESSAGE("worst MuJoCo max |mu - mu_exact| " << worst << ", worst Simbody-MuJoCo difference " << worst_agreement);
}

// MuJoCo's own error at the cross-check's step, measured by halving it: the step is not chosen by
// the tolerance it meets but by this figure, a decade under it.
BOOST_AUTO_TEST_CASE(the_step_keeps_mujocos_own_error_a_decade_under_the_tolerance) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 30.0;
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    const etalon::CrosscheckCase c = etalon::cases_of(sc, {law.id()}).front();
    sc.timestep = 1e-3;
    const etalon::CrosscheckResult at = etalon::run_crosscheck_case(sc, c, etalon::Engine::mujoco);
    sc.timestep = 5e-4;
    const etalon::CrosscheckResult half = etalon::run_crosscheck_case(sc, c, etalon::Engine::mujoco);
    const etalon::EngineAgreement d = etalon::compare_engines(at, half);
    BOOST_TEST_MESSAGE(law.equations() << ": |mu(h) - mu(h/2)| " << d.max_mu_difference << ", |mu(h) - mu_exact| "
                                       << at.max_mu_error << ", |mu(h/2) - mu_exact| " << half.max_mu_error);
    BOOST_TEST(d.max_mu_difference < 0.1 * sc.mu_tolerance);
    BOOST_TEST(at.max_mu_error < 0.2 * sc.mu_tolerance);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(negative_controls)

// The law's torque handed over in world axes: the MuJoCo check alone fails every law, by leaving
// the exact transient within seconds (or, driven on, the law's own domain: a refusal the command
// reports as a divergence, exit 1).
BOOST_AUTO_TEST_CASE(a_torque_in_the_wrong_axes_is_caught) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 5.0;
  sc.torque_axes = etalon::TorqueAxes::ground;
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    const etalon::CrosscheckCase c = etalon::cases_of(sc, {law.id()}).front();
    const etalon::CrosscheckResult r = etalon::run_crosscheck_case(sc, c, etalon::Engine::mujoco);
    BOOST_TEST_MESSAGE(law.equations() << " torque in world axes: max error " << r.max_mu_error << " in 5 s");
    BOOST_TEST(r.max_mu_error > 1e-3);
    BOOST_TEST(!r.passed());
    // Driven on, the run leaves the law's domain or the transient ever further.
    etalon::CrosscheckScenario longer = sc;
    longer.duration = 60.0;
    try {
      BOOST_TEST(!etalon::run_crosscheck_case(longer, c, etalon::Engine::mujoco).passed());
    } catch (const std::runtime_error& e) {
      BOOST_TEST_MESSAGE("  60 s: refused during the run: " << e.what());
    } catch (const std::invalid_argument& e) {
      BOOST_TEST_MESSAGE("  60 s: refused during the run: " << e.what());
    }
  }
}

// Gains with their vector (skew) parts' signs flipped: stable, accepted by the law, the same
// spectrum for matrix gains, yet another transient; the MuJoCo check alone fails them. (A scalar
// gain of flipped sign never flies: LawGains and require_stable_gains refuse it.)
BOOST_AUTO_TEST_CASE(a_sign_flipped_gain_is_caught) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 60.0;
  const etalon::LawGains flipped_matrix = etalon::LawGains::matrix({1.0, 1.2, 0.9}, {-0.05, 0.03, -0.04},
                                                                   {0.5, 0.3, 0.4}, {-0.02, -0.03, 0.02});
  Eigen::Vector4d z1, z2;
  z1 << -0.45, 0.30, -0.20, 0.10;
  z2 << -0.70, -0.15, 0.25, 0.35;
  const etalon::QuaternionGainPair g = etalon::gains_from_roots(z1, z2);
  Eigen::Vector4d p = g.p, q = g.q;
  p.tail<3>() *= -1;
  q.tail<3>() *= -1;
  const etalon::LawGains flipped_quaternion = etalon::LawGains::quaternion(p, q);
  int caught = 0;
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    if (law.gain_structure() == etalon::GainStructure::scalar) {
      BOOST_CHECK_THROW(etalon::ScalarGains(1.0, -0.25), std::invalid_argument);
      continue;
    }
    etalon::CrosscheckCase c = etalon::cases_of(sc, {law.id()}).front();  // matrix-a, complex-roots
    c.applied_gains = law.gain_structure() == etalon::GainStructure::matrix ? flipped_matrix : flipped_quaternion;
    const etalon::CrosscheckResult r = etalon::run_crosscheck_case(sc, c, etalon::Engine::mujoco);
    BOOST_TEST_MESSAGE(law.equations() << " vector parts of the gains flipped: max error " << r.max_mu_error);
    BOOST_TEST(r.max_mu_error > 1e-4);
    BOOST_TEST(!r.passed());
    ++caught;
  }
  BOOST_TEST(caught >= 6);
}

// A torque MuJoCo applies but the law is not told: caught, as on Simbody.
BOOST_AUTO_TEST_CASE(an_uncompensated_torque_is_caught) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 60.0;
  sc.unmodelled_disturbance = [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
    return Eigen::Vector3d(1e-3, -1e-3, 5e-4);
  };
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    const etalon::CrosscheckResult r =
        etalon::run_crosscheck_case(sc, etalon::cases_of(sc, {law.id()}).front(), etalon::Engine::mujoco);
    BOOST_TEST(r.max_mu_error > 1e-5);
    BOOST_TEST(!r.passed());
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(failures)

BOOST_AUTO_TEST_CASE(bad_configurations_are_named_before_any_step) {
  etalon::ClosedLoopConfig cfg = constant_torque(Eigen::Vector3d::Zero(), 1.0);
  for (double bad : {0.0, -1e-3, std::nan("")}) {
    cfg.timestep = bad;
    try {
      etalon::run_mujoco_closed_loop(cfg, {});
      BOOST_ERROR("expected std::invalid_argument for timestep " << bad);
    } catch (const std::invalid_argument& e) {
      BOOST_TEST(std::string(e.what()).find("timestep") != std::string::npos, e.what());
    }
  }
  cfg = constant_torque(Eigen::Vector3d::Zero(), 1.0);
  cfg.lambda0.coeffs() *= 1.1;
  BOOST_CHECK_THROW(etalon::run_mujoco_closed_loop(cfg, {}), std::invalid_argument);
  // Work beyond the step budget is refused naming the duration.
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 1e5;
  try {
    etalon::require_mujoco_budget(sc, sc.cases.front());
    BOOST_ERROR("expected std::invalid_argument for 1e8 MuJoCo steps");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("duration 1e+05 s takes 1e+08 MuJoCo steps of 0.001 s") != std::string::npos,
               e.what());
  }
}

// A torque that leaves the finite numbers mid-run: std::runtime_error naming the state and the
// time (no NaN sample reaches the observer), and the next run on the thread is unaffected.
BOOST_AUTO_TEST_CASE(a_state_leaving_the_finite_numbers_is_named_and_the_next_run_is_clean) {
  etalon::ClosedLoopConfig bad = constant_torque(Eigen::Vector3d::Zero(), 2.0);
  bad.control = [](double t, const Eigen::Quaterniond&, const Eigen::Vector3d&, const etalon::ProgramSample&,
                   const Eigen::Vector3d&) {
    return t < 1.0 ? Eigen::Vector3d(0.1, 0, 0) : Eigen::Vector3d(NAN, 0, 0);
  };
  bad.output_interval = 0.5;
  bool finite = true;
  try {
    etalon::run_mujoco_closed_loop(bad, [&](const etalon::ClosedLoopSample& x, bool) {
      finite = finite && x.omega_x.allFinite() && x.lambda.coeffs().allFinite();
    });
    BOOST_ERROR("expected std::runtime_error");
  } catch (const std::invalid_argument& e) {
    BOOST_ERROR("a divergence is not the caller's mistake: " << e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("closed loop on MuJoCo: omega_x left the finite numbers at t = 1 s") != std::string::npos,
               what);
  }
  BOOST_TEST(finite);
  // A law's refusal inside a callback is rethrown as thrown.
  etalon::ClosedLoopConfig refusing = constant_torque(Eigen::Vector3d::Zero(), 1.0);
  refusing.control = [](double t, const Eigen::Quaterniond&, const Eigen::Vector3d&, const etalon::ProgramSample&,
                        const Eigen::Vector3d&) -> Eigen::Vector3d {
    if (t > 0.5) throw std::domain_error("refused at t > 0.5");
    return Eigen::Vector3d::Zero();
  };
  BOOST_CHECK_THROW(etalon::run_mujoco_closed_loop(refusing, {}), std::domain_error);
  // The next run is as if the failed ones never happened.
  const etalon::ClosedLoopConfig good = constant_torque(Eigen::Vector3d(0.1, 0.2, -0.1), 1.0);
  Eigen::Vector3d w_after, w_fresh;
  etalon::run_mujoco_closed_loop(good, [&](const etalon::ClosedLoopSample& x, bool) { w_after = x.omega_x; });
  etalon::run_mujoco_closed_loop(good, [&](const etalon::ClosedLoopSample& x, bool) { w_fresh = x.omega_x; });
  BOOST_TEST((w_after - w_fresh).norm() == 0.0);
}

// The callbacks are process-wide but the loop they serve is the thread's: two threads flying
// different cases at once get what each gets alone.
BOOST_AUTO_TEST_CASE(two_threads_fly_their_own_loops) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 20.0;
  const etalon::CrosscheckCase a = sc.cases.front(), b = sc.cases.back();
  const etalon::CrosscheckResult alone_a = etalon::run_crosscheck_case(sc, a, etalon::Engine::mujoco);
  const etalon::CrosscheckResult alone_b = etalon::run_crosscheck_case(sc, b, etalon::Engine::mujoco);
  etalon::CrosscheckResult together_a, together_b;
  std::thread ta([&] { together_a = etalon::run_crosscheck_case(sc, a, etalon::Engine::mujoco); });
  std::thread tb([&] { together_b = etalon::run_crosscheck_case(sc, b, etalon::Engine::mujoco); });
  ta.join();
  tb.join();
  BOOST_TEST(together_a.max_mu_error == alone_a.max_mu_error);
  BOOST_TEST(together_b.max_mu_error == alone_b.max_mu_error);
  BOOST_TEST((together_a.rows.back().q - alone_a.rows.back().q).norm() == 0.0);
  BOOST_TEST((together_b.rows.back().q - alone_b.rows.back().q).norm() == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(every_engine)

// A built-in case on the runtime loop and both engines: each within the tolerance of the exact
// transient and the engines of each other; the runtime loop's figure is fly()'s own.
BOOST_AUTO_TEST_CASE(a_case_on_every_engine_reports_all_four_figures) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 60.0;
  for (const etalon::Law& law : etalon::Law::catalogue()) {
    const etalon::CrosscheckCase c = etalon::cases_of(sc, {law.id()}).back();
    const etalon::EveryEngineCrosscheck r = etalon::crosscheck_every_engine(sc, c);
    BOOST_TEST_CONTEXT(law.id()) {
      BOOST_TEST(r.passed());
      BOOST_TEST(r.runtime.divergence.empty());
      BOOST_TEST(r.runtime.max_mu_error <= sc.mu_tolerance);
      BOOST_TEST(r.runtime.samples > 10);
      BOOST_TEST(r.simbody.engine == "simbody");
      BOOST_TEST(r.mujoco.engine == "mujoco");
      BOOST_TEST(r.agreement.first == "simbody");
      BOOST_TEST(r.agreement.second == "mujoco");
      BOOST_TEST(r.agreement.rows == 61u);
      // The runtime loop flies the engines' start: λ (up to its sign, each engine takes λ°(0)'s
      // hemisphere), ω_X, and the case's duration and rows.
      const etalon::RunSpec spec = etalon::run_spec_of(sc, c);
      const Eigen::Vector4d q0 = r.mujoco.rows.front().q, l0 = etalon::to_vector4(spec.initial.lambda);
      BOOST_TEST(std::min((q0 - l0).norm(), (q0 + l0).norm()) < 1e-15);
      BOOST_TEST((r.mujoco.rows.front().w - spec.initial.omega_x).norm() == 0.0);
      BOOST_TEST(spec.duration == sc.duration);
      BOOST_TEST(spec.output_interval == sc.output_interval);
    }
  }
}

BOOST_AUTO_TEST_CASE(two_runs_of_different_cases_are_not_compared) {
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 5.0;
  const etalon::CrosscheckResult a = etalon::run_crosscheck_case(sc, sc.cases[0], etalon::Engine::mujoco);
  const etalon::CrosscheckResult b = etalon::run_crosscheck_case(sc, sc.cases[1], etalon::Engine::simbody);
  BOOST_CHECK_THROW(etalon::compare_engines(a, b), std::invalid_argument);
  etalon::CrosscheckResult shorter = a;
  shorter.rows.pop_back();
  BOOST_CHECK_THROW(etalon::compare_engines(a, shorter), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
