#define BOOST_TEST_MODULE runtime_onboard_mid
// The held-interval torque of the OnboardController (update with program_mid, onboard_controller.hpp):
// the default update() is untouched by it, the mid-interval form converges on a rest program, it
// makes the sampled loop's offset second order on a moving (coning) program where the torque formed
// at the sample is first order, and a bad program_mid is refused naming it and changes nothing.
// Figures print with --log_level=message.
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_onboard_support.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;
using namespace etalon::test::onboard;

namespace {

Law law_5_7() { return Law::find("(5.7)-(5.12)"); }

// λ(0) = λ°(0)∘exp(axis φ/2), ω_X(0) = the program's rate in body axes (no rate error).
BodyState start(const ProgramMotion& program, double phi_deg) {
  const Eigen::Quaterniond error = error_rotation(phi_deg);
  const ProgramSample p0 = program.at(0.0);
  return {p0.lambda * error, rotate_by_conjugate(error, p0.omega_z)};
}

// The final error angle to the program, degrees.
double final_error_deg(const Law& law, const ProgramMotion& program, const BodyState& s0, double dt,
                       SampledTorque form, double t_end = 100.0) {
  LoopSetup setup{law, gains_of(law), InertiaTensor(test::scenario_inertia())};
  setup.torque_form = form;
  const auto samples = simulate_onboard(setup, program, no_torque(), s0, t_end, dt, {1e-12, 1e-12});
  return test::error_angle(samples.back().lambda, program.at(samples.back().t).lambda) / kDeg;
}


}  // namespace

BOOST_AUTO_TEST_CASE(default_update_is_unchanged_and_the_mid_form_changes_only_the_torque) {
  // Two controllers fed the same samples, one by update(), one by the held-interval overload: λ, s,
  // ω0 and the previous sample agree bit for bit after every step (only the returned torque
  // differs), and update() gives the torque formed at the sample, as before.
  const Law law = law_5_7();
  const ConingProgram program = test::scenario_program();
  const BodyState s0 = start(program, 45);
  const InertiaTensor J(test::scenario_inertia());
  OnboardController a(law, gains_of(law), J, s0.lambda), b(law, gains_of(law), J, s0.lambda);
  const double dt = 0.02;
  double torque_gap = 0;
  for (int k = 0; k < 50; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d w = s0.omega_x + 0.01 * Eigen::Vector3d(std::sin(t), std::cos(2 * t), t);
    const Eigen::Vector3d ua = a.update(dt, w, program.at(t), Eigen::Vector3d::Zero());
    const Eigen::Vector3d ub = b.update(dt, w, program.at(t), program.at(t + 0.5 * dt), Eigen::Vector3d::Zero());
    BOOST_TEST((Snapshot(a) == Snapshot(b)));
    // update()'s torque is the law's at the controller's λ, the states and the sample (to rounding:
    // the controller normalizes the program's λ°).
    const LawOutput at_sample = law.evaluate(a.lambda(), w, program.at(t), a.states(), gains_of(law), J,
                                             Eigen::Vector3d::Zero());
    BOOST_TEST((ua - at_sample.torque).norm() <= 1e-12 * (1 + at_sample.torque.norm()));
    torque_gap = std::max(torque_gap, (ub - ua).norm());
  }
  BOOST_TEST(torque_gap > 0);
}

BOOST_AUTO_TEST_CASE(mid_interval_form_converges_on_a_rest_program) {
  const Law law = law_5_7();
  const RestProgram rest(kProgramAttitude);
  const BodyState s0 = start(rest, 170);
  const double e100 = final_error_deg(law, rest, s0, 0.01, SampledTorque::mid_interval),
               e50 = final_error_deg(law, rest, s0, 0.02, SampledTorque::mid_interval),
               s100 = final_error_deg(law, rest, s0, 0.01, SampledTorque::at_sample);
  BOOST_TEST_MESSAGE("rest program, 170 deg: final_error_deg mid_interval 100 Hz " << e100 << ", 50 Hz " << e50
                     << " (ratio " << e50 / e100 << "); at_sample 100 Hz " << s100);
  BOOST_TEST(e100 < 1e-3);
  BOOST_TEST(e50 < 4e-3);
}

