// Flight code as a user of the installed package writes it: one law of the generated catalogue,
// looked up by its equation numbers and evaluated through the checked front end.
// Checks one physical fact independent of the law's formulas: on the program (λ = λ°, at rest,
// ω_X = ω_Z° = ε_Z° = 0) the error is zero, so ε_X = 0 and (2.9) leaves U_X = −M_X.
#include "generated/catalogue.hpp"
#include "runtime/flight/law.hpp"

#include <cmath>
#include <cstdio>

int main() {
  const etalon::Law law = etalon::Law::find("(5.7)-(5.12)");
  const Eigen::Quaterniond lambda(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const etalon::ProgramSample program{lambda, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const etalon::InertiaTensor J(Eigen::Vector3d(12, 9, 7).asDiagonal().toDenseMatrix());
  const Eigen::Vector3d M(0.01, -0.02, 0.005);
  const etalon::LawOutput on_program =
      law.evaluate(lambda, Eigen::Vector3d::Zero(), program, law.initial_states(),
                   etalon::ScalarGains(1.0, 0.25), J, M);
  // Off the program: 30 deg about x and a small rate, the torque a flight computer would command.
  const Eigen::Quaterniond off = lambda * Eigen::Quaterniond(Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitX()));
  const etalon::LawOutput u = law.evaluate(off, Eigen::Vector3d(0.01, 0, -0.02), program,
                                           law.initial_states(), etalon::ScalarGains(1.0, 0.25), J, M);
  std::printf("law %s %s (%d laws installed)\n", law.id(), law.equations(),
              static_cast<int>(sizeof(etalon::generated::catalogue) / sizeof(etalon::generated::catalogue[0])));
  std::printf("torque on the program: %.17g %.17g %.17g\n", on_program.torque[0], on_program.torque[1],
              on_program.torque[2]);
  std::printf("torque 30 deg off: %.6g %.6g %.6g\n", u.torque[0], u.torque[1], u.torque[2]);
  const double deviation = (on_program.torque + M).norm();
  if (!(deviation <= 1e-15 && on_program.eps_x.norm() <= 1e-15 && u.torque.allFinite() &&
        (u.torque + M).norm() > 1e-3)) {
    std::fprintf(stderr, "consumer: on the program U_X + M_X = %.3g (expected 0)\n", deviation);
    return 1;
  }
  std::printf("consumer: U_X = -M_X on the program\n");
  return 0;
}
