#define BOOST_TEST_MODULE runtime_program
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const Eigen::Quaterniond kLambda0(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, -1).normalized()));

ConingProgram sample_program() {
  return ConingProgram(kLambda0, ConingAngle{0.3, 0.4, 1.1}, ConingAngle{0.1, 0.5, 0.7});
}

}  // namespace

BOOST_AUTO_TEST_CASE(rest_program_is_constant) {
  const RestProgram rest(kLambda0);
  const ProgramSample p = rest.at(12.5);
  BOOST_TEST(to_vector4(p.lambda) == to_vector4(kLambda0));
  BOOST_TEST(p.omega_z.norm() == 0.0);
  BOOST_TEST(p.eps_z.norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(coning_program_satisfies_4_1_by_finite_differences) {
  // Independent of the analytic derivation: central differences (error O(h²) ~ 1e-10 plus
  // rounding 1e-16/h ~ 1e-11) of λ°(t) and ω_Z°(t).
  const ConingProgram program = sample_program();
  const double h = 1e-5;
  double worst_kinematics = 0, worst_acceleration = 0;
  for (double t = 0.0; t <= 20.0; t += 0.37) {
    const ProgramSample p = program.at(t);
    const ProgramSample pp = program.at(t + h), pm = program.at(t - h);
    const Eigen::Vector4d lambda_dot = (to_vector4(pp.lambda) - to_vector4(pm.lambda)) / (2 * h);
    const Eigen::Vector4d rhs = to_vector4(p.lambda * pure(p.omega_z));  // (4.1): 2 λ̇° = λ°∘ω_Z°
    worst_kinematics = std::max(worst_kinematics, (2 * lambda_dot - rhs).norm());
    const Eigen::Vector3d omega_dot = (pp.omega_z - pm.omega_z) / (2 * h);
    worst_acceleration = std::max(worst_acceleration, (omega_dot - p.eps_z).norm());
    BOOST_TEST(std::abs(p.lambda.norm() - 1.0) < 1e-15);
  }
  BOOST_TEST_MESSAGE("coning (4.1) worst residual " << worst_kinematics << ", eps " << worst_acceleration);
  BOOST_TEST(worst_kinematics < 1e-9);
  BOOST_TEST(worst_acceleration < 1e-9);
  BOOST_TEST(to_vector4(program.at(0.0).lambda) == to_vector4(kLambda0));
}

BOOST_AUTO_TEST_CASE(coning_rate_changes_direction_and_magnitude) {
  const ConingProgram program = sample_program();
  const ProgramSample a = program.at(0.0), b = program.at(2.0);
  BOOST_TEST(std::abs(a.omega_z.norm() - b.omega_z.norm()) > 0.05);
  BOOST_TEST(a.omega_z.normalized().dot(b.omega_z.normalized()) < 0.99);
  BOOST_TEST(a.eps_z.norm() > 0.05);
}

BOOST_AUTO_TEST_CASE(bad_program_inputs_are_named) {
  require_throw_naming([] { RestProgram(Eigen::Quaterniond(1, 1, 0, 0)); },
                       {"program attitude lambda", "(1, 1, 0, 0)"});
  require_throw_naming(
      [] { ConingProgram(kLambda0, ConingAngle{std::nan(""), 0, 0}, ConingAngle{}); },
      {"theta1 rate", "nan"});
  require_throw_naming(
      [] { ConingProgram(kLambda0, ConingAngle{}, ConingAngle{0, 0, HUGE_VAL}); },
      {"theta2 frequency", "inf"});
  require_throw_naming([] { sample_program().at(std::nan("")); }, {"t", "nan"});
}
