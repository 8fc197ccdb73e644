#pragma once
// The demanding scenario shared by the closed-loop and onboard suites: 170° initial error with a
// rate error, non-diagonal J, a state- and time-dependent disturbance, a coning program.
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/quaternion.hpp"

#include <cmath>

namespace etalon::test {

// The program's attitude λ°(0) and the axis of the body's initial error.
inline const Eigen::Quaterniond kScenarioAttitude(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
inline const Eigen::Vector3d kScenarioErrorAxis = Eigen::Vector3d(1, -2, 0.5).normalized();

inline Eigen::Matrix3d scenario_inertia() {
  Eigen::Matrix3d J;
  J << 12.0, 0.8, -0.5,
        0.8, 9.0, 0.3,
       -0.5, 0.3, 7.0;
  return J;
}

inline ConingProgram scenario_program() {
  return ConingProgram(kScenarioAttitude, ConingAngle{0.3, 0.2, 1.3}, ConingAngle{0.05, 0.4, 0.9});
}

// Gravity-gradient-like 3n² r × J r with r = λ̄∘i3∘λ (depends on λ), a damping term (depends on ω)
// and a slowly varying bias (depends on t).
inline ExternalTorque scenario_disturbance(const InertiaTensor& inertia) {
  return [J = inertia.matrix()](double t, const Eigen::Quaterniond& lambda,
                                const Eigen::Vector3d& omega) -> Eigen::Vector3d {
    const Eigen::Vector3d r = (lambda.conjugate() * pure(Eigen::Vector3d::UnitZ()) * lambda).vec();
    const double n2 = 0.01;
    return 3 * n2 * r.cross(J * r) - 0.02 * omega +
           0.05 * Eigen::Vector3d(std::sin(0.5 * t), std::cos(0.3 * t), 0.5);
  };
}

// The body starts 170° away from λ°(0) about a skew axis — 150° for a law singular at 180° (its
// variable, a rotation vector tan(φ/2) e say, is then 3.7 rather than 11.4 at the start) — with a
// rate error of about 0.27 rad/s.
inline double scenario_angle_deg(const Law& law) { return law.singular_at_180() ? 150.0 : 170.0; }

inline BodyState scenario_start(const ProgramMotion& program, double angle_deg = 170.0) {
  const ProgramSample p0 = program.at(0.0);
  const double angle = angle_deg * M_PI / 180.0;
  const Eigen::Quaterniond error(Eigen::AngleAxisd(angle, kScenarioErrorAxis));
  const Eigen::Quaterniond lambda0 = p0.lambda * error;  // ν* = λ̄°∘λ = error
  const Eigen::Vector3d program_rate_in_x = (error.conjugate() * pure(p0.omega_z) * error).vec();
  return {lambda0, program_rate_in_x + Eigen::Vector3d(0.12, -0.2, 0.15)};
}

// Error angle φ of the body relative to the program, from ν0 = cos(φ/2).
inline double error_angle(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& lambda_p) {
  const double nu0 = std::min(1.0, std::abs((lambda_p.conjugate() * lambda).w()));
  return 2 * std::acos(nu0);
}

}  // namespace etalon::test
