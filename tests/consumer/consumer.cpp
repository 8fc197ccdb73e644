// The README's "Use from your own project" example, built from the installed package only (CMake
// find_package, the .deb, or pkg-config). It designs quaternion gains with etalon::design, checks
// them, and flies them with the OnboardController against its own plant (RK4 of Euler's equations
// and 2λ̇ = λ∘ω_X, normalized at every stage), then checks the result against the exact transient
// of the gains' reference form: the held torque's offset from it halves when the rate doubles.
#include <etalon/runtime/design/exact_transient.hpp>
#include <etalon/runtime/design/modal_design.hpp>
#include <etalon/runtime/design/settling_time.hpp>
#include <etalon/runtime/design/stability.hpp>
#include <etalon/runtime/flight/flight.hpp>
#include <etalon/runtime/simulation/rigid_body.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace etalon;
  const QuaternionGainPair g = gains_from_roots({-0.4, 0.1, 0, 0}, {-0.7, 0, 0.2, 0});  // (3.9)
  const StabilityVerdict v = stability_tests(g.p, g.q);                                 // sec. 3.2
  if (!(v.roots && v.routh_hurwitz)) return std::puts("consumer: unstable gains"), 1;
  const Law law = Law::find("(2.22)+(2.23)");
  const LawGains gains = LawGains::quaternion(g.p, g.q);
  const InertiaTensor J(Eigen::Vector3d(12, 9, 7).asDiagonal().toDenseMatrix());
  const RestProgram program(Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond lambda0(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, -1).normalized()));
  const Eigen::Vector3d omega0(0.02, -0.01, 0.03);
  const LawTransient exact(law, gains, transient_start(law, gains, lambda0, omega0, program.at(0), law.initial_states()));
  Eigen::Quaterniond lambda = lambda0;
  // Flies 30 s at the rate 1/dt, the torque held over each step; returns max |φ − φ_exact|, degrees.
  auto fly = [&](double dt) {
    OnboardController controller(law, gains, J, lambda0);  // lambda0: the attitude at the first update
    lambda = lambda0;
    Eigen::Vector3d omega = omega0;
    double worst = 0;
    const int steps = static_cast<int>(std::lround(30 / dt));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector3d U = controller.update(dt, omega, program.at(k * dt), Eigen::Vector3d::Zero());
      auto f = [&](const Eigen::Quaterniond& l, const Eigen::Vector3d& w, Eigen::Vector4d& dl, Eigen::Vector3d& dw) {
        dl = attitude_rate(l, w), dw = angular_acceleration(J, w, U, Eigen::Vector3d::Zero());
      };
      const Eigen::Vector4d l0 = to_vector4(lambda);
      Eigen::Vector4d k1l, k2l, k3l, k4l;
      Eigen::Vector3d k1w, k2w, k3w, k4w;
      f(lambda, omega, k1l, k1w);  // RK4, each stage's quaternion normalized (the unit tolerance, 1e-9)
      f(from_vector4(l0 + dt / 2 * k1l).normalized(), omega + dt / 2 * k1w, k2l, k2w);
      f(from_vector4(l0 + dt / 2 * k2l).normalized(), omega + dt / 2 * k2w, k3l, k3w);
      f(from_vector4(l0 + dt * k3l).normalized(), omega + dt * k3w, k4l, k4w);
      lambda = from_vector4(l0 + dt / 6 * (k1l + 2 * k2l + 2 * k3l + k4l)).normalized();
      omega += dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      const double phi_exact = error_angle_deg(law.error_variable(), exact.mu((k + 1) * dt));  // (1.4)
      worst = std::max(worst, std::abs(error_angle(lambda, Eigen::Quaterniond::Identity()) * 57.29577951308232 - phi_exact));
    }
    return worst;
  };
  // The held torque's offset from the exact transient is first order in dt: halving dt halves it.
  const double at_100hz = fly(0.01), at_200hz = fly(0.005);
  const double phi = error_angle(lambda, Eigen::Quaterniond::Identity()) * 180 / 3.14159265358979323846;
  std::printf("consumer: %s %s, roots stable (%d, %d), 114.6 deg -> %.3g deg in 30 s, max |phi - phi_exact| %.3g deg "
              "at 100 Hz, %.3g deg at 200 Hz (ratio %.3f)\n",
              law.id(), law.equations(), v.roots, v.routh_hurwitz, phi, at_100hz, at_200hz, at_100hz / at_200hz);
  const double ratio = at_100hz / at_200hz;
  return ratio > 1.8 && ratio < 2.2 && phi < 0.01 ? 0 : 1;
}
