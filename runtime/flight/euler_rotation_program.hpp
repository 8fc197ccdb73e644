#pragma once
// Plane Euler rotation at constant rate, (4.2)-(4.3): the program reaches the required final state
// λ*° = λ°(t0 + T), ω*° at t0 + T turning about one fixed axis at the constant rate ω° = ω*°:
//   λ°(t) = λ°(t0)∘[cos(φ/2) + e_Z sin(φ/2)] = [cos(φ/2) + e_ξ sin(φ/2)]∘λ°(t0),
//   φ(t) = |ω°|(t − t0), e_Z = ω_Z°/|ω°|, e_ξ = ω_ξ°/|ω°|,                        (4.2)
//   λ°(t0) = λ*°∘[cos(φ*/2) − e_Z sin(φ*/2)] = [cos(φ*/2) − e_ξ sin(φ*/2)]∘λ*°,
//   φ* = |ω°| T;                                                                   (4.3)
// ω_Z° = ω*_Z° = λ̄*°∘ω*_ξ°∘λ*° constant, ε_Z° = 0. The paper gives ω*° in Z or in ξ axes; both
// readings are kept, each evaluated by its own form of (4.2)-(4.3).
#include "etalon/runtime/flight/program_motion.hpp"

namespace etalon {

// The axes the final rate ω*° is given in: the program frame Z (e_Z) or inertial ξ (e_ξ).
enum class RateAxes { program_z, inertial_xi };

class EulerRotationProgram final : public ProgramMotion {
 public:
  // final_attitude unit, final_rate finite, duration T > 0 and t0 finite; std::invalid_argument
  // naming the value otherwise. With ω*° = 0 the program is rest at λ*°.
  EulerRotationProgram(const Eigen::Quaterniond& final_attitude, const Eigen::Vector3d& final_rate,
                       RateAxes axes, double duration, double t0 = 0.0);
  ProgramSample at(double t) const override;

  // λ°(t0) by (4.3).
  const Eigen::Quaterniond& initial_attitude() const noexcept { return lambda0_; }
  // ω_Z° (constant).
  const Eigen::Vector3d& rate_z() const noexcept { return omega_z_; }
  // λ*° and T as given.
  const Eigen::Quaterniond& final_attitude() const noexcept { return final_; }
  double duration() const noexcept { return duration_; }

 private:
  Eigen::Quaterniond final_;
  Eigen::Vector3d rate_;  // ω*° in `axes_`
  RateAxes axes_;
  double duration_, t0_;
  Eigen::Quaterniond lambda0_;
  Eigen::Vector3d omega_z_;
};

}  // namespace etalon
