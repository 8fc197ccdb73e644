#include "etalon/runtime/flight/coning_program.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>

namespace etalon {

namespace {

const ConingAngle& validated(const ConingAngle& a, const char* rate, const char* amplitude,
                             const char* frequency) {
  require_finite(a.rate, rate);
  require_finite(a.amplitude, amplitude);
  require_finite(a.frequency, frequency);
  return a;
}

struct AngleState {
  double value, rate, acceleration;  // θ, θ̇, θ̈
};

AngleState evaluate(const ConingAngle& a, double t) {
  const double s = std::sin(a.frequency * t);
  const double c = std::cos(a.frequency * t);
  return {a.rate * t + a.amplitude * s, a.rate + a.amplitude * a.frequency * c,
          -a.amplitude * a.frequency * a.frequency * s};
}

}  // namespace

ConingProgram::ConingProgram(const Eigen::Quaterniond& lambda0, const ConingAngle& theta1,
                             const ConingAngle& theta2)
    : lambda0_(require_unit(lambda0, "program attitude lambda0")),
      theta1_(validated(theta1, "theta1 rate", "theta1 amplitude", "theta1 frequency")),
      theta2_(validated(theta2, "theta2 rate", "theta2 amplitude", "theta2 frequency")) {}

ProgramSample ConingProgram::at(double t) const {
  require_finite(t, "t");
  const AngleState th1 = evaluate(theta1_, t);
  const AngleState th2 = evaluate(theta2_, t);
  const Eigen::Quaterniond A =
      make_quaternion(std::cos(th1.value / 2), {0, 0, std::sin(th1.value / 2)});  // exp(i3 θ1/2)
  const Eigen::Quaterniond B =
      make_quaternion(std::cos(th2.value / 2), {std::sin(th2.value / 2), 0, 0});  // exp(i1 θ2/2)
  // 2 λ̇° = λ°(0)∘(A∘θ̇1 i3∘B + A∘B∘θ̇2 i1) = λ°∘(θ̇1 B̄∘i3∘B + θ̇2 i1), and B̄∘i3∘B is i3 turned
  // by −θ2 about i1: (0, sin θ2, cos θ2). Hence ω_Z° below, and ε_Z° is its time derivative.
  const double s2 = std::sin(th2.value);
  const double c2 = std::cos(th2.value);
  const Eigen::Vector3d omega(th2.rate, th1.rate * s2, th1.rate * c2);
  const Eigen::Vector3d eps(th2.acceleration,
                            th1.acceleration * s2 + th1.rate * th2.rate * c2,
                            th1.acceleration * c2 - th1.rate * th2.rate * s2);
  return {lambda0_ * A * B, omega, eps};
}

}  // namespace etalon
