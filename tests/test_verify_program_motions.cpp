// Closed-loop tracking of every program motion of sec. 4 on Simbody: the generated law (5.7)-(5.12)
// follows the exact transient (3.1)-(3.7) within 1e-7 over 300 s for each motion, with the
// gravity-gradient torque on (applied by Simbody, compensated by the law) for the orbital frame.
#define BOOST_TEST_MODULE verify_program_motions
#include <boost/test/unit_test.hpp>

#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/euler_rotation_program.hpp"
#include "etalon/runtime/flight/gravity_gradient.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/flight/reference_program.hpp"
#include "etalon/runtime/flight/tracking_program.hpp"
#include "verify/crosscheck.hpp"

#include <memory>

using namespace etalon;

namespace {

const Eigen::Quaterniond kTarget(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()));
const Eigen::Quaterniond kStart(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 0.4, -0.2).normalized()));

Eigen::Matrix3d inertia() {
  Eigen::Matrix3d J;
  J << 12.0, -1.5, 0.8, -1.5, 9.0, -0.6, 0.8, -0.6, 7.0;
  return J;
}

// 170° about (1, 2, −1) with a rate error, the law compensating `torque`.
CrosscheckScenario scenario_for(std::shared_ptr<const ProgramMotion> program, ExternalTorque torque = {}) {
  CrosscheckScenario sc = own_scenario(inertia(), std::move(program), std::move(torque));
  sc.error_axis = Eigen::Vector3d(1.0, 2.0, -1.0).normalized();
  sc.initial_rate_error = Eigen::Vector3d(0.05, -0.04, 0.03);
  const Law law = Law::find("(5.7)-(5.12)");
  sc.cases = {CrosscheckCase(law, "critical", regime_gains(Regime::critical))};
  return sc;
}

void require_follows(const char* name, const CrosscheckScenario& sc) {
  const CrosscheckResult r = run_crosscheck_case(sc, sc.cases.front());
  BOOST_TEST_MESSAGE(name << ": max |mu_sim - mu_exact| = " << r.max_mu_error << " at t = " << r.max_mu_error_time
                          << " s over " << r.simulated_s << " s, final |mu| = " << r.final_mu << ", "
                          << r.steps << " steps, " << r.wall_s << " s wall");
  BOOST_TEST(r.simulated_s == 300.0, name);
  BOOST_TEST(r.max_mu_error <= 1e-7, name);
  BOOST_TEST(r.final_mu < 1e-3, name);  // the law has converged on the program
}

}  // namespace

BOOST_AUTO_TEST_CASE(rest) { require_follows("rest", scenario_for(std::make_shared<RestProgram>(kTarget))); }

BOOST_AUTO_TEST_CASE(tracking_stream_of_a_tumbling_target) {
  const ConingProgram target(kStart, ConingAngle{0.08, 0.3, 0.05}, ConingAngle{0.02, 0.2, 0.11});
  std::vector<StreamSample> samples;
  for (int k = 0; k <= 1200; ++k) {
    const ProgramSample p = target.at(0.25 * k);
    samples.push_back({0.25 * k, p.lambda, p.omega_z, p.eps_z});
  }
  require_follows("tracking", scenario_for(std::make_shared<TrackingProgram>(samples, 1e-9)));
}

BOOST_AUTO_TEST_CASE(orbital_frame_with_gravity_gradient) {
  const KeplerOrbit orbit(7.0e6 * (1 - 0.01), 0.1, 3.986004418e14, 0.4);
  const auto frame = std::make_shared<OrbitalFrameProgram>(orbit, kStart);
  CrosscheckScenario sc = scenario_for(frame);
  const GravityGradientTorque gg(*frame, InertiaTensor(sc.inertia));
  sc.torque_model = gg;
  require_follows("orbital frame, gravity gradient compensated", sc);
  // Negative control: the same torque applied by Simbody but not told to the law misses the
  // transient by far more than the tolerance (checked on 100 s).
  CrosscheckScenario blind = scenario_for(frame);
  blind.unmodelled_disturbance = gg;
  blind.duration = 100;
  const CrosscheckResult r = run_crosscheck_case(blind, blind.cases.front());
  BOOST_TEST_MESSAGE("gravity gradient not told to the law: max |mu_sim - mu_exact| = " << r.max_mu_error);
  BOOST_TEST(r.max_mu_error > 1e-6);
}

BOOST_AUTO_TEST_CASE(plane_euler_rotation_in_both_readings) {
  const Eigen::Vector3d w(0.01, -0.02, 0.015);
  require_follows("Euler rotation, rate in Z",
                  scenario_for(std::make_shared<EulerRotationProgram>(kTarget, w, RateAxes::program_z, 300.0)));
  require_follows("Euler rotation, rate in xi",
                  scenario_for(std::make_shared<EulerRotationProgram>(kTarget, w, RateAxes::inertial_xi, 300.0)));
}

BOOST_AUTO_TEST_CASE(reference_programs_4_4_and_4_5) {
  const ProgramState spinning{kStart, Eigen::Vector3d(0.05, -0.03, 0.04)};
  const ProgramState rest{kTarget, Eigen::Vector3d::Zero()};
  require_follows("(4.4) reference program",
                  scenario_for(std::make_shared<GibbsReferenceProgram>(spinning, rest, 120.0, 0.6, 0.09)));
  require_follows("(4.5) reference program",
                  scenario_for(std::make_shared<QuaternionReferenceProgram>(
                      spinning, rest, 120.0, Eigen::Vector4d(0.8, 0.1, -0.05, 0.02), Eigen::Vector4d(0.16, -0.02, 0.03, 0.01))));
}
