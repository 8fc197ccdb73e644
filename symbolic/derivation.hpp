#pragma once
// Derivation of a law from its reference form, starting from the rigid body:
//   ṡ    from the norm equation (2.21), d‖N‖/dt = ω0 ‖N‖, with N = ν/s;
//   the four-dimensional control (ω̇0, ε_X): the torque (2.9) U = J ε + ω × Jω − M with ε unknown goes
//   into Euler's equations, N is differentiated twice along that field, and the residual of the form —
//   affine in (ω̇0, ε_X) — is solved for them. Results are simplified on the unit spheres.
#include "symbolic/law.hpp"

namespace etalon::symbolic {

struct DerivedControl {
  ex s_dot;
  ex omega0_dot;    // scalar part of the four-dimensional control
  Vec3 eps_x;       // vector part, as the total required acceleration ε_X
  double seconds = 0;
};

DerivedControl derive_control(const ControlledBody& body, const ReferenceForm& form, const Quat& p,
                              const Quat& q);

}  // namespace etalon::symbolic
