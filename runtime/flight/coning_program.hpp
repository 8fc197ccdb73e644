#pragma once
// A time-varying program with a closed form that satisfies (4.1) exactly, for tests and examples:
//   λ°(t) = λ°(0)∘exp(i3 θ1(t)/2)∘exp(i1 θ2(t)/2),  θj(t) = a_j t + b_j sin(w_j t).
// A spin θ1 about Z3 followed by a nutation θ2 about the turned Z1: ω_Z° changes both direction and
// magnitude, and ε_Z° ≠ 0 whenever some b_j w_j ≠ 0 or a1 a2 ≠ 0.
#include "etalon/runtime/flight/program_motion.hpp"

namespace etalon {

// θ(t) = rate·t + amplitude·sin(frequency·t)
struct ConingAngle {
  double rate = 0;       // a
  double amplitude = 0;  // b
  double frequency = 0;  // w
};

class ConingProgram final : public ProgramMotion {
 public:
  // lambda0 unit, all angle parameters finite; std::invalid_argument otherwise.
  ConingProgram(const Eigen::Quaterniond& lambda0, const ConingAngle& theta1,
                const ConingAngle& theta2);
  ProgramSample at(double t) const override;

  const ConingAngle& theta1() const noexcept { return theta1_; }
  const ConingAngle& theta2() const noexcept { return theta2_; }

 private:
  Eigen::Quaterniond lambda0_;
  ConingAngle theta1_;
  ConingAngle theta2_;
};

}  // namespace etalon
