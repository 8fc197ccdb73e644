#pragma once
// Gravity-gradient torque on a body on the orbit of an OrbitalFrameProgram (docs/math.md sec. 7):
//   M_X = 3 μ r⁻³ e_X × J e_X,  e_X = λ̄∘e_ξ∘λ,
// e_ξ the unit geocentric radius vector (Z3 of the orbital frame) in ξ, r the orbit radius. The
// torque is even in e, so the sign convention of the vertical does not enter. One model for every
// user: it is an ExternalTorque (external_torque.hpp) that the runtime plant, the Simbody plant and
// the law's compensated M_X all evaluate.
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

class GravityGradientTorque {
 public:
  GravityGradientTorque(const OrbitalFrameProgram& orbit_frame, const InertiaTensor& inertia)
      : frame_(orbit_frame), inertia_(inertia) {}
  // λ unit (std::invalid_argument otherwise); ω_X does not enter.
  Eigen::Vector3d operator()(double t, const Eigen::Quaterniond& lambda,
                             const Eigen::Vector3d& omega_x) const;

 private:
  OrbitalFrameProgram frame_;
  InertiaTensor inertia_;
};

}  // namespace etalon