BOOST_AUTO_TEST_CASE(mid_interval_form_is_second_order_on_a_coning_program) {
  // The coning program of tests/test_runtime_scenario.hpp from 45°: the torque formed at the
  // sample leaves a first-order offset (ratio ~2 per halving of dt), the held-interval torque a
  // second-order one (ratio ~4). The same case as examples/coning-sampled.json.
  const Law law = law_5_7();
  const ConingProgram program = test::scenario_program();
  const BodyState s0 = start(program, 45);
  std::vector<double> mid, sample;
  for (double dt : {0.04, 0.02, 0.01}) {
    mid.push_back(final_error_deg(law, program, s0, dt, SampledTorque::mid_interval));
    sample.push_back(final_error_deg(law, program, s0, dt, SampledTorque::at_sample));
  }
  BOOST_TEST_MESSAGE("coning, 45 deg, final_error_deg at 25/50/100 Hz: mid_interval " << mid[0] << ", " << mid[1]
                     << ", " << mid[2] << " (ratios " << mid[0] / mid[1] << ", " << mid[1] / mid[2]
                     << "); at_sample " << sample[0] << ", " << sample[1] << ", " << sample[2] << " (ratios "
                     << sample[0] / sample[1] << ", " << sample[1] / sample[2] << ")");
  BOOST_TEST(mid[0] / mid[1] >= 3.0);
  BOOST_TEST(mid[1] / mid[2] >= 3.0);
  BOOST_TEST(sample[0] / sample[1] < 3.0);
  BOOST_TEST(sample[1] / sample[2] < 3.0);
  BOOST_TEST(mid[2] < sample[2]);
}

BOOST_AUTO_TEST_CASE(a_bad_program_mid_is_refused_naming_it_and_changes_nothing) {
  const Law law = law_5_7();
  const ConingProgram program = test::scenario_program();
  const BodyState s0 = start(program, 45);
  OnboardController c(law, gains_of(law), InertiaTensor(test::scenario_inertia()), s0.lambda);
  const double dt = 0.01;
  for (int k = 0; k < 3; ++k)
    c.update(dt, s0.omega_x, program.at(k * dt), program.at(k * dt + 0.5 * dt), Eigen::Vector3d::Zero());
  const Snapshot before(c);
  const ProgramSample p = program.at(3 * dt);
  ProgramSample bad = program.at(3.5 * dt);
  bad.lambda.coeffs() *= 1.01;  // non-unit beyond the tolerance
  require_throw_naming([&] { c.update(dt, s0.omega_x, p, bad, Eigen::Vector3d::Zero()); }, {"program_mid lambda"});
  BOOST_TEST((Snapshot(c) == before));
  bad = program.at(3.5 * dt);
  bad.omega_z[1] = std::numeric_limits<double>::quiet_NaN();
  require_throw_naming([&] { c.update(dt, s0.omega_x, p, bad, Eigen::Vector3d::Zero()); }, {"program_mid omega_z"});
  BOOST_TEST((Snapshot(c) == before));
  bad = program.at(3.5 * dt);
  bad.eps_z[0] = std::numeric_limits<double>::infinity();
  require_throw_naming([&] { c.update(dt, s0.omega_x, p, bad, Eigen::Vector3d::Zero()); }, {"program_mid eps_z"});
  BOOST_TEST((Snapshot(c) == before));
  bad = program.at(3.5 * dt);
  bad.lambda.coeffs() = -bad.lambda.coeffs();  // the other hemisphere: a discontinuous program
  require_throw_naming([&] { c.update(dt, s0.omega_x, p, bad, Eigen::Vector3d::Zero()); },
                       {"program_mid lambda", "continuous"});
  BOOST_TEST((Snapshot(c) == before));
  // The step is then taken as usual.
  BOOST_CHECK_NO_THROW(c.update(dt, s0.omega_x, p, program.at(3.5 * dt), Eigen::Vector3d::Zero()));
}
